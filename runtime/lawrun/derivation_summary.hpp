// The part of lawgen's derivation report that lawrun quotes: its "## Summary" section, one bullet
// per design ("- §3.1 Adaptive sliding mode control: <what holds and what fails>"), keyed by the
// word after the "§".
#pragma once

#include <map>
#include <string>

namespace lawrun {

// The "## Summary" section of lawgen's derivation report: one bullet per thesis design,
// "- §3.1 Adaptive sliding mode control: <what holds and what fails>".
class DerivationSummary {
 public:
  // Throws InputError if the file cannot be read or has no Summary section.
  static DerivationSummary read(const std::string& path);
  static DerivationSummary parse(const std::string& text, const std::string& path);

  // The bullet of design `section` ("3.1"), without the "- "; nullptr if there is none.
  const std::string* find(const std::string& section) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> bullets_;
};

}  // namespace lawrun

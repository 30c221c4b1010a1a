// The part of lawgen's derivation report that lawrun quotes: the summary sentence per design,
// read from derivation.json (format "lawgen-derivation" version 1; see lawgen's
// generator/report/derivation_json.hpp), keyed by the design's section ("3.1") or report group
// ("flat"). lawrun reads the data, never the Markdown rendering of it.
#pragma once

#include <map>
#include <string>

namespace lawrun {

class DerivationSummary {
 public:
  // Throws InputError "<path>: ..." if the file cannot be read, is not JSON, is not a lawgen
  // derivation report of a version lawrun knows, or its summary is malformed.
  static DerivationSummary read(const std::string& path);
  static DerivationSummary parse(const std::string& text, const std::string& path);

  // The summary sentence of design `section` ("3.1"), plain text; nullptr if there is none.
  const std::string* find(const std::string& section) const;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::string> sentences_;
};

}  // namespace lawrun

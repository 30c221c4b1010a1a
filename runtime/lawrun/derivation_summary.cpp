#include "lawrun/derivation_summary.hpp"

#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "lawrun/scenario.hpp"

namespace lawrun {

DerivationSummary DerivationSummary::read(const std::string& path) {
  return parse(read_input_file(path, "the derivation report (--derivation)"), path);
}

DerivationSummary DerivationSummary::parse(const std::string& text, const std::string& path) {
  DerivationSummary summary;
  summary.path_ = path;
  std::istringstream lines(text);
  bool inside = false;
  bool found = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("## ", 0) == 0) {
      inside = line == "## Summary";
      found = found || inside;
      continue;
    }
    // "- §3.1 Title: ..." is keyed by "3.1".
    constexpr std::string_view kBullet = "- §";
    if (!inside || line.rfind(kBullet, 0) != 0) continue;
    const std::string section = line.substr(kBullet.size(), line.find(' ', kBullet.size()) - kBullet.size());
    summary.bullets_[section] = line.substr(2);
  }
  if (!found) throw InputError(fmt::format("{}: no \"## Summary\" section", path));
  return summary;
}

const std::string* DerivationSummary::find(const std::string& section) const {
  const auto it = bullets_.find(section);
  return it == bullets_.end() ? nullptr : &it->second;
}

}  // namespace lawrun

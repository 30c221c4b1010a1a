// `--set name=value` parameter overrides from the command line. Each override must be used by
// some parameter declaration; one that names no parameter is an error listing what exists.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace lawgen {

class Overrides {
 public:
  Overrides() = default;
  // Parses "name=value" items; throws SpecError (file "--set") on malformed or non-finite values.
  static Overrides parse(const std::vector<std::string>& items);

  // The override for `name`, if any; marks it used.
  std::optional<double> take(const std::string& name);

  // Throws SpecError for the first override no parameter took; `known` lists the parameters.
  void finish(const std::vector<std::string>& known) const;

  bool empty() const { return values_.empty(); }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
  std::set<std::string> used_;
};

}  // namespace lawgen

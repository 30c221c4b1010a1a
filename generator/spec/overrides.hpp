// `--set name=value` parameter overrides from the command line. A plain name sets a plant
// parameter, or the parameter of that name of the one law that has it; `--set law.name=value`
// sets law `law`'s (the recipe's [law] name) only. Each override must be used: one that names no
// parameter, or a plain name several laws have, is an error saying what exists.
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

  // An override's value and the key it was given under ("c1" or "flat_bs.c1"), for messages.
  struct Taken {
    double value;
    std::string key;
  };
  // The override for plant parameter `name`, if any; marks it used.
  std::optional<Taken> take(const std::string& name);
  // The override for parameter `name` of law `law`: "law.name", else the plain "name".
  std::optional<Taken> take(const std::string& law, const std::string& name);

  // Throws SpecError for the first override no parameter took, or a plain name more than one law
  // took; `known` lists the parameters.
  void finish(const std::vector<std::string>& known) const;

  // "name=value" per override, in name order, the value as its shortest round-trip decimal: what
  // the banners and the fingerprint record.
  std::vector<std::string> canonical() const;

  bool empty() const { return values_.empty(); }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
  std::set<std::string> used_;
  std::map<std::string, std::set<std::string>> law_takers_;  // plain name -> laws that took it
};

}  // namespace lawgen

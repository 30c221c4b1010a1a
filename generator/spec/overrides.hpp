// `--set name=value` parameter overrides and `--fold name` folds from the command line. A plain
// name sets a plant parameter, or the parameter of that name of the one law that has it;
// `--set law.name=value` sets law `law`'s (the recipe's [law] name) only. Each override must be
// used: one that names no parameter, or a plain name several laws have, is an error saying what
// exists.
//
// A folded parameter's value (its default, after any --set) is written into the laws' code as a
// constant: fixed-gain firmware, fewer operations. Folds are named like overrides, and
// `--fold law.*` folds every parameter of law `law`'s own. A folded plant parameter is a constant
// in every law of the plant; the plant's own code stays parametric.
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
  // Parses "name=value" items and fold names; throws SpecError (file "--set" or "--fold") on
  // malformed names or non-finite values.
  static Overrides parse(const std::vector<std::string>& items, const std::vector<std::string>& folds = {});

  // An override's value and the key it was given under ("c1" or "flat_bs.c1"), for messages.
  struct Taken {
    double value;
    std::string key;
  };
  // The override for plant parameter `name`, if any; marks it used.
  std::optional<Taken> take(const std::string& name);
  // The override for parameter `name` of law `law`: "law.name", else the plain "name".
  std::optional<Taken> take(const std::string& law, const std::string& name);

  // Whether plant parameter `name` is folded; marks the fold used.
  bool folds(const std::string& name);
  // Whether parameter `name` of law `law` is folded: "law.name", "law.*", else the plain "name".
  bool folds(const std::string& law, const std::string& name);

  // Throws SpecError for the first override or fold no parameter took, or a plain name more than
  // one law took; `known` lists the parameters.
  void finish(const std::vector<std::string>& known) const;

  // "name=value" per override, in name order, the value as its shortest round-trip decimal: what
  // the banners and the fingerprint record.
  std::vector<std::string> canonical() const;
  // The folds as given, in name order: what the banners and the fingerprint record.
  std::vector<std::string> canonical_folds() const;

  bool empty() const { return values_.empty(); }
  const std::map<std::string, double>& values() const { return values_; }

 private:
  std::map<std::string, double> values_;
  std::set<std::string> used_;
  std::map<std::string, std::set<std::string>> law_takers_;  // plain name -> laws that took it
  std::set<std::string> folds_;
  std::set<std::string> folds_used_;
  std::map<std::string, std::set<std::string>> fold_takers_;  // plain name -> laws that folded it
};

}  // namespace lawgen

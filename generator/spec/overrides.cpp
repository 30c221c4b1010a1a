#include "spec/overrides.hpp"

#include <cmath>
#include <cctype>
#include <cstdlib>

#include <fmt/format.h>

#include "spec/errors.hpp"

namespace lawgen {

namespace {

// [+-] digits [. digits] [e [+-] digits], with a digit before or after the point. strtod alone
// would also take "0x1p-3", "inf", "nan" and leading blanks.
bool is_plain_decimal(const std::string& s) {
  size_t i = 0;
  const auto digits = [&] {
    const size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i > start;
  };
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  bool mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa = digits() || mantissa;
  }
  if (!mantissa) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

// "name" or "law.name": the key of an override or a fold, checked for its shape only (the names
// themselves are checked against the parameters by finish()).
bool is_key(const std::string& key) {
  const auto dot = key.find('.');
  return !key.empty() && (dot == std::string::npos ||
                          (dot != 0 && dot + 1 != key.size() && key.find('.', dot + 1) == std::string::npos));
}

// The SpecError for the plain `name` that several laws took.
SpecError ambiguous(const char* option, const std::string& name, const std::set<std::string>& takers,
                    const std::string& example) {
  std::string laws;
  for (const auto& l : takers) laws += (laws.empty() ? "" : ", ") + l;
  return SpecError(Location{option, name, 0, 0}, std::to_string(takers.size()) + " laws have a parameter '" + name +
                                                     "' (" + laws + "): name one, as " + option + " " +
                                                     *takers.begin() + "." + name + example);
}

SpecError unknown(const char* option, const std::string& name, const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return SpecError(Location{option, name, 0, 0}, "no parameter of that name (parameters: " + list + ")");
}

}  // namespace

Overrides Overrides::parse(const std::vector<std::string>& items, const std::vector<std::string>& folds) {
  Overrides o;
  for (const auto& name : folds) {
    const bool all_of_law = name.size() > 2 && name.compare(name.size() - 2, 2, ".*") == 0;
    if (!is_key(all_of_law ? name.substr(0, name.size() - 2) : name) || (all_of_law && name.find('.') != name.size() - 2))
      throw SpecError(Location{"--fold", name, 0, 0}, "expected name, law.name or law.*, got '" + name + "'");
    o.folds_.insert(name);
  }
  for (const auto& item : items) {
    const auto eq = item.find('=');
    const Location where{"--set", item.substr(0, eq), 0, 0};
    if (eq == std::string::npos || eq == 0) throw SpecError(where, "expected name=value, got '" + item + "'");
    if (!is_key(item.substr(0, eq)))
      throw SpecError(where, "expected name=value or law.name=value, got '" + item + "'");
    const std::string value = item.substr(eq + 1);
    if (!is_plain_decimal(value))
      throw SpecError(where, "'" + value + "' is not a number (a decimal such as 0.25 or 1e-3)");
    const double v = std::strtod(value.c_str(), nullptr);
    if (!std::isfinite(v)) throw SpecError(where, "value must be finite (got '" + value + "')");
    o.values_[item.substr(0, eq)] = v;
  }
  return o;
}

std::optional<Overrides::Taken> Overrides::take(const std::string& name) {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  used_.insert(name);
  return Taken{it->second, name};
}

std::optional<Overrides::Taken> Overrides::take(const std::string& law, const std::string& name) {
  if (auto scoped = take(law + "." + name)) return scoped;
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  law_takers_[name].insert(law);
  return Taken{it->second, name};
}

bool Overrides::folds(const std::string& name) {
  if (!folds_.count(name)) return false;
  folds_used_.insert(name);
  return true;
}

bool Overrides::folds(const std::string& law, const std::string& name) {
  if (folds(law + "." + name) || folds(law + ".*")) return true;
  if (!folds_.count(name)) return false;
  fold_takers_[name].insert(law);
  return true;
}

std::vector<std::string> Overrides::canonical_folds() const { return {folds_.begin(), folds_.end()}; }

std::vector<std::string> Overrides::canonical() const {
  std::vector<std::string> out;
  for (const auto& [name, v] : values_) out.push_back(name + "=" + fmt::format("{}", v));
  return out;
}

void Overrides::finish(const std::vector<std::string>& known) const {
  for (const auto& [name, takers] : law_takers_)
    if (takers.size() > 1 && !used_.count(name)) throw ambiguous("--set", name, takers, "=VALUE");
  for (const auto& [name, v] : values_)
    if (!used_.count(name) && !law_takers_.count(name)) throw unknown("--set", name, known);
  for (const auto& [name, takers] : fold_takers_)
    if (takers.size() > 1 && !folds_used_.count(name)) throw ambiguous("--fold", name, takers, " (or " + *takers.begin() + ".*)");
  for (const auto& name : folds_)
    if (!folds_used_.count(name) && !fold_takers_.count(name)) {
      if (name.size() > 2 && name.compare(name.size() - 2, 2, ".*") == 0)
        throw SpecError(Location{"--fold", name, 0, 0}, "no law '" + name.substr(0, name.size() - 2) + "' with parameters of its own");
      throw unknown("--fold", name, known);
    }
}

}  // namespace lawgen

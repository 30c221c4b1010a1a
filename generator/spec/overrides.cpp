#include "spec/overrides.hpp"

#include <cmath>
#include <cstdlib>

#include "spec/errors.hpp"

namespace lawgen {

Overrides Overrides::parse(const std::vector<std::string>& items) {
  Overrides o;
  for (const auto& item : items) {
    const auto eq = item.find('=');
    const Location where{"--set", item.substr(0, eq), 0, 0};
    if (eq == std::string::npos || eq == 0) throw SpecError(where, "expected name=value, got '" + item + "'");
    const std::string value = item.substr(eq + 1);
    char* end = nullptr;
    const double v = std::strtod(value.c_str(), &end);
    if (value.empty() || *end != '\0') throw SpecError(where, "'" + value + "' is not a number");
    if (!std::isfinite(v)) throw SpecError(where, "value must be finite (got '" + value + "')");
    o.values_[item.substr(0, eq)] = v;
  }
  return o;
}

std::optional<double> Overrides::take(const std::string& name) {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  used_.insert(name);
  return it->second;
}

void Overrides::finish(const std::vector<std::string>& known) const {
  for (const auto& [name, v] : values_)
    if (!used_.count(name)) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw SpecError(Location{"--set", name, 0, 0}, "no parameter of that name (parameters: " + list + ")");
    }
}

}  // namespace lawgen

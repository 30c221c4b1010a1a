#include "laws/derivation.hpp"

#include <stdexcept>

namespace lawgen {

const GiNaC::ex& Derivation::quantity(const std::string& key) const {
  auto it = ledger.find(key);
  if (it != ledger.end()) return it->second;
  // Name what exists under the same step, to make a typo obvious.
  const std::string step = key.substr(0, key.find('.'));
  std::string near;
  for (const auto& [k, v] : ledger)
    if (k.rfind(step + ".", 0) == 0) near += (near.empty() ? "" : ", ") + k;
  throw std::out_of_range("no derived quantity '" + key + "'" + (near.empty() ? "" : " (step '" + step + "' has: " + near + ")"));
}

}  // namespace lawgen

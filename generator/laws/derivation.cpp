#include "laws/derivation.hpp"

#include <stdexcept>

#include "symbolic/traverse.hpp"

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

using GiNaC::ex;

// The maps between the true plant's state and the design model's, when both are pure
// coordinate changes (no controller states involved).
void attach_design_maps(const Derivation& d, Law& law) {
  const WorkingSystem& w = d.at_snapshot;
  if (w.plant_state.empty()) return;  // a normal form without a known inverse
  std::vector<ex> from, to;
  for (const auto& s : w.states) from.push_back(w.in_plant_terms(s));
  for (const auto& x : w.plant_state) to.push_back(substitute(x, d.to_design));
  for (const auto& c : w.ctrl_states)
    for (const auto& e : from)
      if (contains_symbol(e, c)) return;
  law.true_plant = w.plant;
  law.design_from_plant = from;
  law.plant_from_design = to;
}

}  // namespace lawgen

#include "transforms/working_system.hpp"

#include <algorithm>
#include <stdexcept>

#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

int WorkingSystem::index_of(const ex& state) const {
  for (size_t i = 0; i < states.size(); ++i)
    if (states[i].is_equal(state)) return static_cast<int>(i);
  return -1;
}

ex WorkingSystem::derivative(const ex& e) const { return LieDerivative(states, rhs)(e); }

void WorkingSystem::substitute_inputs(const GiNaC::exmap& values) {
  for (auto& r : rhs) r = substitute(r, values);
  for (auto& u : plant_inputs) u = substitute(u, values);
  for (auto& [u, v] : realized) v = substitute(v, values);
  for (auto& [c, v] : ctrl_dynamics) v = substitute(v, values);
  for (const auto& [u, v] : values) realized[u] = v;
  inputs.erase(std::remove_if(inputs.begin(), inputs.end(), [&](const ex& u) { return values.count(u) > 0; }),
               inputs.end());
}

ex WorkingSystem::in_plant_terms(const ex& e) const { return substitute(e, to_plant); }

ex WorkingSystem::ctrl_rhs_in_plant_terms(const ex& c) const {
  if (auto it = ctrl_dynamics_in_plant_terms.find(c); it != ctrl_dynamics_in_plant_terms.end()) return it->second;
  if (auto it = ctrl_dynamics.find(c); it != ctrl_dynamics.end()) return in_plant_terms(it->second);
  for (size_t i = 0; i < states.size(); ++i)
    if (in_plant_terms(states[i]).is_equal(c)) return in_plant_terms(rhs[i]);
  throw std::invalid_argument("controller state '" + symbol_name(c) + "' is not a coordinate of the design");
}

WorkingSystem working_system_of(const Plant& plant) {
  WorkingSystem w;
  w.plant = &plant;
  w.states = plant.state_ex();
  w.rhs = plant.rhs;
  w.inputs = plant.input_ex();
  w.plant_inputs = plant.input_ex();
  for (const auto& s : plant.state) w.to_plant[s] = s;
  w.plant_state = plant.state_ex();
  return w;
}

}  // namespace lawgen

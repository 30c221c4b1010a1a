#include "transforms/coordinate_change.hpp"

#include <stdexcept>

#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

CoordinateChangeResult change_coordinates(WorkingSystem& w, const CoordinateChange& c) {
  if (c.new_states.size() != c.definition.size())
    throw std::invalid_argument("coordinate change: states and definitions differ in number");
  if (c.new_states.size() != w.states.size())
    throw std::invalid_argument("coordinate change: " + std::to_string(w.states.size()) + " states need " +
                                std::to_string(w.states.size()) + " new coordinates, got " +
                                std::to_string(c.new_states.size()));
  for (const auto& s : w.states)
    if (!c.inverse.count(s))
      throw std::invalid_argument("coordinate change: the inverse does not give '" +
                                  GiNaC::ex_to<GiNaC::symbol>(s).get_name() + "'");

  CoordinateChangeResult r;
  GiNaC::exmap phi;  // new state -> definition
  for (size_t k = 0; k < c.new_states.size(); ++k) phi[c.new_states[k]] = c.definition[k];

  for (size_t k = 0; k < c.new_states.size(); ++k) {
    const IdentityResult ok = check_identity(substitute(c.definition[k], c.inverse), c.new_states[k]);
    if (!ok.holds)
      throw std::invalid_argument("coordinate change: the inverse is wrong: phi(psi(z)) != z for " +
                                  GiNaC::ex_to<GiNaC::symbol>(c.new_states[k]).get_name() + " (" + ok.witness + ")");
    r.forward_inverse = ok;
  }
  for (const auto& s : w.states) {
    const IdentityResult ok = check_identity(substitute(c.inverse.at(s), phi), s);
    if (!ok.holds)
      throw std::invalid_argument("coordinate change: the inverse is wrong: psi(phi(x)) != x for " +
                                  GiNaC::ex_to<GiNaC::symbol>(s).get_name() + " (" + ok.witness + ")");
    r.backward_inverse = ok;
  }

  GiNaC::exmap origin;
  for (const auto& s : w.states) origin[s] = 0;
  for (size_t k = 0; k < c.new_states.size(); ++k) {
    const ex d = w.derivative(c.definition[k]);
    r.derived_rhs.push_back(canonical_simplify(substitute(d, c.inverse)));
    r.origin_image.push_back(canonical_simplify(substitute(c.definition[k], origin)));
  }

  GiNaC::exmap to_plant;
  for (size_t k = 0; k < c.new_states.size(); ++k) to_plant[c.new_states[k]] = w.in_plant_terms(c.definition[k]);
  for (auto& u : w.plant_inputs) u = substitute(u, c.inverse);
  for (auto& x : w.plant_state) x = substitute(x, c.inverse);
  w.states = c.new_states;
  w.rhs = r.derived_rhs;
  w.to_plant = to_plant;
  return r;
}

}  // namespace lawgen

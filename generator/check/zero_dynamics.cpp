#include "check/zero_dynamics.hpp"

#include <stdexcept>

#include "check/identity.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

ZeroDynamics zero_dynamics(const std::vector<ex>& states, const std::vector<ex>& rhs, const std::vector<ex>& held,
                           const GiNaC::exmap& values) {
  GiNaC::exmap zero;
  for (const auto& h : held) zero[h] = 0;
  ZeroDynamics z;
  for (size_t i = 0; i < states.size(); ++i) {
    if (zero.count(states[i])) continue;
    z.states.push_back(states[i]);
    z.rhs.push_back(canonical_simplify(substitute(rhs[i], zero)));
  }
  std::vector<ex> at_values;
  for (const auto& r : z.rhs) at_values.push_back(substitute(r, values));
  z.jacobian = jacobian_at(at_values, z.states, {});
  z.stability = routh_hurwitz(z.jacobian);
  return z;
}

}  // namespace lawgen

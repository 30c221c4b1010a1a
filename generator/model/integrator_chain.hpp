// The n-th order integrator chain  x1' = x2, ..., x_{n-1}' = x_n, x_n' = u : the design model the
// thesis reduces the PVTOL to in §3.2 and §3.3 (eqs. 3.27 and 3.35), and the normal form of any
// output with full relative degree after feedback linearization.
#pragma once

#include <string>

#include "model/plant.hpp"
#include "symbolic/parse.hpp"

namespace lawgen {

// States are `<prefix>1 .. <prefix>n`, declared in `scope`.
Plant make_integrator_chain(const std::string& name, int order, const std::string& prefix,
                            const std::string& input, Scope& scope);

}  // namespace lawgen

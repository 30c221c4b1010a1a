// Euler–Lagrange equations of a mechanical system, turned into first-order state equations.
//
// With coordinates q, velocities v = q', Lagrangian L = T(q, v) - V(q) and generalized forces
// Q(q, v, u), the equations  d/dt dL/dv - dL/dq = Q  read
//
//     M(q) q'' + h(q, v) = Q,    M = d^2 T / dv dv,    h_i = sum_j d^2 L/(dv_i dq_j) v_j - dL/dq_i,
//
// so q'' = M^{-1} (Q - h). T must be quadratic in v (M independent of v) and M nonsingular; both
// are checked, and the steps are kept for the report.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "spec/errors.hpp"

namespace lawgen {

struct LagrangeDerivation {
  std::vector<GiNaC::realsymbol> q, v;
  GiNaC::ex kinetic, potential, lagrangian;
  std::vector<GiNaC::ex> forces;         // Q
  GiNaC::matrix mass;                    // M(q)
  std::vector<GiNaC::ex> dL_dv;          // generalized momenta
  std::vector<GiNaC::ex> dL_dq;
  std::vector<GiNaC::ex> bias;           // h(q, v)
  std::vector<GiNaC::ex> acceleration;   // q'' = M^{-1}(Q - h)
};

struct LagrangeInput {
  std::vector<GiNaC::realsymbol> q, v;
  GiNaC::ex kinetic, potential;
  std::vector<GiNaC::ex> forces;
  Location kinetic_where;   // for "mass matrix singular", "not quadratic" errors
  GiNaC::exmap defaults;    // parameter defaults: the mass matrix must be nonsingular there too
};

LagrangeDerivation derive_euler_lagrange(const LagrangeInput& in);

}  // namespace lawgen

// The Hurwitz sliding surface of an integrator chain z_1' = z_2, ..., z_{n-1}' = z_n:
//
//     s = (lambda + d/dt)^(n-1) z_1 = sum_{k=0}^{n-1} C(n-1, k) lambda^(n-1-k) z_{k+1},
//
// (the thesis uses lambda = 1, n = 6: s = z1 + 5 z2 + 10 z3 + 10 z4 + 5 z5 + z6). On s = 0 the
// chain obeys (p + lambda)^(n-1) z_1 = 0, all roots at -lambda: Hurwitz for lambda > 0.
// hurwitz_surface() checks that the states really form such a chain in the working system (the
// identity z_k' = z_{k+1} is differentiated, not assumed) and derives s'.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "transforms/working_system.hpp"

namespace lawgen {

struct SlidingSurface {
  std::vector<GiNaC::ex> chain;
  GiNaC::ex lambda;
  std::vector<GiNaC::ex> coefficients;  // of z_1..z_n; the last is 1
  GiNaC::ex s;                          // in the chain states
  GiNaC::ex s_dot;                      // along the working system, inputs symbolic
};

// Throws std::invalid_argument naming the first link that is not z_k' = z_{k+1}.
SlidingSurface hurwitz_surface(const WorkingSystem& w, const std::vector<GiNaC::ex>& chain, const GiNaC::ex& lambda);

// The binomial coefficients C(n-1, k) lambda^(n-1-k), k = 0..n-1, without a system.
std::vector<GiNaC::ex> hurwitz_surface_coefficients(size_t n, const GiNaC::ex& lambda);

}  // namespace lawgen

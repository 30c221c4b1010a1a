// The sliding surface of an integrator chain z_1' = z_2, ..., z_{n-1}' = z_n:
//
//     s = a_0 z_1 + a_1 z_2 + ... + a_{n-2} z_{n-1} + z_n,
//
// whose characteristic polynomial p(r) = r^(n-1) + a_{n-2} r^(n-2) + ... + a_0 is what the chain
// obeys on s = 0: p(d/dt) z_1 = 0, the sliding dynamics' roots are p's. A recipe gives p one of
// three ways:
//   lambda:        p = (r + lambda)^(n-1), a_k = C(n-1, k) lambda^(n-1-k): every root at -lambda
//                  (the thesis uses lambda = 1, n = 6: s = z1 + 5 z2 + 10 z3 + 10 z4 + 5 z5 + z6);
//   poles:         p = prod_i (r + p_i): the roots at -p_1, ..., -p_{n-1};
//   coefficients:  a_0, ..., a_{n-2} themselves.
// Whether p is Hurwitz is the closed loop's linearization check to decide (laws/recipe.cpp), over
// the parameters too: nothing here assumes it. sliding_surface() checks that the states really
// form such a chain in the working system (the identity z_k' = z_{k+1} is differentiated, not
// assumed) and derives s'.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "transforms/working_system.hpp"

namespace lawgen {

struct SlidingSurface {
  std::vector<GiNaC::ex> chain;
  std::vector<GiNaC::ex> coefficients;  // of z_1..z_n: a_0, ..., a_{n-2}, 1
  GiNaC::ex s;                          // in the chain states
  GiNaC::ex s_dot;                      // along the working system, inputs symbolic
};

// `coefficients` as in SlidingSurface, one per state of `chain`, the last 1. Throws
// std::invalid_argument naming the first link that is not z_k' = z_{k+1}.
SlidingSurface sliding_surface(const WorkingSystem& w, const std::vector<GiNaC::ex>& chain,
                               const std::vector<GiNaC::ex>& coefficients);

// The binomial coefficients C(n-1, k) lambda^(n-1-k), k = 0..n-1, of (r + lambda)^(n-1).
std::vector<GiNaC::ex> hurwitz_surface_coefficients(size_t n, const GiNaC::ex& lambda);

// The coefficients of prod_i (r + poles_i), lowest degree first, the last 1 (n = poles + 1 of them).
std::vector<GiNaC::ex> coefficients_of_poles(const std::vector<GiNaC::ex>& poles);

}  // namespace lawgen

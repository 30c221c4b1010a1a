// Time derivatives along a vector field, computed on GiNaC's shared expression graph.
//
// For x' = f(x), the derivative of h(x) along f is  L_f h = sum_j (dh/dx_j) f_j.  GiNaC's diff()
// walks an expression as a tree, so differentiating a law built recursively (backstepping's
// alpha_i contains alpha_{i-1} several times) costs time exponential in the recursion depth and
// returns a tree of that size. LieDerivative memoizes on subexpressions: every distinct node is
// differentiated once and the result shares structure, so repeated derivatives of recursive laws
// stay polynomial in size. The result equals diff-based L_f h exactly (tests check both).
#pragma once

#include <ginac/ginac.h>

#include <unordered_map>
#include <vector>

namespace lawgen {

class LieDerivative {
 public:
  // d/dt along x' = f: `states[j]` evolves as `field[j]`; every other symbol is constant.
  LieDerivative(std::vector<GiNaC::ex> states, std::vector<GiNaC::ex> field);

  GiNaC::ex operator()(const GiNaC::ex& h);

  // Higher derivative L_f^k h.
  GiNaC::ex power(const GiNaC::ex& h, unsigned k);

 private:
  GiNaC::ex derive(const GiNaC::ex& h);

  std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> field_of_;
  std::unordered_map<GiNaC::ex, GiNaC::ex, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
};

// Plain (tree-walking) L_f h = grad(h) . f, for small expressions and as the reference in tests.
GiNaC::ex lie_derivative_by_diff(const GiNaC::ex& h, const std::vector<GiNaC::ex>& states,
                                 const std::vector<GiNaC::ex>& field);

}  // namespace lawgen

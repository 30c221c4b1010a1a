// Strict-feedback form, the structure recursive backstepping needs:
//
//     xi_i' = f_i(xi_1..xi_i) + g_i(xi_1..xi_i) xi_{i+1},   i < n,
//     xi_n' = f_n(xi_1..xi_n) + g_n(xi_1..xi_n) u,          g_i != 0.
//
// as_strict_feedback() reads f_i and g_i off a state model and refuses, with the offending
// equation named, anything that does not have this form (wrong dependence, not affine in the next
// state, vanishing g_i).
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct StrictFeedbackChain {
  std::vector<GiNaC::ex> states;  // xi_1..xi_n (symbols)
  GiNaC::ex input;                // u (symbol)
  std::vector<GiNaC::ex> f, g;

  size_t order() const { return states.size(); }
  // xi_i' with the input left as the symbol `input`.
  std::vector<GiNaC::ex> field() const;
};

// `rhs[i]` is xi_i'. Throws std::invalid_argument explaining the first violation.
StrictFeedbackChain as_strict_feedback(const std::vector<GiNaC::ex>& states, const std::vector<GiNaC::ex>& rhs,
                                       const GiNaC::ex& input);

}  // namespace lawgen

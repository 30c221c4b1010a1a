// Recursive backstepping on a strict-feedback chain (laws/strict_feedback.hpp), with gains
// c_1..c_n > 0. In the thesis' notation e_1 = x_1 and z_i = e_{i+1}:
//
//     e_1 = xi_1,                 alpha_1 = (-c_1 e_1 - f_1) / g_1,
//     e_i = xi_i - alpha_{i-1},   alpha_i = (-c_i e_i - g_{i-1} e_{i-1} - f_i + alpha_{i-1}') / g_i,
//     u = alpha_n,
//
// where alpha_{i-1}' is the derivative along the chain (alpha_{i-1} depends on xi_1..xi_{i-1}
// only). With V = sum e_i^2 / 2 the closed loop is
//
//     e_1' = -c_1 e_1 + g_1 e_2,   e_i' = -g_{i-1} e_{i-1} - c_i e_i + g_i e_{i+1},
//     e_n' = -g_{n-1} e_{n-1} - c_n e_n,      so   V' = -sum c_i e_i^2 < 0  for e != 0.
//
// The recursion keeps alpha_i unexpanded and differentiates with a memoized Lie derivative, so
// the law's expression graph grows polynomially in n even with symbolic gains (expanded, it grows
// about 2x per order). verify_backstepping() checks the closed-loop identities.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "check/identity.hpp"
#include "laws/strict_feedback.hpp"

namespace lawgen {

struct BacksteppingDesign {
  StrictFeedbackChain chain;
  std::vector<GiNaC::ex> gains;            // c_i: symbols (runtime parameters) or numbers
  std::vector<GiNaC::ex> error;            // e_i as functions of xi
  std::vector<GiNaC::ex> virtual_control;  // alpha_i as functions of xi; the last is u
  std::vector<GiNaC::ex> error_dynamics;   // the target e_i' in terms of the e_i, as symbols
  std::vector<GiNaC::ex> error_symbols;    // symbols standing for e_1..e_n in error_dynamics
  GiNaC::ex lyapunov;                      // V = sum e_i^2/2, in xi
  GiNaC::ex lyapunov_rate;                 // the claimed V' = -sum c_i e_i^2, in xi

  const GiNaC::ex& control() const { return virtual_control.back(); }
};

// `error_symbols` name e_1..e_n for the error dynamics; empty for automatic ones.
BacksteppingDesign backstep(const StrictFeedbackChain& chain, const std::vector<GiNaC::ex>& gains,
                            std::vector<GiNaC::ex> error_symbols = {});

struct BacksteppingCheck {
  IdentityResult error_dynamics;  // every e_i' along the closed loop equals its target
  IdentityResult lyapunov_rate;   // V' along the closed loop equals -sum c_i e_i^2
};

BacksteppingCheck verify_backstepping(const BacksteppingDesign& d, const IdentityOptions& options = {});

}  // namespace lawgen

// Certainty-equivalence adaptation of one unknown constant, derived and checked.
//
// The true plant contains an unknown constant theta (an actuator offset, say). The law was
// designed on the model in which theta is replaced by its estimate theta_hat, held constant
// during the design, so that on that model each sliding surface s_i reaches s_i' = T_i. On the
// true plant the same law gives
//
//     s_i' = T_i + phi_i (theta - theta_hat),      phi_i = grad s_i . df/dtheta,
//
// which adapt() derives and checks as an identity (it holds when theta enters the true loop
// affinely and the surfaces do not depend on theta_hat). With
//
//     V = sum_i s_i^2 / 2 + (theta - theta_hat)^2 / (2 gamma),
//
// the estimate law that removes the unknown from V' is theta_hat' = gamma sum_i s_i phi_i, and
// along the whole true closed loop (theta_hat now a state, theta constant) V' = sum_i s_i T_i,
// again checked as an identity. Whether that is <= 0 is the reaching laws' business (the caller
// checks it). Nothing here claims theta_hat -> theta: that needs excitation, and on the sliding
// set the estimate may stop anywhere the switching gain covers.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "check/identity.hpp"

namespace lawgen {

struct AdaptationProblem {
  std::vector<GiNaC::ex> states;      // the closed loop's states, theta_hat not among them
  std::vector<GiNaC::ex> true_field;  // their derivatives on the true plant (contain theta)
  std::vector<GiNaC::ex> surfaces;    // s_i, in `states`
  std::vector<GiNaC::ex> targets;     // T_i, what s_i' is on the design model
  GiNaC::ex unknown;                  // theta
  GiNaC::ex estimate;                 // theta_hat
  GiNaC::ex gain;                     // gamma > 0
};

struct AdaptationDesign {
  std::vector<GiNaC::ex> regressor;          // phi_i, in `states`
  std::vector<IdentityResult> surface_rate;  // s_i' = T_i + phi_i (theta - theta_hat) on the true loop
  GiNaC::ex estimate_rhs;                    // theta_hat' = gamma sum_i s_i phi_i
  GiNaC::ex lyapunov;                        // V
  GiNaC::ex lyapunov_rate;                   // V' along the true loop, as differentiated
  GiNaC::ex claimed_rate;                    // sum_i s_i T_i
  IdentityResult rate;                       // V' = sum_i s_i T_i

  bool holds() const;  // every identity above
};

// Throws std::invalid_argument when the problem is malformed (sizes, theta in the regressor).
AdaptationDesign adapt(const AdaptationProblem& problem);

}  // namespace lawgen

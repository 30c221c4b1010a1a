// Reaching laws: the dynamics a sliding-mode design imposes on its surface s, and the check that
// they bring s to 0.
//
//   sign + linear (the thesis'):  s' = -k sign(s) - q s.        s s' = -k|s| - q s^2 <= -k|s|:
//                                 reaches s = 0 in time <= |s(0)|/k, for k > 0, q >= 0.
//   boundary layer:               s' = -k sat(s/phi) - q s.     Outside |s| <= phi as above; inside
//                                 linear, s' = -(k/phi + q) s: s enters the layer in finite time
//                                 and decays exponentially in it (no chattering, no exact sliding).
//   super-twisting (Levant):      s' = -k1 |s|^(1/2) sign(s) + v,  v' = -k2 sign(s).
//                                 With zeta = (|s|^(1/2) sign s, v), zeta' = |zeta_1|^-1 M zeta,
//                                 M = [[-k1/2, 1/2], [-k2, 0]]; M Hurwitz (k1, k2 > 0) gives
//                                 finite-time convergence of s and s' without a discontinuous
//                                 input (Moreno and Osorio, 2012).
// The check is done on the expressions: the sign law's s s' is reduced symbolically to
// -k|s| - q s^2; the super-twisting matrix goes through Routh–Hurwitz.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

enum class ReachingKind { SignLinear, BoundaryLayer, SuperTwisting };

struct ReachingLaw {
  ReachingKind kind;
  GiNaC::ex s;
  GiNaC::ex target;                      // the s' the design imposes
  std::vector<GiNaC::ex> ctrl_states;    // super-twisting's integral term v
  std::vector<GiNaC::ex> ctrl_rhs;
  std::string condition;                 // what was checked, in words
  bool condition_holds = false;          // at the given gain values
};

// `gains` in the order of reaching_gain_names(kind): k, q for SignLinear; k, q, phi for
// BoundaryLayer; k1, k2 for SuperTwisting.
// `values` maps gain symbols to numbers for the sign conditions (the defaults).
ReachingLaw make_reaching_law(ReachingKind kind, const GiNaC::ex& s, const std::vector<GiNaC::ex>& gains,
                              const GiNaC::exmap& values, const GiNaC::ex& twisting_state = GiNaC::ex());

std::string reaching_kind_name(ReachingKind kind);

// The names of the law's gains, in the order make_reaching_law takes them, and as text ("k, q").
std::vector<std::string> reaching_gain_names(ReachingKind kind);
std::string reaching_gain_list(ReachingKind kind);

}  // namespace lawgen

// Zero dynamics: what is left of a closed loop when the design's outputs are held at zero.
//
// Given the closed-loop vector field (inputs replaced by the law) and the states the design drives
// to zero (its outputs and their derivatives, or a sliding surface's chain), the remaining states
// evolve by their own equations with the held states set to 0. Their linearization at the origin
// decides local stability exactly (Routh–Hurwitz). An unstable zero dynamics means the law cannot
// stabilize the system however well it tracks its outputs — the failure mode of a non-minimum
// phase plant such as the PVTOL with eps > 0.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "check/hurwitz.hpp"

namespace lawgen {

struct ZeroDynamics {
  std::vector<GiNaC::ex> states;  // the remaining states
  std::vector<GiNaC::ex> rhs;     // their dynamics with the held states at 0
  GiNaC::matrix jacobian;         // at the origin, parameters at their values
  HurwitzResult stability;
};

ZeroDynamics zero_dynamics(const std::vector<GiNaC::ex>& states, const std::vector<GiNaC::ex>& closed_loop_rhs,
                           const std::vector<GiNaC::ex>& held, const GiNaC::exmap& param_values);

}  // namespace lawgen

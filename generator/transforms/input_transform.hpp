// Input changes of the working system.
//
// change_inputs: the current inputs are replaced by expressions in the states and new inputs,
// u = a(x) + B(x) w (the thesis' (3.4) and u1 = ubar1 + eps theta2^2 of (3.19)). The Jacobian
// du/dw is reported: when it has fewer columns than rows the change spends inputs (the thesis'
// (3.4) fixes two inputs with one new one), and a square one must be invertible.
//
// extend_dynamically: a free input becomes a state with a chain of integrators in front of it,
// v' = v_1, ..., v_{r-1}' = w, the dynamic extension that makes v's derivatives available to the
// design (thesis Step 2 of §3.1; Hauser–Sastry–Meyer's extension of the thrust).
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "transforms/working_system.hpp"

namespace lawgen {

struct InputChange {
  std::vector<GiNaC::ex> new_inputs;  // symbols w
  GiNaC::exmap definition;            // each replaced input -> expression in states and w
};

struct InputChangeResult {
  GiNaC::matrix jacobian;    // d(replaced inputs)/d(new inputs)
  unsigned rank = 0;
  GiNaC::ex determinant;     // when square
};

// Throws std::invalid_argument for a replaced symbol that is not a free input, or a square
// Jacobian that is singular.
InputChangeResult change_inputs(WorkingSystem& w, const InputChange& c);

struct DynamicExtension {
  GiNaC::ex input;                   // a free input, becoming a (controller) state
  std::vector<GiNaC::ex> derivatives;  // symbols for input', ..., input^(r-1) (may be empty)
  GiNaC::ex new_input;               // input^(r), the new free input
};

void extend_dynamically(WorkingSystem& w, const DynamicExtension& e);

}  // namespace lawgen

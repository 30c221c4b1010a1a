// The system a design works on, step by step.
//
// A design starts from the true plant and transforms it: coordinate changes, input changes,
// dynamic extensions, and the choice of inputs that impose target dynamics. WorkingSystem holds
// the current coordinates with their dynamics (always derived by differentiation along the true
// vector field, never copied from a target form), the inputs still free, and how everything maps
// back to the true plant, so that the final law can be emitted for the true aircraft as well as
// for the design model.
//
// When a step asks for dynamics the inputs cannot produce (laws/realize.hpp decides that by rank),
// the design can still continue on the model it assumes; the step is recorded in `assumptions`
// and the system is no longer `exact()` — from then on it is a design model, not the plant.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/plant.hpp"

namespace lawgen {

struct WorkingSystem {
  std::vector<GiNaC::ex> states;  // current coordinates (symbols)
  std::vector<GiNaC::ex> rhs;     // their time derivatives, in states, inputs and parameters
  std::vector<GiNaC::ex> inputs;  // free inputs (symbols)

  const Plant* plant = nullptr;
  std::vector<GiNaC::ex> plant_inputs;  // the plant's inputs, as expressions in states and inputs
  GiNaC::exmap to_plant;                // current state -> expression in plant and controller states
  std::vector<GiNaC::ex> plant_state;   // each plant state as an expression in current states
  std::vector<GiNaC::ex> ctrl_states;   // controller states (dynamic extensions), in the plant's terms
  std::vector<std::string> assumptions; // equations imposed though the inputs cannot realize them
  GiNaC::exmap realized;                // inputs chosen so far -> their values (in states)
  // Controller states that are no longer coordinates (a normal form replaced them) and their
  // dynamics, in symbols to_plant maps.
  GiNaC::exmap ctrl_dynamics;
  // Controller states whose dynamics were derived on the true closed loop (adaptive estimates),
  // already in the plant's states and controller states.
  GiNaC::exmap ctrl_dynamics_in_plant_terms;

  bool exact() const { return assumptions.empty(); }
  int index_of(const GiNaC::ex& state) const;  // -1 when not a current state
  // d/dt of an expression in the current states, inputs kept symbolic.
  GiNaC::ex derivative(const GiNaC::ex& e) const;
  // Replaces free inputs by expressions (in rhs and in the plant's inputs) and drops them from
  // `inputs`.
  void substitute_inputs(const GiNaC::exmap& values);
  // Expresses `e` (in current states) in the plant's states and controller states.
  GiNaC::ex in_plant_terms(const GiNaC::ex& e) const;
  // The dynamics of controller state `c` (one of ctrl_states) in the plant's states and
  // controller states. Throws std::invalid_argument when `c` has none.
  GiNaC::ex ctrl_rhs_in_plant_terms(const GiNaC::ex& c) const;
};

// The plant itself: states, inputs, rhs; to_plant the identity.
WorkingSystem working_system_of(const Plant& plant);

}  // namespace lawgen

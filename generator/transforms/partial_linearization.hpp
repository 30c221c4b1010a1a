// Partial feedback linearization (Spong 1994): the input that makes chosen coordinates'
// accelerations new inputs, q_a'' = v, whatever the other coordinates do.
//
// Each chosen coordinate q must be a state whose derivative is another state (its velocity), and
// that velocity's derivative must be affine in the free inputs u: q'' = a(x) + B(x) u. With as many
// coordinates as inputs and det B not identically 0, u = B^-1 (v - a); the working system's
// inputs become v. Collocated when every chosen coordinate is one a generalized force acts on
// (B is then invertible everywhere for a mechanical system), non-collocated when none is (B
// vanishes where the coupling does: the report says where). The other coordinates keep their
// dynamics, now driven by v: the internal dynamics a later design must deal with.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "transforms/working_system.hpp"

namespace lawgen {

struct PartialLinearization {
  std::vector<GiNaC::ex> coordinates;  // q_a, current states
  std::vector<GiNaC::ex> new_inputs;   // v, one per coordinate
};

struct PartialLinearizationResult {
  GiNaC::matrix decoupling;          // B(x) = d q_a'' / d u
  GiNaC::ex determinant;             // det B, simplified
  std::vector<GiNaC::ex> drift;      // a(x) = q_a'' at u = 0
  GiNaC::exmap inputs;               // u -> B^-1 (v - a)
  std::vector<GiNaC::ex> velocities; // the chosen coordinates' velocity states
  std::string how;                   // how q_a'' = v was verified afterwards
};

// Throws std::invalid_argument naming the coordinate or the matrix when it does not apply.
PartialLinearizationResult partially_linearize(WorkingSystem& w, const PartialLinearization& p);

}  // namespace lawgen

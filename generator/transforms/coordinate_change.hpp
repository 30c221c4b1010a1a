// A change of coordinates z = phi(x) of the working system, with its inverse x = psi(z).
//
// The new dynamics are derived, not assumed: z' = L_f phi along the current (true) vector field,
// then rewritten in z through psi. The inverse is verified both ways (phi(psi(z)) = z and
// psi(phi(x)) = x) before it is used, and the image of the origin is reported, so that a
// transform that moves the desired equilibrium (the thesis' y1 = q2 + eps (cos theta - g) does
// unless g = 1) is visible.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "check/identity.hpp"
#include "transforms/working_system.hpp"

namespace lawgen {

struct CoordinateChange {
  std::vector<GiNaC::ex> new_states;  // symbols z_k
  std::vector<GiNaC::ex> definition;  // phi_k in the current states
  GiNaC::exmap inverse;               // every current state -> psi in the new states
};

struct CoordinateChangeResult {
  std::vector<GiNaC::ex> derived_rhs;  // z' in the new coordinates
  IdentityResult forward_inverse;      // phi(psi(z)) = z
  IdentityResult backward_inverse;     // psi(phi(x)) = x
  std::vector<GiNaC::ex> origin_image; // phi(0): the new coordinates of the old origin
};

// Throws std::invalid_argument (with the reason) when the inverse is missing a state or fails.
CoordinateChangeResult change_coordinates(WorkingSystem& w, const CoordinateChange& c);

}  // namespace lawgen

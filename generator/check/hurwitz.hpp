// Stability of a linear(ized) closed loop x' = A x, decided exactly: the characteristic polynomial
// det(sI - A) in rational arithmetic and its Routh array. Every root has negative real part iff
// the first column of the Routh array is positive throughout; otherwise the number of sign changes
// counts the roots in the right half-plane (when no first-column entry vanishes; a vanishing one
// means roots on or symmetric about the imaginary axis, reported as "not Hurwitz").
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct HurwitzResult {
  bool hurwitz = false;
  std::vector<GiNaC::numeric> charpoly;  // monic, highest degree first
  std::vector<GiNaC::numeric> routh_first_column;
  // Counted by Routh's sign changes, or from the numerical roots when Routh's array degenerates.
  int right_half_plane_roots = -1;
  std::vector<std::pair<double, double>> roots;  // numerical (re, im), sorted by decreasing real part
  std::string summary() const;      // e.g. "Hurwitz: s^2 + 2*s + 1" or "2 roots in the right half-plane"
};

// `a` must hold rational numbers only.
HurwitzResult routh_hurwitz(const GiNaC::matrix& a);
HurwitzResult routh_hurwitz(const std::vector<GiNaC::numeric>& monic_charpoly);

// The Jacobian of `field` (expressions in `states`) at `point` (state -> value; default 0).
GiNaC::matrix jacobian_at(const std::vector<GiNaC::ex>& field, const std::vector<GiNaC::ex>& states,
                          const GiNaC::exmap& point);

}  // namespace lawgen

// Stability of a linear(ized) closed loop x' = A x, decided exactly: the characteristic polynomial
// det(sI - A) in rational arithmetic, and its roots located exactly, with multiplicity, in the open
// left half-plane, on the imaginary axis and in the open right half-plane:
//   p = q * r with q = gcd(p(s), p(-s)): q holds every root that has its mirror image -z as a root
//   too (the imaginary axis among them); r has none, so Routh's array of r has no zero row, and a
//   zero pivot is replaced by eps -> 0+ (the signs are exact limits). q(s) = s^k Q(s^2); its axis
//   roots are k plus twice the negative real roots of Q (Sturm sequences of Q's square-free
//   parts); q's other roots come in pairs z, -z, one on each side.
// No floating-point number enters a count. A root on the axis makes the linearization inconclusive
// (Lyapunov's indirect method decides nothing there); a root in the right half-plane proves the
// equilibrium unstable.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct HurwitzResult {
  bool hurwitz = false;                  // every root in the open left half-plane
  std::vector<GiNaC::numeric> charpoly;  // monic, highest degree first
  int left_half_plane_roots = 0;         // exact counts, with multiplicity
  int imaginary_axis_roots = 0;
  int right_half_plane_roots = 0;
  std::vector<std::pair<double, double>> roots;  // numerical (re, im) for the report only, by decreasing real part

  // No root to the right, some on the axis: the linearization decides nothing.
  bool inconclusive() const { return right_half_plane_roots == 0 && imaginary_axis_roots > 0; }
  // e.g. "characteristic polynomial s^2 + 2*s + 1: Hurwitz; roots -1, -1".
  std::string summary() const;
};

// `a` must hold rational numbers only.
HurwitzResult routh_hurwitz(const GiNaC::matrix& a);
HurwitzResult routh_hurwitz(const std::vector<GiNaC::numeric>& monic_charpoly);

// The Jacobian of `field` (expressions in `states`) at `point` (state -> value; default 0).
GiNaC::matrix jacobian_at(const std::vector<GiNaC::ex>& field, const std::vector<GiNaC::ex>& states,
                          const GiNaC::exmap& point);

}  // namespace lawgen

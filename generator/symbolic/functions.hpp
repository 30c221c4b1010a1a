// Piecewise functions that sliding-mode laws need and GiNaC does not provide for real arguments.
//
//   sign(x) = -1, 0, +1 for x < 0, x = 0, x > 0   (derivative 0 almost everywhere)
//   sat(x)  = min(1, max(-1, x))                    (the boundary-layer saturation)
//
// Both evaluate exactly on numbers, are odd (sign(-x) = -sign(x)), and are emitted branch-free.
// GiNaC's csgn is not used: it is the complex sign, and its derivative is left undefined.
#pragma once

#include <ginac/ginac.h>

namespace lawgen {

DECLARE_FUNCTION_1P(sign)
DECLARE_FUNCTION_1P(sat)
// sign_nz(x) = +1 for x >= 0, -1 for x < 0: never 0, for shifting a denominator away from 0
// (x + delta*sign_nz(x) has |.| >= delta), as SymForce does with sign_no_zero.
DECLARE_FUNCTION_1P(sign_nz)

// Registers nothing by itself; calling it forces the translation unit that registers the functions
// to be linked, so that GiNaC's parser knows `sign` and `sat` before any spec is read.
void ensure_functions_registered();

// Rewrites sign(e)*e into |e| and |e|*sign(e) into e, the identities a sliding-mode V-dot needs:
// s*(-k*sign(s)) = -k*|s|.
GiNaC::ex simplify_sign_products(const GiNaC::ex& e);

}  // namespace lawgen

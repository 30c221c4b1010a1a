// pvtol.flat_bs written by hand from the doc block of generated/pvtol/laws/flat_bs.hpp, as a
// person would write it: the flat outputs X = x - eps sin(theta), Y = y + eps (cos(theta) - 1)
// and their first three derivatives, the backstepping gains folded into the coefficients of
// the two fourth-order chains, one sincos, and the decoupling matrix inverted on paper.
//
// X'''' and Y'''' are affine in (ubar'', u2) with the matrix [-s, -ubar c; c, -ubar s] of
// determinant ubar. Backstepping with gains c1..c4 on X' = X1, ..., X3' = v (e1 = X,
// e2 = X1 + c1 e1, e3 = X2 + (c1 + c2) X1 + (c1 c2 + 1) X, ...) asks for
// v = -(k0 X + k1 X1 + k2 X2 + k3 X3); likewise with d1..d4 on Y. The same parameter vector as
// the generated law (its kParamNames), and the same regularized 1/ubar.
#pragma once

#include <cmath>

namespace hand_flat_bs {

template <typename Scalar>
struct ChainCoeffs {
  Scalar k0, k1, k2, k3;
};

// The coefficients of the closed chain for the gains a1..a4.
template <typename Scalar>
inline ChainCoeffs<Scalar> chain_coeffs(Scalar a1, Scalar a2, Scalar a3, Scalar a4) {
  const Scalar p = a1 * a2 + Scalar(1);
  const Scalar q = a1 + a2;
  return {p + a4 * (a1 + a3 * p), q + a1 + a3 * p + a4 * (p + a3 * q + Scalar(1)),
          p + Scalar(2) + a3 * q + a4 * (q + a3), q + a3 + a4};
}

// Both chains' coefficients, which depend on the gains only.
template <typename Scalar>
struct Coeffs {
  ChainCoeffs<Scalar> x, y;
};

template <typename Scalar>
inline Coeffs<Scalar> prepare(const Scalar* params) {
  return {chain_coeffs(params[4], params[5], params[6], params[7]),
          chain_coeffs(params[8], params[9], params[10], params[11])};
}

// The law with the gain-only arithmetic done beforehand (by prepare()), as issue 12's item 2
// asks of the generated code.
template <typename Scalar>
inline void eval_prepared(const Scalar* state, const Scalar* ctrl, const Scalar* params, const Coeffs<Scalar>& k,
                          Scalar* input, Scalar* ctrl_dot) {
  using std::copysign;
  using std::cos;
  using std::sin;
  const Scalar x = state[0], vx = state[1], y = state[2], vy = state[3], theta = state[4], omega = state[5];
  const Scalar ubar = ctrl[0], ubard = ctrl[1];
  const Scalar g = params[2], eps = params[3], delta = params[12];
  const ChainCoeffs<Scalar>& kx = k.x;
  const ChainCoeffs<Scalar>& ky = k.y;

  const Scalar s = sin(theta), c = cos(theta);
  const Scalar omega2 = omega * omega;
  const Scalar omega_ubar = omega * ubar;
  const Scalar two_omega_ubard = Scalar(2) * omega * ubard;
  const Scalar omega2_ubar = omega2 * ubar;

  // X and Y with their derivatives up to the third.
  const Scalar X = x - eps * s, X1 = vx - eps * omega * c, X2 = -ubar * s, X3 = -(ubard * s + omega_ubar * c);
  const Scalar Y = y + eps * (c - Scalar(1)), Y1 = vy - eps * omega * s, Y2 = ubar * c - g,
               Y3 = ubard * c - omega_ubar * s;

  // The part of X'''' (Y'''') free of the inputs, minus the chain's v.
  const Scalar ax = kx.k0 * X + kx.k1 * X1 + kx.k2 * X2 + kx.k3 * X3 - two_omega_ubard * c + omega2_ubar * s;
  const Scalar ay = ky.k0 * Y + ky.k1 * Y1 + ky.k2 * Y2 + ky.k3 * Y3 - two_omega_ubard * s - omega2_ubar * c;

  input[0] = ubar + eps * omega2;
  input[1] = (c * ax + s * ay) / (ubar + delta * copysign(Scalar(1), ubar));
  ctrl_dot[0] = ubard;
  ctrl_dot[1] = s * ax - c * ay;
}

// The law in the generated eval's signature: the coefficients from the gains at every call.
template <typename Scalar>
inline void eval(const Scalar* state, const Scalar* ctrl, const Scalar* params, Scalar* input, Scalar* ctrl_dot) {
  eval_prepared(state, ctrl, params, prepare(params), input, ctrl_dot);
}

}  // namespace hand_flat_bs

// The structure of a control-affine system x' = f(x) + G(x) u, decided exactly.
//
//  - Linear controllability at an equilibrium: rank of [B, AB, ..., A^(n-1) B] of the
//    linearization, in rational arithmetic at the parameters' defaults, and symbolically in the
//    parameters (single input: the determinant, factored, whose zeros are where the rank drops).
//  - Exact feedback linearizability (single input): x' = f + g u is feedback linearizable near x0
//    iff [g, ad_f g, ..., ad_f^(n-1) g] has rank n at x0 and span{g, ..., ad_f^(n-2) g} is
//    involutive (Isidori, Nonlinear Control Systems, thm 4.2.3). A bracket is in the span iff
//    det[g, ..., ad_f^(n-2) g, [v_i, v_j]] vanishes identically: it is evaluated exactly at points
//    where every angle is a multiple of pi/2 (a nonzero rational there proves "not involutive"),
//    and otherwise proved zero by check_identity. When involutive and the annihilator of the span
//    is a constant covector w, the linearizing output is h = w . (x - x0), and its relative degree
//    n is checked.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lawgen {

using ExVector = std::vector<GiNaC::ex>;

// An expression that may contain the constant Pi (equilibrium angles) with Pi as the symbol pi,
// for printing: the printers know symbols, not GiNaC's constants.
GiNaC::ex printable(const GiNaC::ex& e);

// `p` or -p, whichever prints first in lawgen's canonical text, with the sign taken (-1 for -p):
// GiNaC's factor returns either for the same factor, depending on its term order, which changes
// from run to run; this choice does not.
std::pair<GiNaC::ex, int> oriented(const GiNaC::ex& p);

// [f, g] = (dg/dx) f - (df/dx) g.
ExVector lie_bracket(const ExVector& f, const ExVector& g, const ExVector& x);

struct LinearControllability {
  unsigned n = 0, rank_at_defaults = 0, symbolic_rank = 0;
  GiNaC::matrix A, B;        // the linearization at the equilibrium, in the parameters
  GiNaC::ex determinant = 0; // single input: det [B, AB, ...], factored (else 0)
  bool controllable() const { return rank_at_defaults == n; }
};

// `point` maps every state and input to its equilibrium value (in the parameters).
LinearControllability linear_controllability(const ExVector& x, const ExVector& rhs, const ExVector& u,
                                             const GiNaC::exmap& point, const GiNaC::exmap& defaults);

struct FeedbackLinearization {
  bool full_rank = false;    // rank [g, ..., ad_f^(n-1) g] = n at the equilibrium (defaults)
  bool decided = false;      // involutivity decided (proved or refuted)
  bool involutive = false;
  std::string reason;        // the bracket outside the span and the witness, or how it was proved
  std::vector<ExVector> distribution;  // g, ad_f g, ..., ad_f^(n-1) g
  std::optional<GiNaC::ex> output;  // the linearizing output, when found
  std::string output_note;          // how it was found and checked, or why not
};

// Single input: f the drift (rhs at u = 0), g = d rhs/du. `equilibrium` maps every state to its
// value; `defaults` the parameters to theirs.
FeedbackLinearization feedback_linearization(const ExVector& x, const ExVector& f, const ExVector& g,
                                             const GiNaC::exmap& equilibrium, const GiNaC::exmap& defaults);

}  // namespace lawgen

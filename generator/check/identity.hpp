// Deciding whether two expressions are equal, and saying how it was decided.
//
//  - Expansion: lhs - rhs expanded (with sin^2 = 1 - cos^2 reduction and normal()) is 0. A proof.
//  - RandomExact: for polynomial/rational expressions too large to expand (a backstepping law with
//    symbolic gains grows ~2x per order when expanded), lhs - rhs evaluated in exact rational
//    arithmetic at random rational points. A nonzero rational function of degree d vanishes at a
//    random point of a set of size S with probability <= d/S (Schwartz–Zippel), so k zero results
//    leave a false "holds" with probability <= (d/S)^k; with S = 2^31 and k >= 4 that is below
//    1e-30 for any d in practice.
//  - RandomFloat: with transcendental functions, evaluation at 40 digits at random points, zero to
//    within 1e-30 relative to the sides' magnitudes. Strong evidence, not a proof; reported as such.
// A "does not hold" always comes with a witness: the nonzero difference, or a point where the
// sides differ.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace lawgen {

enum class IdentityMethod { Expansion, RandomExact, RandomFloat };

struct IdentityOptions {
  enum class Mode { Auto, Expansion, Random } mode = Mode::Auto;
  double expansion_limit = 20000;  // Auto expands when the expansion has at most this many terms (bound)
  int points = 6;
  unsigned seed = 20261213;
};

struct IdentityResult {
  bool holds = false;
  IdentityMethod method = IdentityMethod::Expansion;
  int points = 0;        // for the random methods
  GiNaC::ex difference;  // expanded lhs - rhs, when expansion was used
  std::string witness;   // why it does not hold (empty if it holds)

  std::string how() const;  // "proved by expansion", "exact at 6 random rational points", ...
};

IdentityResult check_identity(const GiNaC::ex& lhs, const GiNaC::ex& rhs, const IdentityOptions& options = {});

// lhs - rhs expanded, trigonometric squares reduced, rational functions normalized: the "simplest
// form of the difference" a report shows.
GiNaC::ex simplified_difference(const GiNaC::ex& lhs, const GiNaC::ex& rhs);

// Expands and reduces cos(a)^2 -> 1 - sin(a)^2 (repeatedly), then normalizes.
GiNaC::ex canonical_simplify(const GiNaC::ex& e);

// canonical_simplify when its expansion stays small (a plant's equation), `e` unchanged otherwise
// (a law, whose shared structure expansion would destroy).
GiNaC::ex tidy(const GiNaC::ex& e, double max_terms = 200);

}  // namespace lawgen

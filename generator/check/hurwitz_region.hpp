// Where in parameter space a linearization x' = A(p) x with symbolic parameters p is Hurwitz,
// decided exactly: the characteristic polynomial det(sI - A(p)) is factored over Q[p, s], and for
// each factor the Liénard–Chipart criterion (every coefficient of the same sign as the leading one,
// and the Hurwitz determinants Δ_{d-1}, Δ_{d-3}, ... positive) gives polynomial inequalities in p.
// Factors of a condition that are manifestly positive in the declared domain (a sum of terms with
// positive coefficients in parameters declared positive) are dropped, so what remains is exactly
// the region: "Hurwitz iff c1*c2 - 1 > 0", "Hurwitz for every value in the declared domain", or
// "never Hurwitz" with the reason (a coefficient that vanishes identically puts a root on the axis
// for every p). The conditions are exact polynomials, never a float threshold.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct HurwitzRegion {
  enum class Kind {
    kAlways,       // Hurwitz at every point of the declared domain
    kConditions,   // Hurwitz exactly where every condition holds
    kNever,        // Hurwitz nowhere in the declared domain
    kNotComputed,  // too large to decide symbolically (the grid decides)
  };
  Kind kind = Kind::kNotComputed;
  // Each condition is `e > 0` or `e != 0`, e a polynomial in the parameters.
  struct Condition {
    GiNaC::ex expr;
    bool nonzero_only = false;  // e != 0 (from an even power), else e > 0
  };
  std::vector<Condition> conditions;
  std::string reason;                  // kNever: why; kNotComputed: what was too large
  std::vector<GiNaC::ex> positive;     // the parameters taken as positive (declared so)

  // Whether the region contains the exact rational point `values` (every parameter of a
  // condition must have a value there). Throws std::invalid_argument for kNotComputed.
  bool contains(const GiNaC::exmap& values) const;
  // e.g. "Hurwitz iff c1*c2 - 1 > 0 (with c1, c2 > 0 as declared)".
  std::string text() const;
  // A table cell: the kind, the conditions counted, not printed.
  std::string brief() const;
  // "always", "conditions", "never", "not_computed": the kind's name in derivation.json.
  std::string kind_name() const;
};

// `positive` lists the parameter symbols declared positive; `max_terms` bounds the expanded
// characteristic polynomial (in terms) beyond which the region is not computed.
HurwitzRegion hurwitz_region(const GiNaC::matrix& a, const std::vector<GiNaC::ex>& positive, size_t max_terms = 300);

}  // namespace lawgen

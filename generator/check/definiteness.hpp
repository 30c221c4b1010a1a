// Is a Lyapunov derivative V' negative? Proved where the structure allows, refuted with a witness
// where it does not hold, and otherwise reported as unproved.
//
//   1. A quadratic form v^T P v: negative definite iff -P has positive leading principal minors
//      (Sylvester), decided exactly.
//   2. A sum of terms -c |e| and -c e^2 with c > 0 (what sliding-mode V' reduce to): negative
//      semidefinite, proved term by term.
//   3. Otherwise random points are tried; one with V' > 0 refutes the claim ("does not follow").
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen {

struct NegativityResult {
  enum class Kind { NegativeDefinite, NegativeSemidefinite, Refuted, Unproved } kind = Kind::Unproved;
  std::string detail;  // how it was decided; for Refuted, the point and the value
  bool holds() const { return kind == Kind::NegativeDefinite || kind == Kind::NegativeSemidefinite; }
};

// `vars` are the variables V' is a function of; `values` fixes parameters (gains) to numbers.
NegativityResult check_negative(const GiNaC::ex& vdot, const std::vector<GiNaC::ex>& vars, const GiNaC::exmap& values,
                                unsigned seed = 20261213, int samples = 4000);

}  // namespace lawgen

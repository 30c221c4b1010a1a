#include "laws/realize.hpp"

#include <stdexcept>

#include "check/identity.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

unsigned rank_of(const GiNaC::matrix& m) {
  // GiNaC eliminates with normal(); trigonometric entries are first brought to a canonical form
  // so that zero pivots are recognized.
  GiNaC::matrix c(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) c(i, j) = canonical_simplify(m(i, j));
  return c.rank();
}

std::string plural(unsigned n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

Realization realize(const std::vector<RequestedEquation>& eqs, const std::vector<ex>& unknowns) {
  const unsigned m = static_cast<unsigned>(eqs.size()), n = static_cast<unsigned>(unknowns.size());
  Realization r;
  r.A = GiNaC::matrix(m, n);
  r.b = GiNaC::matrix(m, 1);
  for (unsigned i = 0; i < m; ++i) {
    // b is kept as the equation states it where the inputs cancel without expanding (so that a
    // surface s stays one expression inside -k sign(s) - k s); otherwise everything is expanded.
    for (bool expanded : {false, true}) {
      const ex d = expanded ? (eqs[i].lhs - eqs[i].target).expand() : eqs[i].lhs - eqs[i].target;
      ex rest = d;
      for (unsigned j = 0; j < n; ++j) {
        const ex a = canonical_simplify(d.diff(GiNaC::ex_to<GiNaC::symbol>(unknowns[j])));
        for (const auto& u : unknowns)
          if (contains_symbol(a, u))
            throw std::invalid_argument("'" + eqs[i].label + "' is not affine in the inputs");
        r.A(i, j) = a;
        rest -= d.diff(GiNaC::ex_to<GiNaC::symbol>(unknowns[j])) * unknowns[j];
      }
      bool clean = true;
      for (const auto& u : unknowns) clean = clean && !contains_symbol(rest, u);
      if (!clean && !expanded) continue;
      r.b(i, 0) = expanded ? canonical_simplify(-rest) : -rest;
      break;
    }
  }
  r.rank_A = n == 0 ? 0 : rank_of(r.A);
  GiNaC::matrix ab(m, n + 1);
  for (unsigned i = 0; i < m; ++i) {
    for (unsigned j = 0; j < n; ++j) ab(i, j) = r.A(i, j);
    ab(i, n) = r.b(i, 0);
  }
  r.rank_Ab = rank_of(ab);
  r.realizable = r.rank_A == r.rank_Ab;
  r.unique = r.realizable && r.rank_A == n;

  if (r.rank_A == n && n > 0) {
    // Full column rank: the exact solution if consistent, the least-squares one otherwise.
    const GiNaC::matrix At = r.A.transpose();
    const GiNaC::matrix AtA = At.mul(r.A);
    GiNaC::matrix AtA_s(n, n);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) AtA_s(i, j) = canonical_simplify(AtA(i, j));
    GiNaC::matrix left = AtA_s.inverse().mul(At);
    for (unsigned j = 0; j < n; ++j)
      for (unsigned i = 0; i < m; ++i) left(j, i) = canonical_simplify(left(j, i));
    const GiNaC::matrix w = left.mul(r.b);
    for (unsigned j = 0; j < n; ++j) r.solution.push_back(w(j, 0));
    for (unsigned i = 0; i < m; ++i) {
      ex res = -r.b(i, 0);
      for (unsigned j = 0; j < n; ++j) res += r.A(i, j) * r.solution[j];
      r.residual.push_back(canonical_simplify(res));
    }
  }

  const std::string asked = plural(r.rank_Ab, "independent equation");
  const std::string can = plural(r.rank_A, "independent direction");
  if (r.realizable)
    r.explanation = "realizable: rank A = rank [A|b] = " + std::to_string(r.rank_A) + " with " +
                    plural(n, "input") + (r.unique ? "" : " (inputs left free)");
  else
    r.explanation = "not realizable: the step asks " + plural(n, "input") + " to satisfy " + asked +
                    ", but they act in only " + can + " (rank A = " + std::to_string(r.rank_A) +
                    " < rank [A|b] = " + std::to_string(r.rank_Ab) + ")";
  return r;
}

}  // namespace lawgen

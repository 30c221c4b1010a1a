#include "check/identity.hpp"

#include <random>
#include <sstream>

#include "emit/math_printer.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

std::string IdentityResult::how() const {
  switch (method) {
    case IdentityMethod::Expansion: return "proved by expansion";
    case IdentityMethod::RandomExact:
      return "exact rational arithmetic at " + std::to_string(points) + " random points (Schwartz-Zippel)";
    case IdentityMethod::RandomFloat:
      return "40-digit evaluation at " + std::to_string(points) + " random points (numerical evidence)";
  }
  return "";
}

ex canonical_simplify(const ex& e) {
  const GiNaC::ex w = GiNaC::wild(0);
  ex r = simplify_sign_products(e.expand());
  for (int pass = 0; pass < 8; ++pass) {
    const ex next = r.subs(GiNaC::pow(GiNaC::cos(w), 2) == 1 - GiNaC::pow(GiNaC::sin(w), 2),
                           GiNaC::subs_options::algebraic)
                        .expand();
    if (next.is_equal(r)) break;
    r = next;
  }
  return simplify_sign_products(r.normal().expand());
}

ex tidy(const ex& e, double max_terms) {
  return expanded_terms_bound(e) <= max_terms ? canonical_simplify(e) : e;
}

ex simplified_difference(const ex& lhs, const ex& rhs) { return canonical_simplify(lhs - rhs); }

IdentityResult check_identity(const ex& lhs, const ex& rhs, const IdentityOptions& options) {
  IdentityResult res;
  const ex diff = lhs - rhs;
  const bool functions = has_functions(diff);
  const bool expand =
      options.mode == IdentityOptions::Mode::Expansion ||
      (options.mode == IdentityOptions::Mode::Auto && expanded_terms_bound(diff) <= options.expansion_limit);

  if (expand) {
    res.method = IdentityMethod::Expansion;
    res.difference = canonical_simplify(diff);
    if (res.difference.is_zero()) {
      res.holds = true;
      return res;
    }
    if (!functions) {  // a nonzero polynomial or rational function: definitely not an identity
      res.witness = "difference " + emit::to_text(res.difference);
      return res;
    }
    // With functions a nonzero expansion may hide an identity expansion does not know; decide
    // numerically below, keeping the expanded difference for the report.
  }

  std::mt19937_64 rng(options.seed);
  auto syms = symbols_in(lhs);  // both sides: symbols may cancel in the difference
  for (const auto& kv : symbols_in(rhs)) syms.insert(kv);
  res.method = functions ? IdentityMethod::RandomFloat : IdentityMethod::RandomExact;
  res.points = options.points;
  const numeric tolerance = GiNaC::ex_to<numeric>(GiNaC::pow(numeric(10), -30));
  int singular = 0;
  for (int k = 0; k < options.points; ++k) {
    GiNaC::exmap point;
    for (const auto& [name, s] : syms) {
      // Rationals p/q with |p/q| <= ~2, q in [1, 2^31): dense enough for Schwartz–Zippel, and
      // small enough that trigonometric arguments stay in a sensible range.
      std::uniform_int_distribution<long> den(1, (1L << 31) - 1);
      const long q = den(rng);
      std::uniform_int_distribution<long> num(-2 * q, 2 * q);
      point[s] = numeric(num(rng), q);
    }
    try {
      if (!functions) {
        const numeric v = evaluate_exact(diff, point);
        if (!v.is_zero()) {
          std::ostringstream os;
          os << "the sides differ by " << v.to_double() << " at a random rational point";
          res.witness = os.str();
          return res;
        }
      } else {
        const numeric a = evaluate_float(lhs, point), b = evaluate_float(rhs, point);
        const numeric scale = GiNaC::abs(a) + GiNaC::abs(b) + 1;
        if (GiNaC::abs(a - b) > tolerance * scale) {
          std::ostringstream os;
          os << "the sides differ: " << a.to_double() << " vs " << b.to_double() << " at a random point";
          res.witness = os.str();
          return res;
        }
      }
    } catch (const std::domain_error&) {
      // A singular point of a rational expression: draw another one, but not forever.
      if (++singular > 10 * options.points) {
        res.witness = "the difference could not be evaluated: every random point was singular";
        return res;
      }
      --k;
    }
  }
  res.holds = true;
  return res;
}

}  // namespace lawgen

#include "check/definiteness.hpp"

#include <random>
#include <sstream>

#include "check/identity.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

bool numeric_value(const ex& e, numeric* out) {
  const ex v = e.evalf();
  if (!GiNaC::is_a<numeric>(v) || !GiNaC::ex_to<numeric>(v).is_real()) return false;
  *out = GiNaC::ex_to<numeric>(v);
  return true;
}

// Quadratic form test; returns false when e is not a homogeneous quadratic in vars.
bool quadratic_form(const ex& e, const std::vector<ex>& vars, NegativityResult* r) {
  if (!e.is_polynomial(GiNaC::lst(vars.begin(), vars.end()))) return false;
  const size_t n = vars.size();
  GiNaC::matrix H(static_cast<unsigned>(n), static_cast<unsigned>(n));
  GiNaC::exmap zero;
  for (const auto& v : vars) zero[v] = 0;
  ex rebuilt = 0;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const ex h = e.diff(GiNaC::ex_to<GiNaC::symbol>(vars[i])).diff(GiNaC::ex_to<GiNaC::symbol>(vars[j])).expand();
      for (const auto& v : vars)
        if (contains_symbol(h, v)) return false;  // degree > 2
      if (!GiNaC::is_a<numeric>(h) || !GiNaC::ex_to<numeric>(h).is_rational()) return false;
      H(static_cast<unsigned>(i), static_cast<unsigned>(j)) = -GiNaC::ex_to<numeric>(h);  // -Hessian = -2P
      rebuilt += h * vars[i] * vars[j] / 2;
    }
  if (!(rebuilt - e).expand().is_zero()) return false;  // linear or constant terms present
  for (size_t k = 1; k <= n; ++k) {
    GiNaC::matrix m(static_cast<unsigned>(k), static_cast<unsigned>(k));
    for (size_t i = 0; i < k; ++i)
      for (size_t j = 0; j < k; ++j) m(static_cast<unsigned>(i), static_cast<unsigned>(j)) = H(static_cast<unsigned>(i), static_cast<unsigned>(j));
    const numeric minor = GiNaC::ex_to<numeric>(m.determinant());
    if (!minor.is_positive()) {
      r->kind = NegativityResult::Kind::Unproved;
      std::ostringstream os;
      os << "quadratic form, but leading principal minor " << k << " of -P is " << minor << " (not negative definite)";
      r->detail = os.str();
      return true;
    }
  }
  r->kind = NegativityResult::Kind::NegativeDefinite;
  r->detail = "quadratic form with -P positive definite (Sylvester's criterion, exact)";
  return true;
}

// Distributes the top-level product over those of its sums that hold a function call, without
// expanding anything else: s*(-k sign(s) - k s) -> -k s sign(s) - k s*s, so that sign(s)*s -> |s|
// can still match s as one expression.
ex distribute_top(const ex& e) {
  if (GiNaC::is_a<GiNaC::add>(e)) {
    GiNaC::exvector terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(distribute_top(e.op(i)));
    return GiNaC::add(terms);
  }
  if (!GiNaC::is_a<GiNaC::mul>(e)) return e;
  GiNaC::exvector sums{1};
  for (size_t i = 0; i < e.nops(); ++i) {
    const ex f = e.op(i);
    GiNaC::exvector next;
    if (GiNaC::is_a<GiNaC::add>(f) && has_functions(f))
      for (const auto& s : sums)
        for (size_t j = 0; j < f.nops(); ++j) next.push_back(s * f.op(j));
    else
      for (const auto& s : sums) next.push_back(s * f);
    sums = next;
  }
  return GiNaC::add(sums);
}

// Every term -c |.|^a or -c (.)^(2m) with c > 0 (as the expression stands, not expanded). Factors
// free of `vars` form c and are evaluated at `values` (gains stay symbols until then, so that
// k s + k sign(s) is not merged into one sum by k = 1).
bool sum_of_nonpositive_terms(const ex& x, const std::vector<ex>& vars, const GiNaC::exmap& values) {
  auto state_free = [&](const ex& f) {
    for (const auto& v : vars)
      if (contains_symbol(f, v)) return false;
    return true;
  };
  auto term_ok = [&](const ex& t) {
    ex coefficient = 1;
    auto factor_ok = [&](const ex& f) {
      if (state_free(f)) {
        coefficient *= f;
        return true;
      }
      if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<numeric>(f.op(1))) {
        const numeric p = GiNaC::ex_to<numeric>(f.op(1));
        if (p.is_even()) return true;
        return GiNaC::is_a<GiNaC::function>(f.op(0)) && GiNaC::ex_to<GiNaC::function>(f.op(0)).get_name() == "abs";
      }
      return GiNaC::is_a<GiNaC::function>(f) && GiNaC::ex_to<GiNaC::function>(f).get_name() == "abs";
    };
    bool ok = true;
    if (GiNaC::is_a<GiNaC::mul>(t))
      for (size_t i = 0; i < t.nops(); ++i) ok = ok && factor_ok(t.op(i));
    else
      ok = factor_ok(t);
    numeric c;
    return ok && numeric_value(substitute(coefficient, values), &c) && c.is_negative();
  };
  if (GiNaC::is_a<GiNaC::add>(x)) {
    for (size_t i = 0; i < x.nops(); ++i)
      if (!term_ok(x.op(i))) return false;
    return true;
  }
  return term_ok(x);
}

}  // namespace

NegativityResult check_negative(const ex& vdot, const std::vector<ex>& vars, const GiNaC::exmap& values,
                                unsigned seed, int samples) {
  NegativityResult r;
  const ex v = simplify_sign_products(canonical_simplify(substitute(vdot, values)));
  if (v.is_zero()) {
    r.kind = NegativityResult::Kind::NegativeSemidefinite;
    r.detail = "V' is identically zero";
    return r;
  }
  if (quadratic_form(v, vars, &r) && r.holds()) return r;
  const ex structured = simplify_sign_products(distribute_top(vdot));
  if (sum_of_nonpositive_terms(structured, vars, values) || sum_of_nonpositive_terms(v.expand(), vars, values)) {
    r.kind = NegativityResult::Kind::NegativeSemidefinite;
    r.detail = "every term of V' is -c|.| or -c(.)^2 with c > 0 (negative semidefinite, proved term by term)";
    return r;
  }
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> coord(-2.0, 2.0);
  for (int k = 0; k < samples; ++k) {
    GiNaC::exmap point;
    for (const auto& s : vars) point[s] = numeric(static_cast<long>(coord(rng) * 1000)) / 1000;
    try {
      const numeric val = evaluate_float(v, point, 30);
      if (val.is_positive() && val > numeric(1, 1000000)) {
        std::ostringstream os;
        os << "V' = " << val.to_double() << " > 0 at";
        for (const auto& s : vars) os << " " << GiNaC::ex_to<GiNaC::symbol>(s).get_name() << " = " << GiNaC::ex_to<numeric>(point[s]).to_double();
        r.kind = NegativityResult::Kind::Refuted;
        r.detail = os.str();
        return r;
      }
    } catch (const std::exception&) {
      continue;  // a singular point: skip it
    }
  }
  if (r.detail.empty()) r.detail = "no proof found, and no counterexample in " + std::to_string(samples) + " random points";
  r.kind = NegativityResult::Kind::Unproved;
  return r;
}

}  // namespace lawgen

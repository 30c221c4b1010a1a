#include "check/hurwitz_region.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "check/structure.hpp"  // printable
#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

// Plain text of an expression that may hold constants (pi, from an equilibrium at pi/2).
std::string text_of(const ex& e) { return emit::to_text(printable(e)); }

// +1 when `e` (a polynomial) is > 0 at every point where the `positive` symbols are > 0 and the
// others are anything, -1 when < 0 there, 0 when its sign is not evident term by term. A term
// whose other symbols appear to even powers only is >= 0 (with a positive coefficient); a sum of
// such terms is > 0 when one of them is > 0.
int evident_sign(const ex& e, const std::set<ex, GiNaC::ex_is_less>& positive) {
  const ex p = e.expand();
  if (GiNaC::is_a<numeric>(p)) return p.is_zero() ? 0 : GiNaC::ex_to<numeric>(p).is_negative() ? -1 : 1;
  const auto terms = GiNaC::is_a<GiNaC::add>(p) ? std::vector<ex>(p.begin(), p.end()) : std::vector<ex>{p};
  int sign = 0;
  bool strict = false;
  for (const ex& term : terms) {
    numeric coefficient = 1;
    bool term_strict = true;
    const auto factors = GiNaC::is_a<GiNaC::mul>(term) ? std::vector<ex>(term.begin(), term.end()) : std::vector<ex>{term};
    for (const ex& f : factors) {
      if (GiNaC::is_a<numeric>(f)) {
        coefficient *= GiNaC::ex_to<numeric>(f);
        continue;
      }
      const bool is_power = GiNaC::is_a<GiNaC::power>(f);
      const ex base = is_power ? f.op(0) : f;
      const ex exponent = is_power ? f.op(1) : ex(1);
      if (base.is_equal(GiNaC::Pi) && exponent.info(GiNaC::info_flags::integer)) continue;
      if (!GiNaC::is_a<GiNaC::symbol>(base) || !exponent.info(GiNaC::info_flags::integer)) return 0;
      if (positive.count(base)) continue;
      if (!exponent.info(GiNaC::info_flags::even)) return 0;
      term_strict = false;
    }
    const int s = coefficient.is_negative() ? -1 : 1;
    if (sign != 0 && s != sign) return 0;
    sign = s;
    strict = strict || term_strict;
  }
  return strict ? sign : 0;
}

// The factors of the polynomial `e` with their multiplicities, each oriented, and the sign the
// orientation and the numeric content contribute.
std::vector<std::pair<ex, int>> factors_of(const ex& e, int& sign) {
  sign = 1;
  std::vector<std::pair<ex, int>> out;
  const ex f = GiNaC::factor(e.expand());
  const auto parts = GiNaC::is_a<GiNaC::mul>(f) ? std::vector<ex>(f.begin(), f.end()) : std::vector<ex>{f};
  for (const ex& part : parts) {
    if (GiNaC::is_a<numeric>(part)) {
      if (GiNaC::ex_to<numeric>(part).is_negative()) sign = -sign;
      continue;
    }
    const bool is_power = GiNaC::is_a<GiNaC::power>(part) && part.op(1).info(GiNaC::info_flags::posint);
    const int k = is_power ? GiNaC::ex_to<numeric>(part.op(1)).to_int() : 1;
    const auto [base, s] = oriented((is_power ? part.op(0) : part).expand());
    if (s < 0 && k % 2 == 1) sign = -sign;
    out.push_back({base, k});
  }
  return out;
}

// Conditions past this many terms are not factored (multivariate factoring explodes) nor
// printed: unless their sign is evident term by term, the region is then left to the grid,
// saying why. Factors whose coefficients are larger than kMaxCoefficientTerms in all get no
// Hurwitz determinants (they grow as the product of their coefficients).
constexpr size_t kMaxConditionTerms = 60;
constexpr size_t kMaxCoefficientTerms = 60;
// Past this many terms in the linearization's entries (numerators, expanded) the characteristic
// polynomial alone takes tens of seconds: a deterministic bound, not a timer, so that the report
// is the same on every machine.
constexpr size_t kMaxEntryTerms = 120;

size_t terms(const ex& e) { return GiNaC::is_a<GiNaC::add>(e) ? e.nops() : 1; }

struct Builder {
  std::set<ex, GiNaC::ex_is_less> positive;
  std::vector<HurwitzRegion::Condition> conditions;
  std::string never;     // the first reason the region is empty
  std::string too_big;   // the first condition too large to reduce

  // Records `e > 0`, reduced to the factors whose sign is not evident.
  void require_positive(const ex& polynomial, const std::string& what) {
    if (!never.empty() || !too_big.empty()) return;
    const ex e = polynomial.expand();
    if (e.is_zero()) {
      never = what + " vanishes for every value of the parameters";
      return;
    }
    const int evident = evident_sign(e, positive);
    if (evident > 0) return;
    if (evident < 0) {
      never = what + " is negative for every value of the parameters in their declared domain";
      return;
    }
    if (terms(e) > kMaxConditionTerms) {
      too_big = what + " has " + std::to_string(terms(e)) + " terms, no evident sign";
      return;
    }
    int sign = 1;
    ex rest = 1;
    for (const auto& [base, k] : factors_of(e, sign)) {
      const int s = evident_sign(base, positive);
      if (s != 0) {
        if (s < 0 && k % 2 == 1) sign = -sign;
      } else if (k % 2 == 0) {
        add({base, true});
      } else {
        rest *= base;
      }
    }
    if (rest == 1) {
      if (sign < 0) never = what + " is negative for every value of the parameters in their declared domain";
      return;
    }
    add({sign < 0 ? (-rest).expand() : rest.expand(), false});
  }

  void add(HurwitzRegion::Condition c) {
    c.expr = c.expr.expand();
    const std::string text = text_of(c.expr);
    for (const auto& other : conditions)
      if (other.nonzero_only == c.nonzero_only && text_of(other.expr) == text) return;
    conditions.push_back(c);
  }
};

// Liénard–Chipart for the factor `b` of degree d in s: with its leading coefficient made
// positive, every coefficient > 0 and the Hurwitz determinants Δ_{d-1}, Δ_{d-3}, ... > 0.
void lienard_chipart(const ex& b, const GiNaC::symbol& s, Builder& out) {
  const int d = b.degree(s);
  std::vector<ex> a(static_cast<size_t>(d) + 1);
  for (int k = 0; k <= d; ++k) a[static_cast<size_t>(k)] = b.coeff(s, d - k).expand();
  // A leading coefficient of unknown sign: multiply through by it (it is nonzero wherever the
  // matrix is defined, the characteristic polynomial being monic).
  const int lead_sign = evident_sign(a[0], out.positive);
  const ex scale = lead_sign > 0 ? ex(1) : lead_sign < 0 ? ex(-1) : a[0];
  for (auto& c : a) c = (c * scale).expand();
  // Printed with its leading coefficient positive when that sign is evident (s, not -s).
  ex shown = 0;
  for (int k = 0; k <= d; ++k) shown += a[static_cast<size_t>(k)] * GiNaC::pow(s, d - k);
  const std::string text = text_of(lead_sign != 0 ? shown : b);
  const std::string factor_text = text.size() <= 80 ? "the factor " + text : "a factor of degree " + std::to_string(d);
  if (a[static_cast<size_t>(d)].is_zero()) {
    out.never = "s = 0 is a root for every value of the parameters";
    return;
  }
  for (int k = 1; k <= d; ++k)
    out.require_positive(a[static_cast<size_t>(k)],
                         "the coefficient of s^" + std::to_string(d - k) + " in " + factor_text);
  auto coefficient = [&](int i) { return i < 0 || i > d ? ex(0) : a[static_cast<size_t>(i)]; };
  size_t size = 0;
  for (const auto& c : a) size += terms(c);
  if (d > 8 || size > kMaxCoefficientTerms) {
    if (out.never.empty() && out.too_big.empty() && d >= 3)
      out.too_big = factor_text + " has " + std::to_string(size) + " terms in its coefficients";
    return;
  }
  for (int m = d - 1; m >= 2 && out.never.empty() && out.too_big.empty(); m -= 2) {
    GiNaC::matrix h(static_cast<unsigned>(m), static_cast<unsigned>(m));
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j) h(static_cast<unsigned>(i), static_cast<unsigned>(j)) = coefficient(2 * (j + 1) - (i + 1));
    out.require_positive(h.determinant().expand(), "the Hurwitz determinant Δ" + std::to_string(m) + " of " + factor_text);
  }
}

}  // namespace

// sign(x) and sign_nz(x) of an x whose sign is evident in the domain (sign_nz(g) = 1 for a
// positive g: the hover thrust shifted away from 0 is g + delta) as the number they are.
struct EvidentSigns : GiNaC::map_function {
  const std::set<ex, GiNaC::ex_is_less>& positive;
  explicit EvidentSigns(const std::set<ex, GiNaC::ex_is_less>& p) : positive(p) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::function>(e) && e.nops() == 1) {
      const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
      if (name == "sign" || name == "sign_nz")
        if (const int sign = evident_sign(e.op(0), positive); sign != 0) return sign;
    }
    return e.map(*this);
  }
};

HurwitzRegion hurwitz_region(const GiNaC::matrix& matrix, const std::vector<ex>& positive, size_t max_terms) {
  HurwitzRegion r;
  Builder b;
  for (const auto& p : positive) b.positive.insert(p);
  EvidentSigns evident(b.positive);
  GiNaC::matrix a = matrix;
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) a(i, j) = evident(a(i, j));
  size_t entry_terms = 0;
  for (unsigned i = 0; i < a.rows(); ++i)
    for (unsigned j = 0; j < a.cols(); ++j) entry_terms += terms(a(i, j).normal().numer().expand());
  if (entry_terms > kMaxEntryTerms) {
    r.reason = "the linearization's entries have " + std::to_string(entry_terms) + " terms in all (more than " +
               std::to_string(kMaxEntryTerms) + ")";
    return r;
  }
  const GiNaC::symbol s("s");
  const ex nd = a.charpoly(s).normal().numer_denom();
  // det(sI - A) = N(s) / D with D free of s: the roots are N's.
  const ex n = nd.op(0).expand();
  if (n.nops() > max_terms) {
    r.reason = "the characteristic polynomial has " + std::to_string(n.nops()) + " terms (more than " +
               std::to_string(max_terms) + ")";
    return r;
  }
  int sign = 1;
  for (const auto& [factor, k] : factors_of(n, sign)) {
    (void)k;  // a repeated factor has the same roots
    if (factor.degree(s) >= 1) lienard_chipart(factor, s, b);
  }
  for (const ex& p : positive)
    for (const auto& c : b.conditions)
      if (c.expr.has(p)) {
        r.positive.push_back(p);
        break;
      }
  std::sort(b.conditions.begin(), b.conditions.end(), [](const auto& x, const auto& y) {
    const std::string tx = text_of(x.expr), ty = text_of(y.expr);
    return tx.size() != ty.size() ? tx.size() < ty.size() : tx < ty;
  });
  if (!b.never.empty()) {
    r.kind = HurwitzRegion::Kind::kNever;
    r.reason = b.never;
  } else if (!b.too_big.empty()) {
    r.reason = b.too_big;
  } else {
    r.kind = b.conditions.empty() ? HurwitzRegion::Kind::kAlways : HurwitzRegion::Kind::kConditions;
    r.conditions = std::move(b.conditions);
  }
  return r;
}

bool HurwitzRegion::contains(const GiNaC::exmap& values) const {
  switch (kind) {
    case Kind::kAlways: return true;
    case Kind::kNever: return false;
    case Kind::kNotComputed: throw std::invalid_argument("the Hurwitz region was not computed: " + reason);
    case Kind::kConditions: break;
  }
  for (const auto& c : conditions) {
    const ex v = c.expr.subs(values).normal();
    if (!GiNaC::is_a<numeric>(v)) throw std::invalid_argument("the point leaves a parameter of " + text_of(c.expr) + " free");
    const numeric x = GiNaC::ex_to<numeric>(v);
    if (c.nonzero_only ? x.is_zero() : !x.is_positive()) return false;
  }
  return true;
}

std::string HurwitzRegion::text() const {
  std::string domain;
  for (const auto& p : positive) domain += (domain.empty() ? "" : ", ") + text_of(p);
  switch (kind) {
    case Kind::kAlways: return "Hurwitz for every value of the parameters in their declared domain";
    case Kind::kNever: return "Hurwitz for no value of the parameters: " + reason;
    case Kind::kNotComputed: return "not computed symbolically: " + reason;
    case Kind::kConditions: break;
  }
  std::string out = "Hurwitz iff ";
  for (size_t i = 0; i < conditions.size(); ++i)
    out += (i ? " ∧ " : "") + text_of(conditions[i].expr) + (conditions[i].nonzero_only ? " ≠ 0" : " > 0");
  if (!domain.empty()) out += " (with " + domain + " > 0 as declared)";
  return out;
}

std::string HurwitzRegion::brief() const {
  switch (kind) {
    case Kind::kAlways: return "Hurwitz for every value";
    case Kind::kNever: return "Hurwitz for no value";
    case Kind::kNotComputed: return "not computed";
    case Kind::kConditions: break;
  }
  return "Hurwitz exactly where " + std::to_string(conditions.size()) + " polynomial condition(s) on the parameters hold";
}

std::string HurwitzRegion::kind_name() const {
  switch (kind) {
    case Kind::kAlways: return "always";
    case Kind::kConditions: return "conditions";
    case Kind::kNever: return "never";
    case Kind::kNotComputed: break;
  }
  return "not_computed";
}

}  // namespace lawgen

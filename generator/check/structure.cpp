#include "check/structure.hpp"

#include <random>
#include <utility>
#include <stdexcept>

#include "check/hurwitz.hpp"
#include "check/identity.hpp"
#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

unsigned dim(const ExVector& v) { return static_cast<unsigned>(v.size()); }

GiNaC::matrix columns(const std::vector<ExVector>& cols) {
  GiNaC::matrix m(dim(cols.front()), static_cast<unsigned>(cols.size()));
  for (unsigned j = 0; j < cols.size(); ++j)
    for (unsigned i = 0; i < dim(cols[j]); ++i) m(i, j) = cols[j][i];
  return m;
}

// GiNaC::factor's result with every factor expanded and oriented. Its factors come back partly
// collected and with either sign, depending on GiNaC's term order, which changes from run to run;
// this form does not, so the report is byte-identical on regeneration.
ex canonical_factors(const ex& e) {
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    ex r = 1;
    for (size_t i = 0; i < e.nops(); ++i) r *= canonical_factors(e.op(i));
    return r;
  }
  if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex exponent = e.op(1);
    if (!exponent.info(GiNaC::info_flags::integer)) return GiNaC::pow(canonical_factors(e.op(0)), exponent);
    const auto [base, sign] = oriented(e.op(0).expand());
    return GiNaC::pow(base, exponent) * GiNaC::pow(sign, exponent);
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    const auto [p, sign] = oriented(e.expand());
    return sign * p;
  }
  return e;
}

ex derivative_along(const ex& e, const ExVector& x, const ExVector& v) {
  ex r = 0;
  for (size_t j = 0; j < x.size(); ++j) r += e.diff(GiNaC::ex_to<GiNaC::symbol>(x[j])) * v[j];
  return r;
}

std::string field_name(size_t k) {
  return k == 0 ? "g" : k == 1 ? "ad_f g" : "ad_f^" + std::to_string(k) + " g";
}

// States that appear inside a function's argument (angles, under sin and cos).
bool under_function(const ex& e, const ex& s) {
  if (GiNaC::is_a<GiNaC::function>(e))
    for (size_t i = 0; i < e.nops(); ++i)
      if (contains_symbol(e.op(i), s)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (under_function(e.op(i), s)) return true;
  return false;
}

// A test point: angles (states under sin and cos) rotated from their equilibrium values by angles
// with rational sine and cosine, the other states shifted by small distinct rationals. Every
// sin/cos of an integer combination of angles plus a multiple of pi/2 is then an exact rational.
struct TestPoint {
  GiNaC::exmap others;                       // non-angle state -> value
  std::vector<std::pair<ex, ex>> rotations;  // angle state -> cos + I sin of its rotation
  GiNaC::exmap equilibrium;                  // angle state -> its equilibrium value
  std::string text;
};

struct NotExact {};

// e at the point, exactly; throws NotExact when a function of the angles is not of that form.
ex at_point(const ex& e, const TestPoint& p) {
  if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    bool on_angle = false;
    for (const auto& [a, z] : p.rotations) on_angle = on_angle || contains_symbol(e, a);
    if (on_angle) {
      if (name != "sin" && name != "cos") throw NotExact{};
      const ex arg = substitute(at_point(e.op(0), p), p.others).expand();
      ex z = 1, rest = arg;
      for (const auto& [a, rot] : p.rotations) {
        const ex k = arg.coeff(a, 1);
        if (!k.info(GiNaC::info_flags::integer)) throw NotExact{};
        rest -= k * a;
        z *= GiNaC::pow(rot, k);
      }
      rest = substitute(rest, p.equilibrium).expand();
      for (const auto& [a, rot] : p.rotations)
        if (contains_symbol(rest, a)) throw NotExact{};
      // The angles are their equilibrium values plus the rotations: the equilibrium part joins rest.
      ex shift = 0;
      for (const auto& [a, rot] : p.rotations) shift += arg.coeff(a, 1) * p.equilibrium.at(a);
      const ex c = GiNaC::cos(rest + shift), s = GiNaC::sin(rest + shift);
      if (!GiNaC::is_a<GiNaC::numeric>(c) || !GiNaC::is_a<GiNaC::numeric>(s)) throw NotExact{};
      z = (z * (c + GiNaC::I * s)).expand();
      if (!GiNaC::is_a<GiNaC::numeric>(z)) throw NotExact{};
      const GiNaC::numeric zn = GiNaC::ex_to<GiNaC::numeric>(z);
      return name == "cos" ? zn.real() : zn.imag();
    }
  }
  if (e.nops() == 0) return substitute(e, p.others);
  GiNaC::exvector ops;
  for (size_t i = 0; i < e.nops(); ++i) ops.push_back(at_point(e.op(i), p));
  return rebuild(e, ops);
}

std::vector<TestPoint> exact_points(const ExVector& x, const std::vector<ExVector>& fields,
                                    const GiNaC::exmap& equilibrium) {
  std::vector<bool> angle(x.size(), false);
  for (size_t i = 0; i < x.size(); ++i)
    for (const auto& v : fields)
      for (const auto& e : v) angle[i] = angle[i] || under_function(e, x[i]);
  // Pythagorean triples: rotations with rational cos and sin.
  static const int triples[][3] = {{4, 3, 5}, {5, 12, 13}, {-8, 15, 17}, {7, -24, 25}, {-20, -21, 29}, {12, 5, 13}};
  std::vector<TestPoint> points;
  for (int k = 0; k < 6; ++k) {
    TestPoint p;
    for (size_t i = 0; i < x.size(); ++i) {
      const int m = k + static_cast<int>(i);
      if (angle[i]) {
        const auto& t = triples[m % 6];
        p.rotations.push_back({x[i], GiNaC::numeric(t[0], t[2]) + GiNaC::I * GiNaC::numeric(t[1], t[2])});
        p.equilibrium[x[i]] = equilibrium.at(x[i]);
        p.text += (p.text.empty() ? "" : ", ") + symbol_name(x[i]) + " = " + emit::to_text(printable(equilibrium.at(x[i]))) +
                  " + atan2(" + std::to_string(t[1]) + ", " + std::to_string(t[0]) + ")";
      } else {
        const ex v = equilibrium.at(x[i]) + GiNaC::numeric(m % 5 + 1, k + 2);
        p.others[x[i]] = v;
        p.text += (p.text.empty() ? "" : ", ") + symbol_name(x[i]) + " = " + emit::to_text(printable(v));
      }
    }
    points.push_back(p);
  }
  return points;
}

// Points at random: each angle at a rotation (1 - t^2, 2t)/(1 + t^2) of rational t, the other
// states random rationals, numerators and denominators below 2^31 (fixed seed: reproducible).
std::vector<TestPoint> random_points(const ExVector& x, const std::vector<ExVector>& fields, int count) {
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<long> num(-(1L << 31), 1L << 31), den(1, 1L << 31);
  auto rational = [&]() { return GiNaC::numeric(num(rng)) / GiNaC::numeric(den(rng)); };
  std::vector<TestPoint> points;
  for (int k = 0; k < count; ++k) {
    TestPoint p;
    for (const auto& xi : x) {
      bool angle = false;
      for (const auto& v : fields)
        for (const auto& e : v) angle = angle || under_function(e, xi);
      if (angle) {
        const GiNaC::numeric t = rational(), q = 1 + t * t;
        p.rotations.push_back({xi, (1 - t * t) / q + GiNaC::I * (2 * t) / q});
        p.equilibrium[xi] = 0;
      } else {
        p.others[xi] = rational();
      }
    }
    p.text = "a random point";
    points.push_back(p);
  }
  return points;
}

// det[cols] at `point` (parameters at their defaults), when it evaluates to an exact rational.
std::optional<GiNaC::numeric> det_at(const std::vector<ExVector>& cols, const TestPoint& point,
                                     const GiNaC::exmap& defaults) {
  try {
    std::vector<ExVector> at;
    for (const auto& c : cols) {
      ExVector v;
      for (const auto& e : c) v.push_back(at_point(substitute(e, defaults), point).normal());
      at.push_back(v);
    }
    const ex d = columns(at).determinant().normal();
    if (GiNaC::is_a<GiNaC::numeric>(d) && GiNaC::ex_to<GiNaC::numeric>(d).is_rational())
      return GiNaC::ex_to<GiNaC::numeric>(d);
  } catch (const NotExact&) {
    // A function the point does not make exact: try the next point.
  } catch (const std::exception&) {
    // A pole of the model at that point (a singular mass matrix): try the next point.
  }
  return std::nullopt;
}

}  // namespace

ex printable(const ex& e) {
  static const GiNaC::realsymbol pi("pi", "\\pi");
  return e.subs(GiNaC::Pi == pi);
}

std::pair<ex, int> oriented(const ex& p) {
  const ex minus = (-p).expand();
  return emit::to_text(printable(minus)) < emit::to_text(printable(p)) ? std::pair<ex, int>{minus, -1}
                                                                       : std::pair<ex, int>{p, 1};
}

ExVector lie_bracket(const ExVector& f, const ExVector& g, const ExVector& x) {
  if (f.size() != x.size() || g.size() != x.size()) throw std::invalid_argument("lie_bracket: sizes differ");
  ExVector r;
  for (size_t i = 0; i < x.size(); ++i) r.push_back((derivative_along(g[i], x, f) - derivative_along(f[i], x, g)).normal());
  return r;
}

LinearControllability linear_controllability(const ExVector& x, const ExVector& rhs, const ExVector& u,
                                             const GiNaC::exmap& point, const GiNaC::exmap& defaults) {
  LinearControllability lc;
  lc.n = dim(x);
  const unsigned m = dim(u);
  // The linearization at the equilibrium, by the one Jacobian the stability checks use too.
  lc.A = jacobian_at(rhs, x, point);
  lc.B = jacobian_at(rhs, u, point);
  GiNaC::matrix C(lc.n, lc.n * m), block = lc.B;
  for (unsigned k = 0; k < lc.n; ++k) {
    for (unsigned i = 0; i < lc.n; ++i)
      for (unsigned j = 0; j < m; ++j) C(i, k * m + j) = block(i, j).normal();
    block = lc.A.mul(block);
  }
  GiNaC::matrix at_defaults(lc.n, lc.n * m);
  for (unsigned i = 0; i < lc.n; ++i)
    for (unsigned j = 0; j < lc.n * m; ++j) at_defaults(i, j) = substitute(C(i, j), defaults).normal();
  lc.rank_at_defaults = at_defaults.rank();
  lc.symbolic_rank = C.rank();
  if (m == 1) lc.determinant = canonical_factors(GiNaC::factor(C.determinant().normal()));
  return lc;
}

FeedbackLinearization feedback_linearization(const ExVector& x, const ExVector& f, const ExVector& g,
                                             const GiNaC::exmap& equilibrium, const GiNaC::exmap& defaults) {
  FeedbackLinearization fl;
  const size_t n = x.size();
  // The brackets are computed with the parameters at their defaults (symbolic in the states):
  // with symbolic parameters the fields of a double pendulum grow too large to normalize quickly.
  ExVector f0, g0;
  for (size_t i = 0; i < n; ++i) {
    f0.push_back(substitute(f[i], defaults).normal());
    g0.push_back(substitute(g[i], defaults).normal());
  }
  fl.distribution.push_back(g0);
  for (size_t k = 1; k < n; ++k) fl.distribution.push_back(lie_bracket(f0, fl.distribution.back(), x));
  TestPoint at_equilibrium;
  at_equilibrium.others = equilibrium;
  const auto rank_n = det_at(fl.distribution, at_equilibrium, defaults);
  fl.full_rank = rank_n && !rank_n->is_zero();
  if (!fl.full_rank) {
    fl.reason = "rank [g, ad_f g, ..., ad_f^" + std::to_string(n - 1) + " g] < " + std::to_string(n) +
                " at the equilibrium: not feedback linearizable there";
    fl.decided = true;
    return fl;
  }
  const std::vector<ExVector> span(fl.distribution.begin(), fl.distribution.end() - 1);
  std::string span_text = "span{g";
  for (size_t k = 1; k + 1 < n; ++k) span_text += ", " + field_name(k);
  span_text += "}";
  const auto points = exact_points(x, fl.distribution, equilibrium);
  constexpr int kRandomPoints = 6;
  for (size_t i = 0; i < span.size(); ++i)
    for (size_t j = i + 1; j < span.size(); ++j) {
      std::vector<ExVector> cols = span;
      cols.push_back(lie_bracket(span[i], span[j], x));
      const std::string bracket = "[" + field_name(i) + ", " + field_name(j) + "]";
      for (const auto& p : points) {
        const auto d = det_at(cols, p, defaults);
        if (d && !d->is_zero()) {
          fl.decided = true;
          fl.reason = "distribution not involutive: " + bracket + " is not in " + span_text + " (det[" + span_text.substr(5, span_text.size() - 6) +
                      ", " + bracket + "] = " + emit::to_text(*d) + " at " + p.text + ", parameters at their defaults)";
          return fl;
        }
      }
      // Zero at the small points: zero at random rational points too, or a witness there. As in
      // check_identity's exact random method, k zeros of a nonzero rational function of degree d
      // at points from a set of size S = 2^31 happen with probability <= (d/S)^k.
      int zeros = 0;
      for (const auto& p : random_points(x, fl.distribution, kRandomPoints)) {
        const auto d = det_at(cols, p, defaults);
        if (d && !d->is_zero()) {
          fl.decided = true;
          fl.reason = "distribution not involutive: " + bracket + " is not in " + span_text + " (det[" +
                      span_text.substr(5, span_text.size() - 6) + ", " + bracket + "] is nonzero at " + p.text +
                      ", parameters at their defaults)";
          return fl;
        }
        zeros += d.has_value();
      }
      if (zeros < kRandomPoints) {
        fl.reason = "involutivity undecided: det[..., " + bracket + "] could not be evaluated exactly at enough points";
        return fl;
      }
      fl.reason += (fl.reason.empty() ? "" : ", ") + bracket;
    }
  fl.decided = true;
  fl.involutive = true;
  fl.reason = span_text + " is involutive: " +
              (fl.reason.empty() ? "a single field"
                                 : "every bracket (" + fl.reason + ") is in the span, its determinant with the span 0 exactly at " +
                                       std::to_string(kRandomPoints) + " random rational points each, parameters at their defaults");

  // The annihilator of the span, now with symbolic parameters: w_k = det[span, e_k]; constant
  // after dividing by its first nonzero entry, it is the differential of h = w . (x - x0).
  std::vector<ExVector> symbolic_span{g};
  while (symbolic_span.size() + 1 < n) symbolic_span.push_back(lie_bracket(f, symbolic_span.back(), x));
  ExVector w;
  for (size_t k = 0; k < n; ++k) {
    std::vector<ExVector> cols = symbolic_span;
    ExVector e(n, 0);
    e[k] = 1;
    cols.push_back(e);
    w.push_back(canonical_simplify(columns(cols).determinant()));
  }
  size_t lead = 0;
  while (lead < n && w[lead].is_zero()) ++lead;
  ex h = 0;
  for (size_t k = 0; k < n; ++k) {
    const ex ratio = canonical_simplify(w[k] / w[lead]);
    for (const auto& xi : x)
      if (contains_symbol(ratio, xi)) {
        fl.output_note = "the annihilator of the span is not constant (it depends on " + symbol_name(xi) +
                         "): the linearizing output, a solution of dh . ad_f^k g = 0, is not found by this step";
        return fl;
      }
    h += ratio * (x[k] - equilibrium.at(x[k]));
  }
  // Check: L_g L_f^k h = 0 for k < n-1 and L_g L_f^(n-1) h != 0 at the equilibrium.
  ex lf = h;
  for (size_t k = 0; k < n; ++k) {
    const ex lg = canonical_simplify(derivative_along(lf, x, g));
    const bool last = k + 1 == n;
    const ex at = substitute(substitute(lg, defaults), equilibrium).normal();
    if (!last && !check_identity(lg, 0).holds)
      throw std::logic_error("feedback_linearization: the output's L_g L_f^k h is not zero below n - 1");
    if (last && at.is_zero())
      throw std::logic_error("feedback_linearization: the output's relative degree is not n at the equilibrium");
    lf = canonical_simplify(derivative_along(lf, x, f));
  }
  fl.output = h;
  fl.output_note = "h = " + emit::to_text(printable(h)) + " (the annihilator of " + span_text +
                   ", constant), relative degree " + std::to_string(n) + " = n: checked";
  return fl;
}

}  // namespace lawgen

#include "check/hurwitz.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using GiNaC::numeric;

std::string HurwitzResult::summary() const {
  std::ostringstream os;
  os << "characteristic polynomial ";
  const size_t n = charpoly.size() - 1;
  bool first = true;
  for (size_t i = 0; i <= n; ++i) {
    const numeric c = charpoly[i];
    if (c.is_zero()) continue;
    const size_t k = n - i;
    os << (first ? (c.is_negative() ? "-" : "") : (c.is_negative() ? " - " : " + "));
    const numeric a = GiNaC::abs(c);
    if (a != 1 || k == 0) os << a << (k ? "*" : "");
    if (k) os << "s" << (k > 1 ? "^" + std::to_string(k) : "");
    first = false;
  }
  if (hurwitz) {
    os << ": Hurwitz";
  } else if (right_half_plane_roots > 0) {
    os << ": not Hurwitz, " << right_half_plane_roots << " root(s) in the right half-plane (unstable)";
    if (imaginary_axis_roots > 0) os << " and " << imaginary_axis_roots << " on the imaginary axis";
  } else {
    os << ": inconclusive by linearization, " << imaginary_axis_roots
       << " root(s) on the imaginary axis and none in the right half-plane";
  }
  if (!roots.empty()) {
    os << "; roots";
    for (size_t i = 0; i < roots.size(); ++i) {
      char buf[64];
      // Printing only: multiple roots split numerically by ~eps^(1/m). The counts above are exact.
      const double re = std::fabs(roots[i].first) < 1e-6 ? 0.0 : roots[i].first;
      const double im = roots[i].second;
      const double tiny = 1e-2 * std::max(1.0, std::hypot(re, im));
      if (im > tiny) {
        std::snprintf(buf, sizeof buf, "%.3g ± %.3gi", re, im);
      } else if (im < -tiny) {
        continue;  // printed with its conjugate
      } else {
        std::snprintf(buf, sizeof buf, "%.3g", re);
      }
      os << (i ? ", " : " ") << buf;
    }
  }
  return os.str();
}

namespace {

// Roots of a monic polynomial as eigenvalues of its companion matrix: for the report only; the
// counts are exact (below).
std::vector<std::pair<double, double>> numeric_roots(const std::vector<numeric>& p) {
  const size_t n = p.size() - 1;
  if (n == 0) return {};
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (size_t j = 0; j < n; ++j) c(0, static_cast<Eigen::Index>(j)) = -p[j + 1].to_double();
  for (size_t i = 1; i < n; ++i) c(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i - 1)) = 1;
  Eigen::EigenSolver<Eigen::MatrixXd> es(c, false);
  std::vector<std::pair<double, double>> r;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i) r.push_back({es.eigenvalues()(i).real(), es.eigenvalues()(i).imag()});
  std::sort(r.begin(), r.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second > b.second;
  });
  return r;
}

int degree_in(const ex& p, const ex& x) { return p.is_zero() ? -1 : p.degree(x); }

numeric coefficient(const ex& p, const ex& x, int k) { return GiNaC::ex_to<numeric>(p.expand().coeff(x, k)); }

// The sign of a rational function of eps as eps -> 0+: that of the lowest-order terms.
int sign_at_zero_plus(const ex& e, const ex& eps) {
  const ex nd = e.normal().numer_denom();
  int sign = 1;
  for (int i = 0; i < 2; ++i) {
    const ex poly = nd.op(static_cast<size_t>(i)).expand();
    if (poly.is_zero()) return 0;
    const numeric low = GiNaC::ex_to<numeric>(poly.coeff(eps, poly.ldegree(eps)));
    sign *= low.is_negative() ? -1 : 1;
  }
  return sign;
}

// Right half-plane roots of `r`, which has no two roots z and -z (so none on the axis): Routh's
// array never has a zero row, and a vanishing pivot becomes eps -> 0+.
int right_half_plane_roots_of(const ex& r, const ex& s) {
  const int m = degree_in(r, s);
  if (m <= 0) return 0;
  const GiNaC::symbol eps("eps");
  const size_t width = static_cast<size_t>(m) / 2 + 1;
  std::vector<std::vector<ex>> rows(static_cast<size_t>(m) + 1, std::vector<ex>(width, 0));
  for (int k = m, j = 0; k >= 0; k -= 2, ++j) rows[0][static_cast<size_t>(j)] = coefficient(r, s, k);
  for (int k = m - 1, j = 0; k >= 0; k -= 2, ++j) rows[1][static_cast<size_t>(j)] = coefficient(r, s, k);
  std::vector<int> signs;
  for (size_t k = 0; k <= static_cast<size_t>(m); ++k) {
    if (k >= 2) {
      const ex& pivot = rows[k - 1][0];
      for (size_t j = 0; j + 1 < width; ++j)
        rows[k][j] = ((pivot * rows[k - 2][j + 1] - rows[k - 2][0] * rows[k - 1][j + 1]) / pivot).normal();
    }
    if (std::all_of(rows[k].begin(), rows[k].end(), [](const ex& e) { return e.is_zero(); }))
      throw std::logic_error("routh_hurwitz: a zero Routh row in a polynomial without mirrored roots");
    if (rows[k][0].is_zero()) rows[k][0] = eps;
    signs.push_back(sign_at_zero_plus(rows[k][0], eps));
  }
  int changes = 0;
  for (size_t k = 1; k < signs.size(); ++k) changes += signs[k] != signs[k - 1] ? 1 : 0;
  return changes;
}

// Distinct real roots of the square-free `f` in (-inf, 0), f(0) != 0: Sturm's theorem.
int negative_roots_squarefree(const ex& f, const ex& w) {
  std::vector<ex> chain = {f, f.diff(GiNaC::ex_to<GiNaC::symbol>(w))};
  while (degree_in(chain.back(), w) > 0) chain.push_back((-GiNaC::rem(chain[chain.size() - 2], chain.back(), w)).expand());
  auto variations = [&](bool at_minus_infinity) {
    int v = 0, last = 0;
    for (const ex& p : chain) {
      if (p.is_zero()) continue;
      numeric c = at_minus_infinity ? coefficient(p, w, degree_in(p, w)) : coefficient(p, w, 0);
      if (at_minus_infinity && degree_in(p, w) % 2 == 1) c = -c;
      const int sign = c.is_zero() ? 0 : c.is_negative() ? -1 : 1;
      if (sign == 0) continue;
      if (last != 0 && sign != last) ++v;
      last = sign;
    }
    return v;
  };
  return variations(true) - variations(false);
}

// Real roots of `f` in (-inf, 0), with multiplicity (f(0) != 0): the square-free parts of the
// successive gcd(g, g') hold the roots of multiplicity >= 1, >= 2, ...
int negative_roots(ex g, const ex& w) {
  int count = 0;
  while (degree_in(g, w) > 0) {
    const ex h = GiNaC::gcd(g, g.diff(GiNaC::ex_to<GiNaC::symbol>(w)).expand());
    count += negative_roots_squarefree(GiNaC::quo(g, h, w).expand(), w);
    g = h;
  }
  return count;
}

}  // namespace

HurwitzResult routh_hurwitz(const std::vector<numeric>& p) {
  if (p.empty() || p[0] != 1) throw std::invalid_argument("routh_hurwitz: polynomial must be monic");
  HurwitzResult r;
  r.charpoly = p;
  r.roots = numeric_roots(p);
  const int n = static_cast<int>(p.size()) - 1;
  const GiNaC::symbol s("s"), w("w");
  ex poly = 0, mirrored = 0;
  for (int k = 0; k <= n; ++k) {
    poly += p[static_cast<size_t>(n - k)] * GiNaC::pow(s, k);
    mirrored += p[static_cast<size_t>(n - k)] * GiNaC::pow(-s, k);
  }
  // q: the roots whose mirror image is a root too; q(-s) = +-q(s), so q(s) = s^k Q(s^2).
  const ex q = GiNaC::gcd(poly.expand(), mirrored.expand());
  const ex rest = GiNaC::quo(poly.expand(), q, s).expand();
  const int deg_q = degree_in(q, s), k = q.expand().ldegree(s);
  ex big_q = 0;
  for (int d = k; d <= deg_q; d += 2) big_q += coefficient(q, s, d) * GiNaC::pow(w, (d - k) / 2);
  r.imaginary_axis_roots = k + 2 * negative_roots(big_q.expand(), w);
  const int paired = (deg_q - r.imaginary_axis_roots) / 2;
  r.right_half_plane_roots = right_half_plane_roots_of(rest, s) + paired;
  r.left_half_plane_roots = n - r.right_half_plane_roots - r.imaginary_axis_roots;
  r.hurwitz = r.left_half_plane_roots == n;
  return r;
}

HurwitzResult routh_hurwitz(const GiNaC::matrix& a) {
  const GiNaC::realsymbol s("s");
  const ex cp = a.charpoly(s).expand();
  const int n = static_cast<int>(a.rows());
  std::vector<numeric> p;
  // GiNaC's charpoly is det(s*I - A) up to the sign (-1)^n.
  const ex lead = cp.coeff(s, n);
  for (int k = n; k >= 0; --k) {
    const ex c = (cp.coeff(s, k) / lead).normal();
    if (!GiNaC::is_a<numeric>(c) || !GiNaC::ex_to<numeric>(c).is_rational())
      throw std::invalid_argument("routh_hurwitz: the matrix is not rational");
    p.push_back(GiNaC::ex_to<numeric>(c));
  }
  return routh_hurwitz(p);
}

GiNaC::matrix jacobian_at(const std::vector<ex>& field, const std::vector<ex>& states, const GiNaC::exmap& point) {
  GiNaC::exmap at = point;
  for (const auto& s : states)
    if (!at.count(s)) at[s] = 0;
  GiNaC::matrix j(static_cast<unsigned>(field.size()), static_cast<unsigned>(states.size()));
  for (size_t c = 0; c < states.size(); ++c) {
    // d/d(state c) as a memoized derivative along the unit vector field of that state.
    std::vector<ex> unit(states.size(), 0);
    unit[c] = 1;
    LieDerivative partial(states, unit);
    for (size_t r = 0; r < field.size(); ++r)
      j(static_cast<unsigned>(r), static_cast<unsigned>(c)) = substitute(partial(field[r]), at).normal();
  }
  return j;
}

}  // namespace lawgen

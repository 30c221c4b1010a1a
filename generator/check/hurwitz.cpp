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
  if (hurwitz) os << ": Hurwitz";
  else if (right_half_plane_roots > 0) os << ": not Hurwitz, " << right_half_plane_roots << " root(s) in the right half-plane";
  else os << ": not Hurwitz";
  if (!roots.empty()) {
    os << "; roots";
    for (size_t i = 0; i < roots.size(); ++i) {
      char buf[64];
      // Multiple roots split numerically by ~eps^(1/m); the exact verdict is Routh's above.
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
// verdict is Routh's, exact.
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

}  // namespace

HurwitzResult routh_hurwitz(const std::vector<numeric>& p) {
  HurwitzResult r;
  r.charpoly = p;
  const size_t n = p.size() - 1;
  if (p.empty() || p[0] != 1) throw std::invalid_argument("routh_hurwitz: polynomial must be monic");
  r.roots = numeric_roots(p);
  if (n == 0) {
    r.hurwitz = true;
    r.right_half_plane_roots = 0;
    return r;
  }
  // Rows of the Routh array: coefficients of alternating degrees.
  std::vector<std::vector<numeric>> rows(n + 1);
  for (size_t i = 0; i <= n; i += 2) rows[0].push_back(p[i]);
  for (size_t i = 1; i <= n; i += 2) rows[1].push_back(p[i]);
  const size_t width = rows[0].size();
  for (auto& row : rows) row.resize(width, 0);
  bool degenerate = false;
  for (size_t k = 2; k <= n && !degenerate; ++k) {
    const numeric pivot = rows[k - 1][0];
    if (pivot.is_zero()) {
      degenerate = true;
      break;
    }
    for (size_t j = 0; j + 1 < width; ++j)
      rows[k][j] = (pivot * rows[k - 2][j + 1] - rows[k - 2][0] * rows[k - 1][j + 1]) / pivot;
  }
  for (size_t k = 0; k <= n; ++k) r.routh_first_column.push_back(rows[k][0]);
  if (degenerate || r.routh_first_column.back().is_zero()) {
    // A zero pivot: some roots lie on or symmetric about the imaginary axis, so the polynomial is
    // not Hurwitz; the right half-plane roots are then counted from the numerical roots.
    r.hurwitz = false;
    r.right_half_plane_roots = 0;
    for (const auto& z : r.roots) r.right_half_plane_roots += z.first > 1e-9 ? 1 : 0;
    return r;
  }
  int changes = 0;
  for (size_t k = 1; k <= n; ++k)
    if (r.routh_first_column[k].is_negative() != r.routh_first_column[k - 1].is_negative()) ++changes;
  r.right_half_plane_roots = changes;
  r.hurwitz = changes == 0 && r.routh_first_column[0].is_positive();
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

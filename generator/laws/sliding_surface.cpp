#include "laws/sliding_surface.hpp"

#include <stdexcept>

#include "check/identity.hpp"

namespace lawgen {

using GiNaC::ex;

std::vector<ex> hurwitz_surface_coefficients(size_t n, const ex& lambda) {
  std::vector<ex> c;
  for (size_t k = 0; k < n; ++k)
    c.push_back(GiNaC::binomial(GiNaC::numeric(static_cast<long>(n - 1)), GiNaC::numeric(static_cast<long>(k))) *
                GiNaC::pow(lambda, static_cast<long>(n - 1 - k)));
  return c;
}

std::vector<ex> coefficients_of_poles(const std::vector<ex>& poles) {
  std::vector<ex> c{1};
  // Multiplying by (r + p) shifts every coefficient up one degree and adds p times it.
  for (const ex& p : poles) {
    std::vector<ex> next(c.size() + 1, 0);
    for (size_t k = 0; k < c.size(); ++k) {
      next[k] += p * c[k];
      next[k + 1] += c[k];
    }
    c = std::move(next);
  }
  return c;
}

SlidingSurface sliding_surface(const WorkingSystem& w, const std::vector<ex>& chain, const std::vector<ex>& coefficients) {
  if (chain.empty()) throw std::invalid_argument("a sliding surface needs at least one state");
  if (coefficients.size() != chain.size() || !coefficients.back().is_equal(1))
    throw std::invalid_argument("a sliding surface needs one coefficient per chain state, the last 1");
  for (size_t k = 0; k + 1 < chain.size(); ++k) {
    const int i = w.index_of(chain[k]);
    if (i < 0) throw std::invalid_argument("'" + GiNaC::ex_to<GiNaC::symbol>(chain[k]).get_name() + "' is not a state");
    if (!check_identity(w.rhs[static_cast<size_t>(i)], chain[k + 1]).holds)
      throw std::invalid_argument("not an integrator chain: " + GiNaC::ex_to<GiNaC::symbol>(chain[k]).get_name() +
                                  "' is not " + GiNaC::ex_to<GiNaC::symbol>(chain[k + 1]).get_name());
  }
  if (w.index_of(chain.back()) < 0)
    throw std::invalid_argument("'" + GiNaC::ex_to<GiNaC::symbol>(chain.back()).get_name() + "' is not a state");
  SlidingSurface s;
  s.chain = chain;
  s.coefficients = coefficients;
  s.s = 0;
  for (size_t k = 0; k < chain.size(); ++k) s.s += s.coefficients[k] * chain[k];
  s.s_dot = w.derivative(s.s);
  return s;
}

}  // namespace lawgen

#include "symbolic/lie.hpp"

#include <stdexcept>

namespace lawgen {

using GiNaC::ex;

LieDerivative::LieDerivative(std::vector<ex> states, std::vector<ex> field) {
  if (states.size() != field.size()) throw std::invalid_argument("LieDerivative: states and field differ in size");
  for (size_t j = 0; j < states.size(); ++j) {
    if (!GiNaC::is_a<GiNaC::symbol>(states[j])) throw std::invalid_argument("LieDerivative: state is not a symbol");
    field_of_[states[j]] = field[j];
  }
}

ex LieDerivative::operator()(const ex& h) { return derive(h); }

ex LieDerivative::power(const ex& h, unsigned k) {
  ex r = h;
  for (unsigned i = 0; i < k; ++i) r = derive(r);
  return r;
}

ex LieDerivative::derive(const ex& h) {
  if (GiNaC::is_a<GiNaC::numeric>(h) || GiNaC::is_a<GiNaC::constant>(h)) return 0;
  if (GiNaC::is_a<GiNaC::symbol>(h)) {
    auto it = field_of_.find(h);
    return it == field_of_.end() ? ex(0) : it->second;
  }
  auto hit = memo_.find(h);
  if (hit != memo_.end()) return hit->second;

  ex result;
  if (GiNaC::is_a<GiNaC::add>(h)) {
    GiNaC::exvector terms;
    terms.reserve(h.nops());
    for (size_t i = 0; i < h.nops(); ++i) terms.push_back(derive(h.op(i)));
    result = GiNaC::add(terms);
  } else if (GiNaC::is_a<GiNaC::mul>(h)) {
    // Product rule, skipping constant factors.
    GiNaC::exvector terms;
    for (size_t i = 0; i < h.nops(); ++i) {
      const ex di = derive(h.op(i));
      if (di.is_zero()) continue;
      GiNaC::exvector factors;
      factors.reserve(h.nops());
      for (size_t k = 0; k < h.nops(); ++k) factors.push_back(k == i ? di : h.op(k));
      terms.push_back(GiNaC::mul(factors));
    }
    result = GiNaC::add(terms);
  } else if (GiNaC::is_a<GiNaC::power>(h)) {
    const ex base = h.op(0), expo = h.op(1);
    const ex db = derive(base), de = derive(expo);
    result = 0;
    if (!db.is_zero()) result += expo * GiNaC::pow(base, expo - 1) * db;
    if (!de.is_zero()) result += h * GiNaC::log(base) * de;
  } else if (GiNaC::is_a<GiNaC::function>(h)) {
    // Chain rule through GiNaC's own partial derivatives: d f(a)/dt = f'(a) a', with f' found by
    // differentiating f at a placeholder argument.
    result = 0;
    for (size_t i = 0; i < h.nops(); ++i) {
      const ex da = derive(h.op(i));
      if (da.is_zero()) continue;
      const GiNaC::realsymbol t("lie_arg");
      GiNaC::exvector args(h.begin(), h.end());
      args[i] = t;
      const ex at_t = GiNaC::function(GiNaC::ex_to<GiNaC::function>(h).get_serial(), args);
      const ex partial = at_t.diff(t).subs(t == h.op(i));
      result += partial * da;
    }
  } else {
    throw std::invalid_argument("LieDerivative: cannot differentiate this kind of expression");
  }
  memo_.emplace(h, result);
  return result;
}

ex lie_derivative_by_diff(const ex& h, const std::vector<ex>& states, const std::vector<ex>& field) {
  ex r = 0;
  for (size_t j = 0; j < states.size(); ++j) r += h.diff(GiNaC::ex_to<GiNaC::symbol>(states[j])) * field[j];
  return r;
}

}  // namespace lawgen

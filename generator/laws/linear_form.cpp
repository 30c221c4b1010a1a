#include "laws/linear_form.hpp"

#include <stdexcept>

#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

LinearForm LinearForm::unit(size_t n, size_t i) {
  LinearForm f(n);
  f.coeff_.at(i) = 1;
  return f;
}

LinearForm LinearForm::constant(size_t n, const ex& b) {
  LinearForm f(n);
  f.constant_ = b;
  return f;
}

std::optional<LinearForm> LinearForm::from(const ex& e, const std::vector<ex>& states) {
  LinearForm f(states.size());
  ex rest = e.expand();
  for (size_t j = 0; j < states.size(); ++j) {
    const ex a = rest.diff(GiNaC::ex_to<GiNaC::symbol>(states[j])).normal();
    for (const auto& s : states)
      if (contains_symbol(a, s)) return std::nullopt;
    f.coeff_[j] = a;
  }
  ex b = rest;
  for (size_t j = 0; j < states.size(); ++j) b -= f.coeff_[j] * states[j];
  b = b.expand().normal();
  for (const auto& s : states)
    if (contains_symbol(b, s)) return std::nullopt;
  f.constant_ = b;
  return f;
}

LinearForm LinearForm::operator+(const LinearForm& o) const {
  LinearForm r(size());
  for (size_t j = 0; j < size(); ++j) r.coeff_[j] = coeff_[j] + o.coeff_[j];
  r.constant_ = constant_ + o.constant_;
  return r;
}

LinearForm LinearForm::operator-(const LinearForm& o) const { return *this + (-o); }

LinearForm LinearForm::operator-() const { return ex(-1) * *this; }

LinearForm operator*(const ex& k, const LinearForm& f) {
  LinearForm r(f.size());
  for (size_t j = 0; j < f.size(); ++j) r.coeff_[j] = f.coeff_[j].is_zero() ? ex(0) : k * f.coeff_[j];
  r.constant_ = f.constant_.is_zero() ? ex(0) : k * f.constant_;
  return r;
}

LinearForm LinearForm::operator/(const ex& k) const { return GiNaC::pow(k, -1) * *this; }

LinearForm LinearForm::derivative(const std::vector<std::optional<LinearForm>>& field) const {
  LinearForm r(size());
  for (size_t j = 0; j < size(); ++j) {
    if (coeff_[j].is_zero()) continue;
    if (!field.at(j)) throw std::logic_error("LinearForm::derivative: the field of a needed state is not affine");
    r = r + coeff_[j] * *field[j];
  }
  return r;
}

ex LinearForm::to_ex(const std::vector<ex>& states) const {
  GiNaC::exvector terms;
  for (size_t j = 0; j < size(); ++j)
    if (!coeff_[j].is_zero()) terms.push_back(coeff_[j] * states[j]);
  if (!constant_.is_zero()) terms.push_back(constant_);
  return GiNaC::add(terms);
}

}  // namespace lawgen

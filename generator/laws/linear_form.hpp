// An affine form  a_1 xi_1 + ... + a_n xi_n + b  whose coefficients are expressions free of xi.
//
// For a linear chain, backstepping's virtual controls are affine in the states; keeping them as
// coefficient vectors (each coefficient built from the previous ones, shared, never expanded)
// makes a derivative along the chain a shift of coefficients instead of a product-rule walk, and
// keeps the law with symbolic gains at O(n^2) operations.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <vector>

namespace lawgen {

class LinearForm {
 public:
  LinearForm() = default;
  explicit LinearForm(size_t n) : coeff_(n, 0), constant_(0) {}

  static LinearForm unit(size_t n, size_t i);
  static LinearForm constant(size_t n, const GiNaC::ex& b);
  // Reads e as an affine form in `states`; nullopt when it is not affine with state-free coefficients.
  static std::optional<LinearForm> from(const GiNaC::ex& e, const std::vector<GiNaC::ex>& states);

  LinearForm operator+(const LinearForm& o) const;
  LinearForm operator-(const LinearForm& o) const;
  LinearForm operator-() const;
  friend LinearForm operator*(const GiNaC::ex& k, const LinearForm& f);
  LinearForm operator/(const GiNaC::ex& k) const;

  // The derivative along xi' = F(xi), F_j affine (given as forms); `field[j]` is used only where
  // the coefficient a_j is nonzero.
  LinearForm derivative(const std::vector<std::optional<LinearForm>>& field) const;

  GiNaC::ex to_ex(const std::vector<GiNaC::ex>& states) const;
  const GiNaC::ex& coefficient(size_t j) const { return coeff_[j]; }
  size_t size() const { return coeff_.size(); }

 private:
  std::vector<GiNaC::ex> coeff_;
  GiNaC::ex constant_ = 0;
};

}  // namespace lawgen

// The C99 dialect of expr_printer.hpp: the body of a plain function on double or float that needs
// <math.h> only.
//   - double calls sin, sqrt, copysign...; float calls sinf, sqrtf, copysignf... (C99 7.12), so
//     no float is promoted to double (-Wdouble-promotion);
//   - literals: 3.0, 0.25 and (1.0/3.0) for double; 3.0f, 0.25f and (float)(1.0/3.0) for float,
//     the value the C++ Scalar(1.0/3.0) has for Scalar = float (a double quotient, rounded once
//     to float), so that the C float functions compute what the C++ float instantiation does;
//   - sign(a) is (double)((a > 0.0) - (a < 0.0)), the int difference converted once, as in C++.
#pragma once

#include "emit/expr_printer.hpp"

namespace lawgen::emit {

enum class CScalar { kDouble, kFloat };

class CDialect : public Dialect {
 public:
  explicit CDialect(CScalar s) : s_(s) {}
  std::string scalar() const override { return s_ == CScalar::kFloat ? "float" : "double"; }
  std::string literal(const GiNaC::numeric& v) const override;
  std::string function(const std::string& libm_name) const override {
    return s_ == CScalar::kFloat ? libm_name + "f" : libm_name;
  }
  std::string from_int(const std::string& int_expression) const override {
    return "(" + scalar() + ")(" + int_expression + ")";
  }
  std::string using_declaration(const std::string&) const override { return ""; }
  bool unnamed_parameters() const override { return false; }

 private:
  CScalar s_;
};

// A double as a C constant of the given type (a parameter's default): the shortest decimal that
// reads back exactly as the double, for float rounded from it once ((float)0.1, as C++'s Scalar(0.1)).
std::string c_constant(double v, CScalar s);

}  // namespace lawgen::emit

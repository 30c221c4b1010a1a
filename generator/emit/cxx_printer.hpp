// The C++ dialect of expr_printer.hpp: the body of a function templated on `Scalar`.
//   - only <cmath>: elementary functions are called unqualified after `using std::sin;` etc., so a
//     SIMD or autodiff Scalar can supply its own overloads by argument-dependent lookup;
//   - literals are Scalar(...): integers as Scalar(3), dyadic rationals exactly (Scalar(0.25)),
//     others as a constant quotient Scalar(1.0/3.0) that the compiler folds;
//   - sign(a) is Scalar((a > Scalar(0)) - (a < Scalar(0))).
#pragma once

#include "emit/expr_printer.hpp"

namespace lawgen::emit {

class CxxDialect : public Dialect {
 public:
  std::string scalar() const override { return "Scalar"; }
  std::string literal(const GiNaC::numeric& v) const override;
  std::string function(const std::string& libm_name) const override { return libm_name; }
  std::string from_int(const std::string& int_expression) const override { return "Scalar(" + int_expression + ")"; }
  std::string using_declaration(const std::string& libm_name) const override { return "using std::" + libm_name + ";"; }
  bool unnamed_parameters() const override { return true; }
};

// A rational as a Scalar literal, per the rules above.
std::string cxx_literal(const GiNaC::numeric& v);

}  // namespace lawgen::emit

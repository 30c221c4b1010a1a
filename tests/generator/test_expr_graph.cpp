// Canonical printing: what lawgen emits must not depend on how GiNaC happened to order terms.
#include <gtest/gtest.h>

#include "emit/cxx_printer.hpp"
#include "emit/function_emitter.hpp"
#include "emit/math_printer.hpp"
#include "symbolic/functions.hpp"

namespace lawgen::emit {
namespace {

std::string body_of(const GiNaC::ex& e, const std::vector<GiNaC::ex>& inputs) {
  const EmittedFunction f = emit_function({"f", {{"in", inputs}}, {{"out", {e}}}});
  std::string s;
  for (const auto& line : f.body) s += line + "\n";
  return s;
}

TEST(ExprGraph, PrintingIsIndependentOfSymbolCreationOrder) {
  // GiNaC orders terms by symbol serial numbers (creation order) and hashes; two worlds with the
  // symbols created in opposite orders must print the same code.
  auto build = [](bool reversed) {
    GiNaC::realsymbol a, b, c;
    if (reversed) {
      c = GiNaC::realsymbol("c");
      b = GiNaC::realsymbol("b");
      a = GiNaC::realsymbol("a");
    } else {
      a = GiNaC::realsymbol("a");
      b = GiNaC::realsymbol("b");
      c = GiNaC::realsymbol("c");
    }
    const GiNaC::ex e = (c * GiNaC::sin(a) + b * b * a - 3 * c / b + GiNaC::cos(a) * GiNaC::sin(a)).expand();
    return body_of(e, {a, b, c});
  };
  EXPECT_EQ(build(false), build(true));
}

TEST(ExprGraph, SharedSubexpressionsAreComputedOnce) {
  GiNaC::realsymbol th("th"), u("u"), v("v");
  const GiNaC::ex e1 = GiNaC::sin(th) * u + GiNaC::cos(th) * v, e2 = GiNaC::sin(th) * v - GiNaC::cos(th) * u;
  const EmittedFunction f = emit_function({"f", {{"in", {th, u, v}}}, {{"out", {e1, e2}}}});
  int sines = 0;
  for (const auto& line : f.body) {
    size_t pos = 0;
    while ((pos = line.find("sin(", pos)) != std::string::npos) {
      ++sines;
      ++pos;
    }
  }
  EXPECT_EQ(sines, 1);
  EXPECT_EQ(f.temporaries, 2u);  // sin(th) and cos(th)
}

TEST(ExprGraph, BranchFreeSignAndSaturation) {
  GiNaC::realsymbol s("s"), phi("phi");
  const std::string b = body_of(-3 * sign(s) - 2 * sat(s / phi) + 1 / (s + phi * sign_nz(s)), {s, phi});
  EXPECT_EQ(b.find('?'), std::string::npos) << b;
  EXPECT_EQ(b.find("if"), std::string::npos) << b;
  // The forms GCC and clang compile without a jump (the object_code tests check the machine code).
  EXPECT_NE(b.find("Scalar((s > Scalar(0)) - (s < Scalar(0)))"), std::string::npos) << b;
  EXPECT_NE(b.find("copysign(Scalar(1), s)"), std::string::npos) << b;
  EXPECT_NE(b.find("fmin(Scalar(1), fmax(Scalar(-1), "), std::string::npos) << b;
}

TEST(ExprGraph, LiteralsAreScalarAndExact) {
  EXPECT_EQ(cxx_literal(3), "Scalar(3)");
  EXPECT_EQ(cxx_literal(GiNaC::numeric(1, 4)), "Scalar(0.25)");
  EXPECT_EQ(cxx_literal(GiNaC::numeric(-1, 3)), "Scalar(-1.0/3.0)");
}

TEST(ExprGraph, PowersBecomeProductsAndDivisions) {
  GiNaC::realsymbol x("x"), y("y");
  const std::string b = body_of(GiNaC::pow(x, 3) + y / (x * x) + GiNaC::sqrt(y), {x, y});
  EXPECT_NE(b.find("x*x*x"), std::string::npos) << b;
  EXPECT_NE(b.find("y/(x*x)"), std::string::npos) << b;
  EXPECT_NE(b.find("sqrt(y)"), std::string::npos) << b;
  EXPECT_EQ(b.find("pow("), std::string::npos) << b;
}

TEST(ExprGraph, UnknownSymbolIsRejected) {
  GiNaC::realsymbol x("x"), y("y");
  EXPECT_THROW(body_of(x + y, {x}), std::invalid_argument);
}

TEST(MathPrinter, LatexAndTextAreCanonical) {
  GiNaC::realsymbol x("x1", "x_{1}"), th("theta", "\\theta");
  const GiNaC::ex e = -2 * x * GiNaC::sin(th) + GiNaC::numeric(1, 2) * x * x;
  SymbolOrder order{{x, th}, {}};
  EXPECT_EQ(to_text(e, order), "x1^2/2 - 2*x1*sin(theta)");
  EXPECT_EQ(to_latex(e, order), "\\frac{x_{1}^{2}}{2} - 2 x_{1} \\sin\\left(\\theta\\right)");
}

}  // namespace
}  // namespace lawgen::emit

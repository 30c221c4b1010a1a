// Expression strings from specs: exact decimals, declared names only, clear errors.
#include <gtest/gtest.h>

#include "symbolic/functions.hpp"
#include "symbolic/parse.hpp"

namespace lawgen {
namespace {

TEST(ExactDecimals, RewritesDecimalLiteralsAsRationals) {
  EXPECT_EQ(exact_decimals("0.25*x + 1e-3 - 2.5E2"), "(25/100)*x + (1/1000) - (250/1)");
  EXPECT_EQ(exact_decimals("x1 + 3 + y2e3"), "x1 + 3 + y2e3");  // identifiers and integers untouched
  EXPECT_EQ(exact_decimals(".5"), "(5/10)");
}

TEST(ExactDecimals, ExponentIsApplied) {
  Scope s;
  EXPECT_TRUE((parse_expression("2.5E2", s, {}) - 250).is_zero());
  EXPECT_TRUE((parse_expression("1e-3", s, {}) - GiNaC::numeric(1, 1000)).is_zero());
}

TEST(ParseExpression, DecimalsAreExact) {
  Scope s;
  const GiNaC::ex e = parse_expression("0.1 + 0.2", s, {});
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(e));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(e).is_rational());
  EXPECT_TRUE((e - GiNaC::numeric(3, 10)).is_zero());
}

TEST(ParseExpression, UndeclaredSymbolIsNamed) {
  Scope s;
  s.declare("x");
  try {
    parse_expression("x + zeta", s, Location{"spec.toml", "dynamics.rhs.x", 7, 3});
    FAIL() << "expected a SpecError";
  } catch (const SpecError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("spec.toml:7:3"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dynamics.rhs.x"), std::string::npos) << msg;
    EXPECT_NE(msg.find("undeclared symbol 'zeta'"), std::string::npos) << msg;
  }
}

TEST(ParseExpression, SyntaxErrorIsReported) {
  Scope s;
  s.declare("x");
  EXPECT_THROW(parse_expression("x + * 2", s, {}), SpecError);
  EXPECT_THROW(parse_expression("   ", s, {}), SpecError);
}

TEST(ParseExpression, SignAndSatAreKnownAndOdd) {
  Scope s;
  const GiNaC::realsymbol x = s.declare("x");
  const GiNaC::ex e = parse_expression("sign(-2*x) + sat(-x) + sign(3)", s, {});
  EXPECT_TRUE((e - (-sign(x) - sat(x) + 1)).is_zero()) << e;
  EXPECT_TRUE(GiNaC::ex(sign(x)).diff(x).is_zero());
}

TEST(SymbolNames, ReservedAndMalformedNamesAreRejected) {
  std::string why;
  EXPECT_TRUE(is_valid_symbol_name("theta_dot", &why));
  EXPECT_FALSE(is_valid_symbol_name("state", &why));  // an argument of generated functions
  EXPECT_FALSE(is_valid_symbol_name("sin", &why));
  EXPECT_FALSE(is_valid_symbol_name("double", &why));
  EXPECT_FALSE(is_valid_symbol_name("_x", &why));
  EXPECT_FALSE(is_valid_symbol_name("x-y", &why));
}

TEST(DefaultLatex, GreekAndSubscripts) {
  EXPECT_EQ(default_latex("theta"), "\\theta");
  EXPECT_EQ(default_latex("x12"), "x_{12}");
  EXPECT_EQ(default_latex("eps"), "\\epsilon");
  EXPECT_EQ(default_latex("omega_hat"), "\\hat{\\omega}");
}

}  // namespace
}  // namespace lawgen

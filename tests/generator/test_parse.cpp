// Expression strings from specs: exact decimals, declared names only, clear errors.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "symbolic/functions.hpp"
#include "symbolic/names.hpp"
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

// The message of the SpecError `text` raises, or a failure when it parses.
std::string parse_error(const std::string& text) {
  Scope s;
  s.declare("x");
  s.declare("y");
  try {
    parse_expression(text, s, Location{"spec.toml", "k", 3, 1});
  } catch (const SpecError& e) {
    return e.what();
  }
  ADD_FAILURE() << "'" << text.substr(0, 80) << "' parsed";
  return "";
}

TEST(ParseExpression, WrongArityNamesFunctionAndCount) {
  EXPECT_NE(parse_error("cos()").find("function 'cos' takes 1 argument, got 0"), std::string::npos);
  EXPECT_NE(parse_error("x + sqrt()").find("function 'sqrt' takes 1 argument, got 0"), std::string::npos);
  EXPECT_NE(parse_error("sign()").find("'sign' takes 1 argument"), std::string::npos);
  EXPECT_NE(parse_error("sat()").find("'sat' takes 1 argument"), std::string::npos);
  EXPECT_NE(parse_error("atan2()").find("function 'atan2' takes 2 arguments, got 0"), std::string::npos);
  EXPECT_NE(parse_error("atan2(x)").find("takes 2 arguments, got 1"), std::string::npos);
  EXPECT_NE(parse_error("sin(x, y)").find("takes 1 argument, got 2"), std::string::npos);
  EXPECT_NE(parse_error("zeta(x)").find("unknown function 'zeta'"), std::string::npos);
  EXPECT_NE(parse_error("x(y)").find("'x' is not a function"), std::string::npos);
  EXPECT_NE(parse_error("sin + x").find("'sin' is a function"), std::string::npos);
}

TEST(ParseExpression, NestingAndLengthAreBounded) {
  // 8000 parentheses overflowed the stack of a recursive parser.
  const std::string deep = std::string(8000, '(') + "x" + std::string(8000, ')');
  EXPECT_NE(parse_error(deep).find("nested more than 256 levels deep"), std::string::npos);
  EXPECT_NE(parse_error(std::string(100000, '-') + "x").find("too long"), std::string::npos);
  Scope s;
  s.declare("x");
  const std::string ok = std::string(200, '(') + "x" + std::string(200, ')');
  EXPECT_TRUE((parse_expression(ok, s, {}) - s.lookup("x")).is_zero());
  std::string long_sum = "x";
  while (long_sum.size() < 99000) long_sum += "+x";
  EXPECT_TRUE((parse_expression(long_sum, s, {}) - 49501 * s.lookup("x")).is_zero());  // 1 + 49500 terms
  const std::string msg = parse_error(std::string(200000, 'x'));
  EXPECT_LT(msg.size(), 400u) << "the message repeats the whole input";
}

TEST(ParseExpression, HugeLiteralsAndPowersAreRejectedAtOnce) {
  EXPECT_NE(parse_error("1e999999999").find("number '1e999999999' has an exponent beyond +-400"), std::string::npos);
  EXPECT_NE(parse_error("1.5e-999999999999999999").find("exponent beyond"), std::string::npos);
  EXPECT_NE(parse_error("1.55e-9223372036854775807").find("exponent beyond"), std::string::npos);
  EXPECT_NE(parse_error("1.55e-92233720368547758079999").find("exponent beyond"), std::string::npos);
  EXPECT_NE(parse_error(std::string(101, '7')).find("more than 100 digits"), std::string::npos);
  EXPECT_NE(parse_error("2^(10^10)").find("exponent 10000000000 is too large"), std::string::npos);
  EXPECT_NE(parse_error("x^1001").find("too large"), std::string::npos);
  EXPECT_NE(parse_error("pow(x, 5000)").find("too large"), std::string::npos);
  EXPECT_NE(parse_error("(10^400)^100").find("more than about"), std::string::npos);
  EXPECT_NE(parse_error("x^y").find("exponent must be a constant number"), std::string::npos);
  EXPECT_NE(parse_error("x^2^3").find("ambiguous"), std::string::npos);
  Scope s;
  const GiNaC::realsymbol x = s.declare("x");
  EXPECT_TRUE((parse_expression("1e400 * 1e-400", s, {}) - 1).is_zero());
  EXPECT_TRUE((parse_expression("x^-2*x^(1/2)", s, {}) - GiNaC::pow(x, GiNaC::numeric(-3, 2))).is_zero());
  EXPECT_TRUE((parse_expression("2^1000", s, {}) - GiNaC::pow(GiNaC::numeric(2), 1000)).is_zero());
}

TEST(ParseExpression, ListsAndComplexNumbersAreNotExpressions) {
  EXPECT_NE(parse_error("{y}").find("lists and matrices are not part of the expression language"), std::string::npos);
  EXPECT_NE(parse_error("x + [1]").find("lists and matrices"), std::string::npos);
  EXPECT_NE(parse_error("sqrt(-1)").find("is not real"), std::string::npos);
  EXPECT_NE(parse_error("1/0").find("division by zero"), std::string::npos);
  EXPECT_NE(parse_error("x/(x - x)").find("division by zero"), std::string::npos);
  EXPECT_NE(parse_error("0^(-2)").find("division by zero"), std::string::npos);
  EXPECT_NE(parse_error("(0^-00)").find("0^0 is undefined"), std::string::npos);  // found by fuzz_parse
  EXPECT_NE(parse_error("log(0)").find("cannot evaluate"), std::string::npos);
  EXPECT_NE(parse_error("x \x01").find("byte 0x01"), std::string::npos);
}

TEST(ParseExpression, OperatorsBindAsInMathematics) {
  Scope s;
  const GiNaC::realsymbol x = s.declare("x"), y = s.declare("y");
  EXPECT_TRUE((parse_expression("-x^2 + y", s, {}) - (-x * x + y)).is_zero());
  EXPECT_TRUE((parse_expression("x*-y + 1", s, {}) - (-x * y + 1)).is_zero());
  EXPECT_TRUE((parse_expression("x - y - 1", s, {}) - (x - y - 1)).is_zero());
  EXPECT_TRUE((parse_expression("x/y/2*x", s, {}) - x * x / (2 * y)).is_zero());
  EXPECT_TRUE((parse_expression("atan2(y, x) - pow(x, 3)", s, {}) - (GiNaC::atan2(y, x) - GiNaC::pow(x, 3))).is_zero());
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

TEST(SymbolNames, KeywordsOfCAndCxxAndLibmNamesAreRejected) {
  std::string why;
  for (const char* name : {"restrict", "char16_t", "co_await", "requires", "copysign", "sinf", "fmaxf", "M_PI",
                           "FP_NAN", "HUGE_VALF", "NAN", "INFINITY", "unix", "LAWGEN_GENERATED_C_API"})
    EXPECT_FALSE(is_valid_symbol_name(name, &why)) << name;
  EXPECT_TRUE(is_valid_symbol_name("M", &why));
  EXPECT_TRUE(is_valid_symbol_name("gamma", &why));
}

// Every macro the generated code's headers bring in, asked of the installed compilers (C++17
// <cmath> with g++ and clang++, <math.h> as C99 and GNU C11 with gcc and clang): a local of that
// name would be rewritten by the preprocessor, so each must be refused as a symbol name.
TEST(SymbolNames, EveryMacroOfTheGeneratedCodesHeadersIsRefused) {
  const std::string cxx = "printf '#include <cmath>\\n' | ";
  const std::string c = "printf '#include <math.h>\\n' | ";
  const std::vector<std::string> commands{
      cxx + "g++ -std=c++17 -dM -E -x c++ -", cxx + "clang++ -std=c++17 -dM -E -x c++ -",
      c + "gcc -std=c99 -dM -E -x c -", c + "gcc -std=gnu11 -dM -E -x c -",
      c + "clang -std=c99 -dM -E -x c -", c + "clang -std=gnu11 -dM -E -x c -"};
  int asked = 0;
  for (const auto& command : commands) {
    FILE* pipe = popen((command + " 2>/dev/null").c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string text;
    std::array<char, 4096> buf{};
    while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) text.append(buf.data(), n);
    if (pclose(pipe) != 0) continue;  // that compiler is not installed
    ++asked;
    std::istringstream lines(text);
    int macros = 0;
    for (std::string line; std::getline(lines, line);) {
      if (line.rfind("#define ", 0) != 0) continue;
      std::string name = line.substr(8);
      name = name.substr(0, name.find_first_of(" ("));
      if (name.empty() || name[0] == '_') continue;  // no symbol name may begin with '_'
      ++macros;
      std::string why;
      EXPECT_FALSE(is_valid_symbol_name(name, &why)) << "a macro of `" << command << "`: " << name;
    }
    EXPECT_GT(macros, 20) << command;  // <math.h> alone defines dozens
  }
  if (asked == 0) GTEST_SKIP() << "no C or C++ compiler to ask";
}

TEST(DefaultLatex, GreekAndSubscripts) {
  EXPECT_EQ(default_latex("theta"), "\\theta");
  EXPECT_EQ(default_latex("x12"), "x_{12}");
  EXPECT_EQ(default_latex("eps"), "\\epsilon");
  EXPECT_EQ(default_latex("omega_hat"), "\\hat{\\omega}");
}

}  // namespace
}  // namespace lawgen

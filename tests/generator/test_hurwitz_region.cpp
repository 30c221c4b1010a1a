// The Hurwitz region of a linearization with symbolic parameters (check/hurwitz_region.*):
// exact-answer tests on matrices whose region is known in closed form, then a randomized check
// of the region against the exact numeric Routh–Hurwitz count at random rational points, and the
// regions of the shipped PVTOL laws as lawgen reports them.
#include <gtest/gtest.h>

#include <random>

#include "check/hurwitz.hpp"
#include "check/hurwitz_region.hpp"
#include "emit/math_printer.hpp"
#include "subprocess.hpp"  // tests/runtime: testproc::run

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using lawgen::HurwitzRegion;
using lawgen::hurwitz_region;

// The companion matrix of s^n + c[0] s^(n-1) + ... + c[n-1]: its characteristic polynomial.
GiNaC::matrix companion(const std::vector<ex>& c) {
  const unsigned n = static_cast<unsigned>(c.size());
  GiNaC::matrix a(n, n);
  for (unsigned j = 0; j < n; ++j) a(n - 1, j) = -c[n - 1 - j];
  for (unsigned i = 0; i + 1 < n; ++i) a(i, i + 1) = 1;
  return a;
}

std::vector<std::string> condition_texts(const HurwitzRegion& r) {
  std::vector<std::string> out;
  for (const auto& c : r.conditions) out.push_back(lawgen::emit::to_text(c.expr) + (c.nonzero_only ? " != 0" : " > 0"));
  return out;
}

TEST(HurwitzRegion, SecondOrderWithPositiveCoefficientsIsAlwaysHurwitz) {
  const GiNaC::realsymbol a("a"), b("b");
  const HurwitzRegion r = hurwitz_region(companion({a, b}), {a, b});
  EXPECT_EQ(r.kind, HurwitzRegion::Kind::kAlways) << r.text();
  // Without the declaration the coefficients themselves are the conditions.
  const HurwitzRegion free = hurwitz_region(companion({a, b}), {});
  EXPECT_EQ(free.kind, HurwitzRegion::Kind::kConditions);
  EXPECT_EQ(condition_texts(free), (std::vector<std::string>{"a > 0", "b > 0"}));
}

TEST(HurwitzRegion, ThirdOrderNeedsTheProductOfTheMiddleCoefficients) {
  // s^3 + a s^2 + b s + c, a, b, c > 0: Hurwitz iff a b > c.
  const GiNaC::realsymbol a("a"), b("b"), c("c");
  const HurwitzRegion r = hurwitz_region(companion({a, b, c}), {a, b, c});
  ASSERT_EQ(r.kind, HurwitzRegion::Kind::kConditions) << r.text();
  EXPECT_EQ(condition_texts(r), (std::vector<std::string>{"a*b - c > 0"}));
  EXPECT_TRUE(r.contains({{a, 2}, {b, 3}, {c, 5}}));
  EXPECT_FALSE(r.contains({{a, 2}, {b, 3}, {c, 6}}));  // on the boundary: a pair on the axis
}

TEST(HurwitzRegion, AFactorSplitsTheConditions) {
  // (s + k)(s^2 + s + k - 1) as a block-diagonal matrix: Hurwitz iff k > 1 (k > 0 declared).
  const GiNaC::realsymbol k("k");
  GiNaC::matrix a(3, 3);
  a(0, 0) = -k;
  a(1, 2) = 1;
  a(2, 1) = 1 - k;
  a(2, 2) = -1;
  const HurwitzRegion r = hurwitz_region(a, {k});
  ASSERT_EQ(r.kind, HurwitzRegion::Kind::kConditions) << r.text();
  EXPECT_EQ(condition_texts(r), (std::vector<std::string>{"k - 1 > 0"}));
}

TEST(HurwitzRegion, AnIdenticallyZeroConstantTermIsNeverHurwitz) {
  // A double integrator with velocity feedback only: s (s + k), a root at 0 for every k.
  const GiNaC::realsymbol k("k");
  const HurwitzRegion r = hurwitz_region(companion({k, 0}), {k});
  EXPECT_EQ(r.kind, HurwitzRegion::Kind::kNever);
  EXPECT_NE(r.reason.find("s = 0 is a root for every value"), std::string::npos) << r.reason;
  EXPECT_FALSE(r.contains({{k, 1}}));
}

TEST(HurwitzRegion, AnEvidentlyNegativeDeterminantIsNeverHurwitz) {
  // s^3 + s^2 + s + (1 + k^2 + p), p > 0: Δ2 = 1 - (1 + k^2 + p) < 0 for every k and p > 0.
  const GiNaC::realsymbol k("k"), p("p");
  const HurwitzRegion r = hurwitz_region(companion({1, 1, 1 + k * k + p}), {p});
  EXPECT_EQ(r.kind, HurwitzRegion::Kind::kNever) << r.text();
  EXPECT_NE(r.reason.find("negative for every value"), std::string::npos) << r.reason;
}

TEST(HurwitzRegion, TooLargeIsSaidNotGuessed) {
  std::vector<ex> c;
  std::vector<GiNaC::realsymbol> p;
  for (int i = 0; i < 6; ++i) p.emplace_back("p" + std::to_string(i));
  ex big = 0;
  for (const auto& x : p)
    for (const auto& y : p) big += x * y;
  for (int i = 0; i < 6; ++i) c.push_back(big + p[static_cast<size_t>(i)]);
  const HurwitzRegion r = hurwitz_region(companion(c), {});
  EXPECT_EQ(r.kind, HurwitzRegion::Kind::kNotComputed);
  EXPECT_NE(r.reason.find("terms"), std::string::npos) << r.reason;
  EXPECT_THROW(r.contains({}), std::invalid_argument);
}

// The region against the exact numeric count at random rational points, for random sparse
// matrices in two parameters (one declared positive): each point is in the region iff
// routh_hurwitz finds every root on the left. A lost factor or a wrong determinant fails here.
TEST(HurwitzRegion, AgreesWithTheExactCountAtRandomPoints) {
  const GiNaC::realsymbol k("k"), q("q");
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> small(-3, 3), pick(0, 5);
  int checked = 0, inside = 0, outside = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const unsigned n = 2 + static_cast<unsigned>(trial % 3);
    GiNaC::matrix a(n, n);
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = 0; j < n; ++j) {
        const int what = pick(rng);
        a(i, j) = what == 0 ? ex(k) : what == 1 ? ex(-q) : what == 2 ? ex(small(rng)) : ex(0);
      }
    for (unsigned i = 0; i < n; ++i) a(i, i) = a(i, i) - 1;
    const HurwitzRegion r = hurwitz_region(a, {k});
    if (r.kind == HurwitzRegion::Kind::kNotComputed) continue;
    for (int point = 0; point < 6; ++point) {
      const numeric kv = numeric(1 + pick(rng) * 3, 1 + pick(rng));  // > 0, as declared
      const numeric qv = numeric(small(rng) * 2 + 1, 2);
      const GiNaC::exmap at{{k, kv}, {q, qv}};
      const bool hurwitz = lawgen::routh_hurwitz(GiNaC::ex_to<GiNaC::matrix>(a.subs(at))).hurwitz;
      EXPECT_EQ(r.contains(at), hurwitz) << "matrix " << a << " at k = " << kv << ", q = " << qv << ": " << r.text();
      ++checked;
      (hurwitz ? inside : outside) += 1;
    }
  }
  // The sample must exercise both sides of the boundary.
  EXPECT_GT(checked, 150);
  EXPECT_GT(inside, 20);
  EXPECT_GT(outside, 20);
}

// What the shipped lawgen says of the shipped PVTOL laws over every value of their parameters:
// the thesis' ASMC and FOSMC laws are Hurwitz nowhere (a root at 0 for every parameter value),
// the chain's FOSMC laws everywhere in the declared domain, and the flat sliding-mode law exactly
// where the thrust shift delta is small against g.
TEST(HurwitzRegion, ShippedPvtolLaws) {
  const auto r = testproc::run({LAWGEN_BINARY, "check", LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml"});
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  // The design's block follows the summary, which names the sections too.
  auto region_of = [&](const std::string& section) {
    const size_t at = r.out.rfind("\n" + section + " ");
    if (at == std::string::npos) return std::string("no section ") + section;
    const size_t region = r.out.find("over the parameters: ", at);
    return r.out.substr(region, r.out.find('\n', region) - region);
  };
  const std::string never = "Hurwitz for no value of the parameters: s = 0 is a root for every value";
  EXPECT_NE(region_of("§3.1").find(never), std::string::npos) << r.out;
  EXPECT_NE(region_of("§3.2").find(never), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("over the parameters: Hurwitz for every value of the parameters in their declared domain"), std::string::npos);
  EXPECT_NE(r.out.find("over the parameters: Hurwitz iff -delta*lambda^3 - 9*delta*lambda*q^2 - 6*delta*q*lambda^2 + 8*g*q^3 + "
                       "8*g*lambda^3 + 24*g*q*lambda^2 + 24*g*lambda*q^2 > 0 (with g, lambda, q, delta > 0 as declared)"),
            std::string::npos)
      << r.out;
  // Outside that region, by the shipped binary's own exact count at the defaults: with delta = 100
  // the condition fails at g = 1, and the law is not Hurwitz there.
  const auto big_delta = testproc::run({LAWGEN_BINARY, "check", LAWGEN_EXAMPLES_DIR "/pvtol/pvtol.toml", "--set", "flat_smc.delta=100"});
  const size_t flat = big_delta.out.rfind("Sliding mode on the flat outputs, sign reaching law");
  ASSERT_NE(flat, std::string::npos) << big_delta.out << big_delta.err;
  const std::string law_line = big_delta.out.substr(flat, big_delta.out.find("over the parameters", flat) - flat);
  EXPECT_NE(law_line.find("not Hurwitz"), std::string::npos) << law_line;
}

}  // namespace

// Sliding surfaces by lambda, by their poles and by their coefficients, and reaching-law gains by
// position and by name, on the laws of surfaces/chain4.toml: the same surface given two ways must
// give the identical law, the poles must be the sliding dynamics' roots exactly, and the closed
// loop's check must call a surface Hurwitz exactly when its poles are positive.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>

#include "check/hurwitz_region.hpp"
#include "laws/derivation.hpp"
#include "laws/sliding_surface.hpp"
#include "spec/project.hpp"

namespace lawgen {
namespace {

using GiNaC::ex;

const Project& chain4() {
  static const std::unique_ptr<Project> project = load_project(LAWGEN_SURFACES_DIR "/chain4.toml", Overrides{});
  return *project;
}

const Law& law_named(const std::string& name) {
  for (const auto& law : chain4().laws)
    if (law.name == name) return law;
  throw std::invalid_argument("no law " + name);
}

// The derived law's closed-loop check of the design whose recipe is recipes/<name>.toml.
const LawCheck& derived_check(const std::string& name) {
  for (const auto& d : chain4().designs)
    if (d.source.find("recipes/" + name + ".toml") != std::string::npos)
      for (const auto& c : d.law_checks)
        if (c.law == "derived") return c;
  throw std::invalid_argument("no derived check for " + name);
}

// Whether two laws are the same expressions, term for term (not merely equal in value). Each
// recipe declares its own parameters: b's are renamed to a's of the same name first.
void expect_identical(const Law& a, const Law& b) {
  GiNaC::exmap to_a;
  for (const auto& pb : b.params)
    for (const auto& pa : a.params)
      if (pa.name == pb.name) to_a[pb.symbol] = pa.symbol;
  ASSERT_EQ(to_a.size(), b.params.size());
  ASSERT_EQ(a.output.size(), b.output.size());
  for (size_t i = 0; i < a.output.size(); ++i) {
    const ex bi = b.output[i].subs(to_a);
    EXPECT_TRUE(a.output[i].is_equal(bi)) << a.output[i] << "\n" << bi;
  }
  ASSERT_EQ(a.monitors.size(), b.monitors.size());
  for (size_t i = 0; i < a.monitors.size(); ++i) {
    const ex bi = b.monitors[i].value.subs(to_a);
    EXPECT_TRUE(a.monitors[i].value.is_equal(bi)) << a.monitors[i].value << "\n" << bi;
  }
}

TEST(SurfacePoles, NumbersGiveTheLawOfTheProductsCoefficients) {
  expect_identical(law_named("poles_123"), law_named("coefficients_123"));
}

TEST(SurfacePoles, ThePolesAreTheSlidingDynamicsRootsExactly) {
  // The monitor s = a0 z1 + a1 z2 + a2 z3 + z4: on s = 0 the chain obeys p(d/dt) z1 = 0 with
  // p(r) = r^3 + a2 r^2 + a1 r + a0, which must vanish exactly at -1, -2, -3.
  const Law& law = law_named("poles_123");
  ASSERT_EQ(law.monitors.size(), 1u);
  const ex s = law.monitors[0].value;
  const GiNaC::realsymbol r("r");
  ex p = 0;
  for (size_t k = 0; k < law.plant->state.size(); ++k) {
    const ex a = s.diff(law.plant->state[k]);
    ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(a)) << a;
    p += a * GiNaC::pow(r, static_cast<long>(k));
  }
  EXPECT_TRUE(p.coeff(r, 3).is_equal(1)) << p;
  EXPECT_EQ(p.degree(r), 3) << p;
  for (int root : {-1, -2, -3}) EXPECT_TRUE(p.subs(r == root).is_zero()) << p << " at " << root;
}

TEST(SurfacePoles, RepeatedPoleIsLambda) {
  expect_identical(law_named("lambda_triple"), law_named("poles_lambda"));
  // The same for every order: prod (r + L) is the binomial expansion, coefficient for coefficient.
  const GiNaC::realsymbol L("L");
  for (size_t n = 1; n <= 8; ++n) {
    const std::vector<ex> by_poles = coefficients_of_poles(std::vector<ex>(n - 1, L));
    const std::vector<ex> by_lambda = hurwitz_surface_coefficients(n, L);
    ASSERT_EQ(by_poles.size(), by_lambda.size());
    for (size_t k = 0; k < n; ++k) EXPECT_TRUE(by_poles[k].is_equal(by_lambda[k])) << by_poles[k] << " vs " << by_lambda[k];
  }
}

TEST(ReachingGains, NamedAndPositionalGiveTheSameLaw) {
  // named_gains.toml lists q before k: names, not order, decide.
  expect_identical(law_named("lambda_triple"), law_named("named_gains"));
}

TEST(SurfacePoles, PositiveParameterPolesAreHurwitzEverywhere) {
  const LawCheck& c = derived_check("poles_symbolic");
  EXPECT_TRUE(c.holds) << c.detail;
  EXPECT_TRUE(c.decided) << c.detail;
  ASSERT_TRUE(c.region);
  EXPECT_EQ(c.region->kind, HurwitzRegion::Kind::kAlways) << c.region->text();
}

TEST(SurfacePoles, APoleOfTheParametersGivesItsConditionAsTheRegion) {
  // Poles p1, p2 - 1, p3 with p1, p2, p3 > 0 declared: Hurwitz exactly where p2 - 1 > 0.
  const LawCheck& c = derived_check("poles_offset");
  EXPECT_TRUE(c.holds) << c.detail;  // at the default p2 = 2
  ASSERT_TRUE(c.region);
  ASSERT_EQ(c.region->kind, HurwitzRegion::Kind::kConditions) << c.region->text();
  ASSERT_EQ(c.region->conditions.size(), 1u) << c.region->text();
  const auto& params = law_named("poles_offset").params;
  const auto p2 = std::find_if(params.begin(), params.end(), [](const Parameter& p) { return p.name == "p2"; });
  ASSERT_NE(p2, params.end());
  const HurwitzRegion::Condition& cond = c.region->conditions[0];
  EXPECT_FALSE(cond.nonzero_only);
  EXPECT_TRUE((cond.expr - (p2->symbol - 1)).expand().is_zero()) << c.region->text();
}

TEST(SurfacePoles, ANegativePoleIsNotHurwitz) {
  const LawCheck& c = derived_check("pole_negative");
  EXPECT_FALSE(c.holds) << c.detail;
  EXPECT_TRUE(c.decided) << c.detail;
  ASSERT_TRUE(c.roots);
  EXPECT_EQ(c.roots->right, 1) << c.detail;  // the pole -1: a root at +1
  ASSERT_TRUE(c.region);
  EXPECT_EQ(c.region->kind, HurwitzRegion::Kind::kNever) << c.region->text();
}

}  // namespace
}  // namespace lawgen

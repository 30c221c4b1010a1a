// The generic design machinery on small cases with known answers: realizability by rank, Hurwitz
// surfaces for n in {1, 2, 3, 6, 10, 20}, reaching conditions, Routh–Hurwitz, the sign of V',
// zero dynamics and coordinate changes.
#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "check/definiteness.hpp"
#include "check/hurwitz.hpp"
#include "check/identity.hpp"
#include "check/zero_dynamics.hpp"
#include "laws/realize.hpp"
#include "laws/reaching_law.hpp"
#include "laws/sliding_surface.hpp"
#include "symbolic/functions.hpp"
#include "transforms/coordinate_change.hpp"

namespace lawgen {
namespace {

using GiNaC::ex;

TEST(Realize, OneInputCannotSetTwoIndependentAccelerations) {
  // The thesis' (3.26): x2' = -sin(th) u, y2' = cos(th) u - g asked to equal y1 and th.
  GiNaC::realsymbol th("th"), u("u"), y1("y1"), g("g");
  const Realization r = realize({{-GiNaC::sin(th) * u, y1, "x2' = y1"}, {GiNaC::cos(th) * u - g, th, "y2' = th"}}, {u});
  EXPECT_FALSE(r.realizable);
  EXPECT_EQ(r.rank_A, 1u);
  EXPECT_EQ(r.rank_Ab, 2u);
  ASSERT_EQ(r.solution.size(), 1u);
  // Least squares: u = -sin(th) y1 + cos(th)(th + g), with a residual orthogonal to (-sin, cos).
  EXPECT_TRUE(check_identity(r.solution[0], -GiNaC::sin(th) * y1 + GiNaC::cos(th) * (th + g)).holds) << r.solution[0];
  EXPECT_TRUE(check_identity(-GiNaC::sin(th) * r.residual[0] + GiNaC::cos(th) * r.residual[1], 0).holds);
}

TEST(Realize, ConsistentEquationsAreRealizable) {
  GiNaC::realsymbol u("u"), w("w"), x("x");
  const Realization r = realize({{u + w, x, "a"}, {u - w, 2 * x, "b"}}, {u, w});
  EXPECT_TRUE(r.realizable);
  EXPECT_TRUE(r.unique);
  EXPECT_TRUE(check_identity(r.solution[0], 3 * x / 2).holds);
  EXPECT_TRUE(check_identity(r.solution[1], -x / 2).holds);
}

TEST(Realize, AnInputTheDynamicsNeverSeeAddsNoRank) {
  // Theorem 1's omega: both surfaces' derivatives contain v'' with coefficient 1 and no omega.
  GiNaC::realsymbol vdd("vdd"), om("om"), a("a"), b("b");
  const Realization r = realize({{a + vdd, 0, "s1'"}, {b + vdd, 0, "s2'"}}, {vdd, om});
  EXPECT_FALSE(r.realizable);
  EXPECT_EQ(r.rank_A, 1u);
}

TEST(Realize, NonAffineEquationIsRejected) {
  GiNaC::realsymbol u("u");
  EXPECT_THROW(realize({{u * u, 1, "u^2 = 1"}}, {u}), std::invalid_argument);
}

class SurfaceOrder : public ::testing::TestWithParam<size_t> {};

TEST_P(SurfaceOrder, CoefficientsAreTheBinomialsOfPPlusLambda) {
  const size_t n = GetParam();
  const GiNaC::realsymbol lambda("lambda"), p("p");
  const std::vector<ex> c = hurwitz_surface_coefficients(n, lambda);
  ASSERT_EQ(c.size(), n);
  ex poly = 0;  // sum c_k p^k must be (p + lambda)^(n-1)
  for (size_t k = 0; k < n; ++k) poly += c[k] * GiNaC::pow(p, static_cast<long>(k));
  EXPECT_TRUE((poly - GiNaC::pow(p + lambda, static_cast<long>(n - 1))).expand().is_zero());
  // ... whose roots are all -lambda: Hurwitz for lambda = 1/2.
  std::vector<GiNaC::numeric> monic;
  const ex at = poly.subs(lambda == GiNaC::numeric(1, 2)).expand();
  for (long k = static_cast<long>(n) - 1; k >= 0; --k) monic.push_back(GiNaC::ex_to<GiNaC::numeric>(at.coeff(p, k)));
  EXPECT_TRUE(routh_hurwitz(monic).hurwitz);
}

TEST_P(SurfaceOrder, SurfaceOnAChainAndTheSignReachingCondition) {
  const size_t n = GetParam();
  std::vector<ex> z;
  for (size_t i = 0; i < n; ++i) z.push_back(GiNaC::realsymbol("z" + std::to_string(i + 1)));
  GiNaC::realsymbol u("u"), lambda("lambda"), k("k"), q("q");
  WorkingSystem w;
  w.states = z;
  for (size_t i = 0; i + 1 < n; ++i) w.rhs.push_back(z[i + 1]);
  w.rhs.push_back(u);
  w.inputs = {u};
  const SlidingSurface s = sliding_surface(w, z, hurwitz_surface_coefficients(n, lambda));
  // s' = sum c_k z_{k+1}' contains u with coefficient 1 (the last coefficient).
  EXPECT_TRUE(check_identity(s.s_dot.diff(u), 1).holds);
  const ReachingLaw r = make_reaching_law(ReachingKind::SignLinear, s.s, {k, q}, {{k, 2}, {q, 1}});
  EXPECT_TRUE(r.condition_holds);
  const ReachingLaw bad = make_reaching_law(ReachingKind::SignLinear, s.s, {k, q}, {{k, -1}, {q, 1}});
  EXPECT_FALSE(bad.condition_holds);
}

INSTANTIATE_TEST_SUITE_P(Orders, SurfaceOrder, ::testing::Values(1u, 2u, 3u, 6u, 10u, 20u),
                         [](const ::testing::TestParamInfo<size_t>& i) { return "n" + std::to_string(i.param); });

TEST(SlidingSurface, RejectsAStateThatIsNoChain) {
  GiNaC::realsymbol z1("z1"), z2("z2"), u("u");
  WorkingSystem w;
  w.states = {z1, z2};
  w.rhs = {2 * z2, u};  // z1' = 2 z2, not z2
  EXPECT_THROW(sliding_surface(w, {z1, z2}, hurwitz_surface_coefficients(2, 1)), std::invalid_argument);
}

TEST(ReachingLaw, SuperTwistingNeedsPositiveGains) {
  GiNaC::realsymbol s("s"), k1("k1"), k2("k2"), v("v");
  EXPECT_TRUE(make_reaching_law(ReachingKind::SuperTwisting, s, {k1, k2}, {{k1, 3}, {k2, 2}}, v).condition_holds);
  EXPECT_FALSE(make_reaching_law(ReachingKind::SuperTwisting, s, {k1, k2}, {{k1, 3}, {k2, -2}}, v).condition_holds);
}

TEST(RouthHurwitz, KnownPolynomials) {
  using N = GiNaC::numeric;
  EXPECT_TRUE(routh_hurwitz(std::vector<N>{1, 3, 3, 1}).hurwitz);  // (s + 1)^3
  const HurwitzResult r = routh_hurwitz(std::vector<N>{1, 6, 22, 56, 123, 150, 325});  // thesis (3.72) on the chain
  EXPECT_FALSE(r.hurwitz);
  EXPECT_EQ(r.right_half_plane_roots, 2);
  EXPECT_FALSE(routh_hurwitz(std::vector<N>{1, 0, 1}).hurwitz);  // s^2 + 1: on the axis
  EXPECT_FALSE(routh_hurwitz(std::vector<N>{1, 0, -10}).hurwitz);  // ASMC's zero dynamics
}

// The counts (left, axis, right) that routh_hurwitz gives for the monic polynomial `p`.
std::tuple<int, int, int> root_counts(const std::vector<GiNaC::numeric>& p) {
  const HurwitzResult r = routh_hurwitz(p);
  return {r.left_half_plane_roots, r.imaginary_axis_roots, r.right_half_plane_roots};
}

TEST(RouthHurwitz, DoubleZeroRootIsInconclusive) {
  using N = GiNaC::numeric;
  // s^2 (s + 1)^4: the shape of the FOSMC linearization with its sign terms dropped.
  const HurwitzResult r = routh_hurwitz(std::vector<N>{1, 4, 6, 4, 1, 0, 0});
  EXPECT_FALSE(r.hurwitz);
  EXPECT_TRUE(r.inconclusive());
  EXPECT_EQ(root_counts(r.charpoly), std::make_tuple(4, 2, 0));
  EXPECT_NE(r.summary().find("inconclusive by linearization"), std::string::npos) << r.summary();
  EXPECT_EQ(root_counts({1, 0, 0}), std::make_tuple(0, 2, 0));  // s^2
}

TEST(RouthHurwitz, ZeroRowsAndZeroPivots) {
  using N = GiNaC::numeric;
  EXPECT_EQ(root_counts({1, 0, 3, 0, 2}), std::make_tuple(0, 4, 0));  // (s^2 + 1)(s^2 + 2): a zero row
  EXPECT_EQ(root_counts({1, 0, 0, 0, -1}), std::make_tuple(1, 2, 1));  // (s^2 + 1)(s - 1)(s + 1)
  EXPECT_EQ(root_counts({1, 1, 2, 2, 3}), std::make_tuple(2, 0, 2));   // a zero pivot, no zero row
  EXPECT_EQ(root_counts({1, 2, 2, 4, 1, 2}), std::make_tuple(1, 4, 0));  // (s + 2)(s^2 + 1)^2
  EXPECT_EQ(root_counts({1, 0, -2, 0, 1}), std::make_tuple(2, 0, 2));  // (s - 1)^2 (s + 1)^2
  EXPECT_FALSE(routh_hurwitz(std::vector<N>{1, 0, 3, 0, 2}).hurwitz);
  EXPECT_TRUE(routh_hurwitz(std::vector<N>{1, 0, 3, 0, 2}).inconclusive());
  EXPECT_FALSE(routh_hurwitz(std::vector<N>{1, 0, 0, 0, -1}).inconclusive());  // a right root decides
}

// Polynomials built from known exact roots (real, complex pairs, imaginary pairs, zero, repeated
// and mirrored): the counts must be exactly the construction's.
TEST(RouthHurwitz, RandomPolynomialsFromKnownRoots) {
  using N = GiNaC::numeric;
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> kind(0, 4), value(1, 4), sign(0, 1), count(1, 6);
  const GiNaC::symbol s("s");
  for (int trial = 0; trial < 300; ++trial) {
    GiNaC::ex poly = 1;
    int left = 0, axis = 0, right = 0;
    const int factors = count(rng);
    for (int f = 0; f < factors; ++f) {
      const int a = value(rng), b = value(rng), side = sign(rng) ? 1 : -1;
      switch (kind(rng)) {
        case 0:  // a real root +-a
          poly *= s + side * a;
          (side > 0 ? left : right) += 1;
          break;
        case 1:  // a complex pair (+-a +- ib)
          poly *= (s + side * a) * (s + side * a) + b * b;
          (side > 0 ? left : right) += 2;
          break;
        case 2:  // an imaginary pair +-ib
          poly *= s * s + b * b;
          axis += 2;
          break;
        case 3:  // a root at zero
          poly *= s;
          axis += 1;
          break;
        default:  // a mirrored real pair +-a
          poly *= s * s - a * a;
          left += 1;
          right += 1;
      }
    }
    poly = poly.expand();
    const int n = poly.degree(s);
    std::vector<N> p;
    for (int k = n; k >= 0; --k) p.push_back(GiNaC::ex_to<N>(poly.coeff(s, k)));
    EXPECT_EQ(root_counts(p), std::make_tuple(left, axis, right)) << poly;
  }
}

TEST(Negativity, QuadraticFormsAndSlidingTerms) {
  GiNaC::realsymbol a("a"), b("b"), s("s"), k("k");
  EXPECT_EQ(check_negative(-a * a - b * b + a * b, {a, b}, {}).kind, NegativityResult::Kind::NegativeDefinite);
  EXPECT_FALSE(check_negative(-a * a + 3 * a * b - b * b, {a, b}, {}).holds());
  const NegativityResult smc = check_negative(s * (-k * sign(s) - k * s), {s}, {{k, 1}});
  EXPECT_EQ(smc.kind, NegativityResult::Kind::NegativeSemidefinite) << smc.detail;
  const NegativityResult refuted = check_negative(-a * a + a * b * b, {a, b}, {});
  EXPECT_EQ(refuted.kind, NegativityResult::Kind::Refuted);
  EXPECT_NE(refuted.detail.find("> 0 at"), std::string::npos);
}

TEST(ZeroDynamics, InvertedPendulumLeftOverIsUnstable) {
  // z1' = z2, z2' = -z1 - z2 (held), z3' = z4, z4' = 10 sin(z3) + z1: with z1, z2 at 0 the rest
  // is an inverted pendulum, roots +-sqrt(10).
  GiNaC::realsymbol z1("z1"), z2("z2"), z3("z3"), z4("z4");
  const ZeroDynamics zd = zero_dynamics({z1, z2, z3, z4}, {z2, -z1 - z2, z4, 10 * GiNaC::sin(z3) + z1}, {z1, z2}, {});
  ASSERT_EQ(zd.states.size(), 2u);
  EXPECT_FALSE(zd.stability.hurwitz);
  EXPECT_EQ(zd.stability.right_half_plane_roots, 1);
}

TEST(CoordinateChange, DerivesDynamicsAndRejectsAWrongInverse) {
  GiNaC::realsymbol x("x"), v("v"), th("th"), u("u"), eps("eps"), xb("xb");
  WorkingSystem w;
  w.states = {x, th};
  w.rhs = {v, u};
  w.inputs = {u, v};
  CoordinateChange ok{{xb, th}, {x - eps * GiNaC::sin(th), th}, {{x, xb + eps * GiNaC::sin(th)}, {th, th}}};
  WorkingSystem copy = w;
  const CoordinateChangeResult r = change_coordinates(copy, ok);
  EXPECT_TRUE(check_identity(r.derived_rhs[0], v - eps * GiNaC::cos(th) * u).holds) << r.derived_rhs[0];
  CoordinateChange wrong{{xb, th}, {x - eps * GiNaC::sin(th), th}, {{x, xb - eps * GiNaC::sin(th)}, {th, th}}};
  EXPECT_THROW(change_coordinates(w, wrong), std::invalid_argument);
}

}  // namespace
}  // namespace lawgen

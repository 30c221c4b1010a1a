// Backstepping on integrator chains of order n in {1, 2, 3, 6, 10, 20}: the closed-loop identities
// (symbolic, exact), a Hurwitz closed loop, and a bound on the law's size.
#include <gtest/gtest.h>

#include <random>

#include "check/hurwitz.hpp"
#include "emit/function_emitter.hpp"
#include "laws/backstepping.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {
namespace {

struct Chain {
  std::vector<GiNaC::ex> x;
  GiNaC::realsymbol u{"u"};
  StrictFeedbackChain sf;
  explicit Chain(size_t n) {
    std::vector<GiNaC::ex> rhs;
    for (size_t i = 0; i < n; ++i) x.push_back(GiNaC::realsymbol("x" + std::to_string(i + 1)));
    for (size_t i = 0; i + 1 < n; ++i) rhs.push_back(x[i + 1]);
    rhs.push_back(u);
    sf = as_strict_feedback(x, rhs, u);
  }
};

std::vector<GiNaC::ex> symbolic_gains(size_t n) {
  std::vector<GiNaC::ex> c;
  for (size_t i = 0; i < n; ++i) c.push_back(GiNaC::realsymbol("c" + std::to_string(i + 1)));
  return c;
}

std::vector<GiNaC::ex> rational_gains(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> num(1, 40), den(1, 10);
  std::vector<GiNaC::ex> c;
  for (size_t i = 0; i < n; ++i) c.push_back(GiNaC::numeric(num(rng), den(rng)));
  return c;
}

class BacksteppingOrder : public ::testing::TestWithParam<size_t> {};

TEST_P(BacksteppingOrder, IdentitiesHoldForSymbolicGains) {
  const size_t n = GetParam();
  Chain chain(n);
  const BacksteppingDesign d = backstep(chain.sf, symbolic_gains(n));
  const BacksteppingCheck c = verify_backstepping(d);
  EXPECT_TRUE(c.error_dynamics.holds) << c.error_dynamics.witness;
  EXPECT_TRUE(c.lyapunov_rate.holds) << c.lyapunov_rate.witness;
  // Small orders are proved by expansion; large ones by exact random evaluation.
  if (n <= 3) {
    EXPECT_EQ(c.lyapunov_rate.method, IdentityMethod::Expansion);
  }
}

TEST_P(BacksteppingOrder, IdentitiesProvedByExpansionForRationalGains) {
  const size_t n = GetParam();
  Chain chain(n);
  const BacksteppingDesign d = backstep(chain.sf, rational_gains(n, 7));
  IdentityOptions expand;
  expand.mode = IdentityOptions::Mode::Expansion;
  const BacksteppingCheck c = verify_backstepping(d, expand);
  EXPECT_TRUE(c.error_dynamics.holds) << c.error_dynamics.witness;
  EXPECT_TRUE(c.lyapunov_rate.holds) << c.lyapunov_rate.witness;
  EXPECT_EQ(c.lyapunov_rate.method, IdentityMethod::Expansion);
}

TEST_P(BacksteppingOrder, ClosedLoopIsHurwitz) {
  const size_t n = GetParam();
  Chain chain(n);
  for (unsigned seed : {1u, 2u}) {
    const BacksteppingDesign d = backstep(chain.sf, rational_gains(n, seed));
    std::vector<GiNaC::ex> closed = chain.sf.field();
    closed.back() = d.control();
    const HurwitzResult h = routh_hurwitz(jacobian_at(closed, chain.x, {}));
    EXPECT_TRUE(h.hurwitz) << h.summary();
  }
}

TEST_P(BacksteppingOrder, LawSizeGrowsPolynomially) {
  // Expanded, the law with symbolic gains has ~2.1^n terms (2616 at n = 10, millions at n = 20).
  // Shared and CSE'd it is polynomial: measured 110, 631 and 8435 operations at n = 6, 10, 20
  // (about n^3.4, from flattened sums of coefficients). A cubic bound fails on any return of the
  // exponential blow-up and on a worse polynomial.
  const size_t n = GetParam();
  Chain chain(n);
  auto gains = symbolic_gains(n);
  const BacksteppingDesign d = backstep(chain.sf, gains);
  emit::FunctionDef def{"law", {{"x", chain.x}, {"c", gains}}, {{"u", {d.control()}}}};
  const emit::EmittedFunction f = emit::emit_function(def);
  EXPECT_LE(f.ops, static_cast<long>(2 * n * n * n + 50)) << "n = " << n;
  EXPECT_LE(graph_size(d.control()), n * n * n + 50) << "n = " << n;
}

INSTANTIATE_TEST_SUITE_P(Orders, BacksteppingOrder, ::testing::Values(1u, 2u, 3u, 6u, 10u, 20u),
                         [](const ::testing::TestParamInfo<size_t>& i) { return "n" + std::to_string(i.param); });

TEST(Backstepping, UnitGainsOnSixChainGiveKnownLaw) {
  // With c_i = 1 the recursion of thesis §3.3 gives u = -13 x1 - 38 x2 - 51 x3 - 40 x4 - 20 x5 - 6 x6,
  // whose closed loop has characteristic polynomial s^6 + 6 s^5 + 20 s^4 + 40 s^3 + 51 s^2 + 38 s + 13
  // (hand-checked: the e-dynamics matrix is tridiagonal with -1 on the diagonal, +-1 beside it).
  Chain chain(6);
  const BacksteppingDesign d = backstep(chain.sf, std::vector<GiNaC::ex>(6, 1));
  const GiNaC::ex expected = -13 * chain.x[0] - 38 * chain.x[1] - 51 * chain.x[2] - 40 * chain.x[3] -
                             20 * chain.x[4] - 6 * chain.x[5];
  EXPECT_TRUE((d.control() - expected).expand().is_zero()) << d.control().expand();
}

TEST(Backstepping, BrokenLawFailsVerification) {
  // The check must be able to fail: perturb one coefficient of the law.
  Chain chain(4);
  BacksteppingDesign d = backstep(chain.sf, symbolic_gains(4));
  d.virtual_control.back() += GiNaC::numeric(1, 1000) * chain.x[1];
  const BacksteppingCheck c = verify_backstepping(d);
  EXPECT_FALSE(c.error_dynamics.holds);
  EXPECT_FALSE(c.error_dynamics.witness.empty());
}

TEST(Backstepping, NonlinearStrictFeedbackChain) {
  // x1' = x1^2 + x2, x2' = sin(x1) + (2 + x1^2) u: f and g nonlinear, g nonvanishing.
  GiNaC::realsymbol x1("x1"), x2("x2"), u("u"), c1("c1"), c2("c2");
  const StrictFeedbackChain sf = as_strict_feedback({x1, x2}, {x1 * x1 + x2, GiNaC::sin(x1) + (2 + x1 * x1) * u}, u);
  const BacksteppingDesign d = backstep(sf, {c1, c2});
  const BacksteppingCheck c = verify_backstepping(d);
  EXPECT_TRUE(c.error_dynamics.holds) << c.error_dynamics.witness;
  EXPECT_TRUE(c.lyapunov_rate.holds) << c.lyapunov_rate.witness;
}

TEST(StrictFeedback, RejectsWrongStructure) {
  GiNaC::realsymbol x1("x1"), x2("x2"), u("u");
  EXPECT_THROW(as_strict_feedback({x1, x2}, {x2 * x2, u}, u), std::invalid_argument);   // not affine
  EXPECT_THROW(as_strict_feedback({x1, x2}, {x2 + u, u}, u), std::invalid_argument);    // input too early
  EXPECT_THROW(as_strict_feedback({x1, x2}, {x1, u}, u), std::invalid_argument);        // g1 = 0
}

}  // namespace
}  // namespace lawgen

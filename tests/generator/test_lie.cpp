// The memoized Lie derivative equals GiNaC's diff-based one, and stays small on shared graphs.
#include <gtest/gtest.h>

#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {
namespace {

TEST(LieDerivative, MatchesDiffOnNonlinearExpressions) {
  GiNaC::realsymbol x("x"), y("y"), th("th"), u("u"), k("k");
  const std::vector<GiNaC::ex> states{x, y, th};
  const std::vector<GiNaC::ex> field{y, -GiNaC::sin(th) * u, x * y + k};
  const std::vector<GiNaC::ex> hs{x * GiNaC::cos(th) + GiNaC::pow(y, 3) / k, GiNaC::exp(x * y) * GiNaC::atan(th),
                                  GiNaC::sqrt(1 + x * x) - GiNaC::log(2 + y * y), GiNaC::pow(x, th)};
  LieDerivative along(states, field);
  for (const auto& h : hs) {
    const GiNaC::ex a = along(h), b = lie_derivative_by_diff(h, states, field);
    EXPECT_TRUE((a - b).expand().normal().is_zero()) << h << ": " << a << " vs " << b;
  }
}

TEST(LieDerivative, ParametersAreConstant) {
  GiNaC::realsymbol x("x"), k("k");
  LieDerivative along({x}, {-k * x});
  EXPECT_TRUE((along(k * x * x) - (-2 * k * k * x * x)).expand().is_zero());
  EXPECT_TRUE(along(k).is_zero());
}

TEST(LieDerivative, RepeatedDerivativesOfSharedGraphsStaySmall) {
  // h_{i+1} = h_i^2 + h_i: as a tree h_20 has ~2^20 nodes; as a graph it has 3 per level.
  GiNaC::realsymbol x("x");
  GiNaC::ex h = x;
  for (int i = 0; i < 20; ++i) h = h * h + h;
  ASSERT_LT(graph_size(h), 100u);
  LieDerivative along({x}, {1});
  const GiNaC::ex dh = along(h);
  EXPECT_LT(graph_size(dh), 400u);
}

}  // namespace
}  // namespace lawgen

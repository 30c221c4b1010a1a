// The second plant, from its spec alone (examples/quadrotor): its flat-output law stabilizes it.
#include <gtest/gtest.h>

#include "closed_loop_run.hpp"
#include "registry.hpp"

namespace {

using lawgen_generated::LawInfo;

TEST(QuadrotorFlat, SettlesFromOffsetsInPositionVelocityAndAttitude) {
  ASSERT_EQ(lawgen_generated::kLaws.size(), 1u);
  const LawInfo& law = *lawgen_generated::kLaws[0];
  ASSERT_STREQ(law.name, "quadrotor.flat_bs");
  const std::vector<std::vector<double>> ics{{1, 0, 0.5, 0, 0.2, 0}, {-2, 0.5, 1, -0.5, 0, 0.3}, {0.5, -1, -1, 1, -0.4, 0.5}};
  for (const auto& x0 : ics) {
    lawgen_test::Run<LawInfo> r;
    r.law = &law;
    r.x0 = x0;
    r.options.t_end = 40;
    const lawsim::Summary s = lawgen_test::simulate(r);
    EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
    EXPECT_LT(s.max_abs_state(4), 1.5707963267948966);
  }
}

}  // namespace

// The inertia-wheel pendulum (examples/inertia_wheel): backstepping on the linearizing output the
// structure step finds balances it, continuous and sampled at 1 kHz.
#include <gtest/gtest.h>

#include <string>

#include "closed_loop_run.hpp"
#include "registry.hpp"

namespace {

using lawgen_generated::LawInfo;

TEST(InertiaWheelFlat, BalancesFromTiltedStartsContinuousAndSampled) {
  const LawInfo* found = nullptr;
  for (const LawInfo* l : lawgen_generated::kLaws)
    if (std::string(l->name) == "inertia_wheel.flat_bs") found = l;
  ASSERT_NE(found, nullptr) << "inertia_wheel.flat_bs is not in the generated registry";
  const LawInfo& law = *found;
  // State (q1, w1, q2, w2): the pendulum tilted by up to 0.4 rad, moving, the wheel turning.
  const std::vector<std::vector<double>> ics{{0.2, 0, 0, 0}, {-0.4, 0.5, 1, -2}, {0.3, -1, -2, 5}};
  for (const bool sampled : {false, true}) {
    for (const auto& x0 : ics) {
      lawgen_test::Run<LawInfo> r;
      r.law = &law;
      r.x0 = x0;
      r.options.t_end = 20;
      if (sampled) {
        r.options.method = lawsim::Method::kSampled;
        r.options.sample_rate = 1000;
      }
      const lawsim::Summary s = lawgen_test::simulate(r);
      EXPECT_TRUE(s.settled) << (sampled ? "sampled" : "continuous") << ", final |x| = " << s.final_state_norm;
      // The linearizing output's chain needs cos(q1) != 0: the pendulum never reaches horizontal.
      EXPECT_LT(s.max_abs_state(0), 1.5707963267948966);
    }
  }
}

}  // namespace

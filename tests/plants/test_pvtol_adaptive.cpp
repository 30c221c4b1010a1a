// The adaptive sliding mode on the flat outputs (recipes/flat_asmc.toml) on the true PVTOL whose
// rolling-moment actuator adds an unknown constant offset b to the commanded u2.
#include <gtest/gtest.h>

#include <cmath>

#include "pvtol_cases.hpp"

namespace {

using namespace pvtol_cases;

constexpr double kHalfPi = 1.5707963267948966;

lawgen_test::Run<LawInfo> biased_run(const Ic& ic, double eps, double g, double b, const char* law) {
  auto r = flat_run(ic, eps, g, law);
  r.bias_input = 1;  // u2
  r.bias = b;
  r.options.method = lawsim::Method::kSampled;  // sign() switches: run as on hardware
  r.options.sample_rate = 1000;
  return r;
}

TEST(PvtolAdaptive, EveryThesisInitialConditionSettlesWithinThirtySecondsWhateverTheOffset) {
  for (const Ic& ic : kThesisIcs)
    for (double eps : {0.01, 0.1, 0.5, 1.0})
      for (double g : {1.0, 9.81})
        for (double b : {-0.5, 0.0, 0.5}) {
          const lawsim::Summary s = lawgen_test::simulate(biased_run(ic, eps, g, b, "pvtol.flat_asmc"));
          SCOPED_TRACE(std::string("fig. ") + ic.figure + " eps " + std::to_string(eps) + " g " + std::to_string(g) +
                       " b " + std::to_string(b));
          EXPECT_TRUE(s.settled) << "final |x| = " << s.final_state_norm;
          ASSERT_TRUE(s.settling_time.has_value());
          EXPECT_LT(*s.settling_time, 30.0);
          EXPECT_LT(s.max_abs_state(4), kHalfPi) << "theta left (-pi/2, pi/2)";
        }
}

TEST(PvtolAdaptive, TheSameSlidingModeWithoutTheEstimateKeepsAnOffsetError) {
  // flat_smc is flat_asmc without b_hat. Its switching gain k = 0.05 is far below what the offset
  // needs (|phi b| = g |b| near hover), so s settles where q s balances phi b and the aircraft
  // hovers off target, at x_bar = s / lambda^3 = g b / (q lambda^3) (2.9 for g = 1, 28.6 for
  // g = 9.81; measured |x| 2.63 and 28.3 at t = 30 s): the adaptation is what removes the error.
  for (double g : {1.0, 9.81}) {
    const lawsim::Summary s = lawgen_test::simulate(biased_run(kThesisIcs[0], 0.1, g, 0.5, "pvtol.flat_smc"));
    SCOPED_TRACE("g " + std::to_string(g));
    EXPECT_FALSE(s.settled);
    const double predicted = g * 0.5 / (0.5 * 0.7 * 0.7 * 0.7);
    EXPECT_GT(s.final_state_norm, 0.5 * predicted);
  }
}

}  // namespace

// An energy swing-up law (examples/<plant>/recipes/swing_up.toml: LAWGEN_SWING_LAW, compiled
// once per plant against its generated registry) as a user runs it: the generated law on the
// generated plant, sampled at 1 kHz (zero-order hold) with the spec's actuator limit on what the
// plant receives. From starts near the hanging position (the plant's angle state near pi, the
// actuated coordinate displaced or not, moving or not) the pendulum must come up and stay:
// settled modulo full turns (|x| < 1e-3 with the angle wrapped) within 25 s, the actuated
// coordinate within LAWGEN_SWING_TRAVEL of the origin on the way. With the energy gain at 0 the
// same law must not bring it up from the same starts: the swing-up, not the LQR, does it. The
// README quotes the worst of these runs per plant; the test fails when the quote drifts from them.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "closed_loop_run.hpp"
#include "folded_text.hpp"
#include "registry.hpp"

namespace {

using lawgen_generated::LawInfo;

constexpr double kPi = 3.141592653589793;

const LawInfo& swing_up_law() {
  for (const LawInfo* l : lawgen_generated::kLaws)
    if (std::string(l->name) == LAWGEN_SWING_LAW) return *l;
  throw std::runtime_error(LAWGEN_SWING_LAW " is not in the generated registry");
}

// The pendulum's angle: the plant's one angle state; its rate is the next state.
int angle_index(const LawInfo& law) {
  if (law.plant->num_angle_states != 1) throw std::runtime_error("expected one angle state");
  return law.plant->angle_states[0];
}

// Sampled at 1 kHz (zero-order hold), 30 s, the plant's actuator limits on.
lawsim::Summary run(const LawInfo& law, const std::vector<double>& x0, const std::map<std::string, double>& law_set = {}) {
  lawgen_test::Run<LawInfo> r;
  r.law = &law;
  r.x0 = x0;
  r.law_set = law_set;
  r.limits = true;
  r.options.method = lawsim::Method::kSampled;
  r.options.sample_rate = 1000;
  r.options.t_end = 30;
  r.options.divergence_bound = 1e3;
  r.options.angle_states.assign(law.plant->angle_states, law.plant->angle_states + law.plant->num_angle_states);
  return lawgen_test::simulate(r);
}

// The pendulum 0.1 to 1 rad from hanging, or hanging and moving, the actuated coordinate (state 0)
// and its rate (state 1) off centre.
struct Start {
  double q0, w0, angle_offset, rate;
};
const std::vector<Start> kStarts{{0, 0, -0.1, 0}, {0, 0, 0.3, 0}, {0, 0, -1.0, 0}, {1, 0, 0, 0.5}, {-0.5, 0.5, 0.05, -0.2}};

std::vector<double> state_of(const LawInfo& law, const Start& s) {
  std::vector<double> x(static_cast<size_t>(law.plant->num_states), 0.0);
  const auto a = static_cast<size_t>(angle_index(law));
  x[0] = s.q0;
  x[1] = s.w0;
  x[a] = kPi + s.angle_offset;
  x[a + 1] = s.rate;
  return x;
}

TEST(SwingUp, SwingsUpFromNearTheBottomSampledAt1kHzWithTheLimitOn) {
  const LawInfo& law = swing_up_law();
  ASSERT_EQ(law.plant->num_limited_inputs, 1) << "the spec declares its actuator limit";
  const int a = angle_index(law);
  double worst_settling = 0, worst_travel = 0, worst_saturated = 0;
  for (const auto& start : kStarts) {
    const std::vector<double> x0 = state_of(law, start);
    const lawsim::Summary s = run(law, x0);
    worst_settling = std::max(worst_settling, s.settling_time_modulo_turns.value_or(1e9));
    worst_travel = std::max(worst_travel, s.max_abs_state(0));
    worst_saturated = std::max(worst_saturated, 100 * s.saturated_fraction(0));
    SCOPED_TRACE("from " + std::string(law.plant->state_names[0]) + " = " + std::to_string(x0[0]) + ", " +
                 law.plant->state_names[1] + " = " + std::to_string(x0[1]) + ", " + law.plant->state_names[a] + " = " +
                 std::to_string(x0[static_cast<size_t>(a)]) + ", " + law.plant->state_names[a + 1] + " = " +
                 std::to_string(x0[static_cast<size_t>(a) + 1]));
    EXPECT_EQ(s.termination, lawsim::Termination::kCompleted);
    EXPECT_TRUE(s.settled_modulo_turns) << "final state " << s.final_state.transpose();
    ASSERT_TRUE(s.settling_time_modulo_turns.has_value());
    EXPECT_LT(*s.settling_time_modulo_turns, 25.0);
    EXPECT_LT(s.max_abs_state(0), LAWGEN_SWING_TRAVEL) << law.plant->state_names[0] << " ran off";
    std::printf("[ swing-up ] %s from %s = %.3f: upright (mod 2 pi) from t = %.2f s, final %s = %.4f, max |%s| = %.2f, "
                "peak |%s| command %.3g, saturated %.1f%% of the time\n",
                law.name, law.plant->state_names[a], x0[static_cast<size_t>(a)], s.settling_time_modulo_turns.value_or(-1),
                law.plant->state_names[a], s.final_state(a), law.plant->state_names[0], s.max_abs_state(0),
                law.plant->input_names[0], s.peak_abs_input(0), 100 * s.saturated_fraction(0));
  }
  char quote[300];
  std::snprintf(quote, sizeof quote, "%s: upright within %.1f s, |%s| at most %.1f %s, %s saturated at most %.1f %% of the time",
                law.plant->name, worst_settling, law.plant->state_names[0], worst_travel, law.plant->state_units[0],
                law.plant->input_names[0], worst_saturated);
  const std::string flat = testtext::folded_text(LAWGEN_README);
  EXPECT_NE(flat.find(quote), std::string::npos) << "README.md should say: " << quote;
}

TEST(SwingUp, WithoutTheEnergyTermThePendulumStaysDown) {
  const LawInfo& law = swing_up_law();
  for (const auto& start : kStarts) {
    const lawsim::Summary s = run(law, state_of(law, start), {{"k_E", 0.0}});
    EXPECT_FALSE(s.settled_modulo_turns) << "from " << start.angle_offset << " off hanging: the LQR alone brought it up";
  }
}

}  // namespace

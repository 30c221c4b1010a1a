// The cart-pole's energy swing-up (examples/cartpole/recipes/swing_up.toml) as a user runs it:
// the generated law on the generated plant through the registry, sampled at 1 kHz (zero-order
// hold) with the spec's +-10 N limit on what the plant receives. From starts near the hanging
// position the pole must come up and stay: settled modulo full turns (|x| < 1e-3 with theta
// wrapped) within 25 s, the cart within 3 m of the origin on the way. With the energy gain at 0
// the same law must not bring the pole up from the same starts: the swing-up, not the LQR, does it.
// The README quotes the worst of these runs; the test fails when the quote drifts from them.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "registry.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_limits.hpp"
#include "simulation/simulate.hpp"

namespace {

using lawgen_generated::LawInfo;

constexpr double kPi = 3.141592653589793;

const LawInfo& swing_up_law() {
  for (const LawInfo* l : lawgen_generated::kLaws)
    if (std::string(l->name) == "cartpole.swing_up") return *l;
  throw std::runtime_error("cartpole.swing_up is not in the generated registry");
}

int param_index(const LawInfo& law, const std::string& name) {
  for (int i = 0; i < law.num_params; ++i)
    if (name == law.param_names[i]) return i;
  throw std::runtime_error("no parameter " + name);
}

lawsim::Summary run(const LawInfo& law, const std::vector<double>& x0, const std::vector<double>& law_params) {
  const auto& plant = *law.plant;
  const std::vector<double> plant_params(plant.param_defaults, plant.param_defaults + plant.num_params);
  lawsim::SimOptions opt;
  opt.method = lawsim::Method::kSampled;
  opt.sample_rate = 1000;
  opt.t_end = 30;
  opt.divergence_bound = 1e3;
  opt.angle_states.assign(plant.angle_states, plant.angle_states + plant.num_angle_states);
  for (int k = 0; k < plant.num_limited_inputs; ++k)
    opt.limits.push_back({plant.limited_inputs[k], plant.input_min[k], plant.input_max[k]});
  const lawsim::LoopDims dims{plant.num_states, plant.num_inputs, law.num_ctrl_states};
  lawsim::SaturatedPlant saturated(lawsim::BoundPlant{plant.rhs, plant_params.data()}, dims.inputs, opt.limits);
  lawsim::ClosedLoop loop(dims, saturated, lawsim::BoundLaw{law.eval, law_params.data()});
  return lawsim::simulate(loop, opt, Eigen::Map<const Eigen::VectorXd>(x0.data(), static_cast<Eigen::Index>(x0.size())),
                          Eigen::VectorXd(0));
}

// (x, vx, theta, omega): the pole 0.1 to 1 rad from hanging, or hanging and moving, the cart off centre.
const std::vector<std::vector<double>> kStarts{
    {0, 0, kPi - 0.1, 0}, {0, 0, kPi + 0.3, 0}, {0, 0, kPi - 1.0, 0}, {1, 0, kPi, 0.5}, {-0.5, 0.5, kPi + 0.05, -0.2}};

TEST(CartpoleSwingUp, SwingsUpFromNearTheBottomSampledAt1kHzWithTheForceLimitOn) {
  const LawInfo& law = swing_up_law();
  ASSERT_EQ(law.plant->num_limited_inputs, 1) << "the cart-pole spec declares its force limit";
  ASSERT_EQ(std::string(law.plant->state_names[2]), "theta");
  const std::vector<double> params(law.param_defaults, law.param_defaults + law.num_params);
  double worst_settling = 0, worst_travel = 0, worst_saturated = 0;
  for (const auto& x0 : kStarts) {
    const lawsim::Summary s = run(law, x0, params);
    worst_settling = std::max(worst_settling, s.settling_time_modulo_turns.value_or(1e9));
    worst_travel = std::max(worst_travel, s.max_abs_state(0));
    worst_saturated = std::max(worst_saturated, 100 * s.saturated_fraction(0));
    SCOPED_TRACE("from x = " + std::to_string(x0[0]) + ", vx = " + std::to_string(x0[1]) + ", theta = " +
                 std::to_string(x0[2]) + ", omega = " + std::to_string(x0[3]));
    EXPECT_EQ(s.termination, lawsim::Termination::kCompleted);
    EXPECT_TRUE(s.settled_modulo_turns) << "final state " << s.final_state.transpose();
    ASSERT_TRUE(s.settling_time_modulo_turns.has_value());
    EXPECT_LT(*s.settling_time_modulo_turns, 25.0);
    EXPECT_LT(s.max_abs_state(0), 3.0) << "the cart ran off";
    std::printf("[ swing-up ] from theta = %.3f: upright (mod 2 pi) from t = %.2f s, final theta = %.4f, max |x| = %.2f m, "
                "peak |F| command %.3g N, saturated %.1f%% of the time\n",
                x0[2], s.settling_time_modulo_turns.value_or(-1), s.final_state(2), s.max_abs_state(0), s.peak_abs_input(0),
                100 * s.saturated_fraction(0));
  }
  char quote[200];
  std::snprintf(quote, sizeof quote, "upright within %.1f s, the cart within %.1f m of the origin, the force saturated at most %.1f %%",
                worst_settling, worst_travel, worst_saturated);
  std::ifstream readme(LAWGEN_README);
  std::stringstream text;
  text << readme.rdbuf();
  std::string flat = text.str();
  std::replace(flat.begin(), flat.end(), '\n', ' ');
  EXPECT_NE(flat.find(quote), std::string::npos) << "README.md should say: " << quote;
}

TEST(CartpoleSwingUp, WithoutTheEnergyTermThePoleStaysDown) {
  const LawInfo& law = swing_up_law();
  std::vector<double> params(law.param_defaults, law.param_defaults + law.num_params);
  params[static_cast<size_t>(param_index(law, "k_E"))] = 0;
  for (const auto& x0 : kStarts) {
    const lawsim::Summary s = run(law, x0, params);
    EXPECT_FALSE(s.settled_modulo_turns) << "from theta = " << x0[2] << ": the LQR alone brought the pole up";
  }
}

}  // namespace

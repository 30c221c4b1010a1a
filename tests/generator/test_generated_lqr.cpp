// Every generated LQR law (a law named "<plant>.lqr") on its generated plant, as a user runs it:
// through the registry's tables, sampled at 1 kHz (zero-order hold), with the plant's actuator
// limits on (PlantInfo's limited inputs; the plant receives the saturated command). From the
// stated start x0 = x_eq + 0.05 in every position coordinate (rad or m), velocities 0, the run must
// reach |x - x_eq| < 1e-3 within 20 s and stay finite.
//
// The equilibrium is the law's operating point in the project lawgen derives from the same spec
// (the regeneration test makes sure generated/ is what this spec gives).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "model/lagrange.hpp"
#include "registry.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_limits.hpp"
#include "simulation/simulate.hpp"
#include "spec/project.hpp"
#include "symbolic/evaluate.hpp"

namespace lawgen {
namespace {

constexpr double kOffset = 0.05;
constexpr double kDuration = 20.0;
constexpr double kTolerance = 1e-3;

TEST(GeneratedLqr, StabilizesThePlantSampledAt1kHzWithLimitsOn) {
  const auto proj = load_project(LAWGEN_NUMERIC_SPEC, Overrides{});
  int tested = 0;
  for (const auto* info : lawgen_generated::kLaws) {
    const std::string name = info->name;
    if (name.size() < 4 || name.substr(name.size() - 4) != ".lqr") continue;
    const Law* law = nullptr;
    for (const auto& l : proj->laws)
      if (l.qualified_name() == name) law = &l;
    ASSERT_NE(law, nullptr) << name;
    const auto& plant = *info->plant;
    const Plant& model = *law->plant;
    ASSERT_FALSE(law->operating_point.empty()) << name;
    ASSERT_GT(plant.num_limited_inputs, 0) << name << ": the plant declares no actuator limits";

    Eigen::VectorXd x_eq(plant.num_states), x0(plant.num_states);
    const GiNaC::exmap defaults = model.param_values();
    for (int i = 0; i < plant.num_states; ++i) {
      const auto& s = model.state[static_cast<size_t>(i)];
      x_eq[i] = evaluate_float(law->operating_point.at(s), defaults).to_double();
      // Position coordinates are those a velocity integrates: the Lagrangian plants' q's.
      const bool position = model.lagrange && std::any_of(model.lagrange->q.begin(), model.lagrange->q.end(),
                                                            [&](const GiNaC::realsymbol& q) { return q.is_equal(s); });
      x0[i] = x_eq[i] + (position ? kOffset : 0.0);
    }
    std::vector<double> plant_params(plant.param_defaults, plant.param_defaults + plant.num_params);
    std::vector<double> law_params(info->param_defaults, info->param_defaults + info->num_params);
    lawsim::SimOptions opt;
    opt.method = lawsim::Method::kSampled;
    opt.sample_rate = 1000;
    opt.t_end = kDuration;
    opt.divergence_bound = 1e3;
    for (int k = 0; k < plant.num_limited_inputs; ++k)
      opt.limits.push_back({plant.limited_inputs[k], plant.input_min[k], plant.input_max[k]});
    const lawsim::LoopDims dims{plant.num_states, plant.num_inputs, info->num_ctrl_states};
    lawsim::SaturatedPlant saturated(lawsim::BoundPlant{plant.rhs, plant_params.data()}, dims.inputs, opt.limits);
    lawsim::ClosedLoop loop(dims, saturated, lawsim::BoundLaw{info->eval, law_params.data()});
    const lawsim::Summary s = lawsim::simulate(loop, opt, x0, Eigen::VectorXd(0));
    EXPECT_EQ(s.termination, lawsim::Termination::kCompleted) << name;
    const double error = (s.final_state - x_eq).norm();
    EXPECT_LT(error, kTolerance) << name << ": x - x_eq = " << (s.final_state - x_eq).transpose() << " at t = " << s.final_time;
    for (const auto& l : opt.limits)
      std::printf("[ lqr      ] %-24s |x - x_eq| = %.2e at t = %g; %s in [%g, %g], peak |command| %.3g, saturated %.1f%% of the time\n",
                  info->name, error, s.final_time, plant.input_names[l.input], l.lo, l.hi, s.peak_abs_input[l.input],
                  100 * s.saturated_fraction[l.input]);
    ++tested;
  }
  if (tested == 0) GTEST_SKIP() << "no LQR law in this project";
}

}  // namespace
}  // namespace lawgen

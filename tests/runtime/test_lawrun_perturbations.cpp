// A scenario's perturbations: law_scale (the law's model of a plant parameter) and input_bias
// (an actuator offset), and [robustness]. What valid keys mean for the planned runs, that the
// bias wrapper adds exactly the bias to what the plant receives and nothing to what is recorded,
// and that every bad value is an InputError naming the file, the line and the key.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"
#include "scenario_parsing.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_bias.hpp"
#include "simulation/simulate.hpp"

namespace {

using lawrun_test::error_of;
using lawrun_test::expect_error;
using lawrun_test::parse;
using lawrun_test::registry;

using Eigen::VectorXd;
using lawrun::ScenarioFile;

// The [sweep] and [plants] tables, then one flat-law scenario on the aircraft with `keys` as its
// last lines; `after` follows the scenario. The scenario's table starts at line kScenarioLine.
std::string flat_text(const std::string& keys, const std::string& after = "",
                      const std::string& laws = R"(["pvtol.flat_bs", "pvtol.flat_smc"])") {
  return std::string("[sweep]\neps = [0.5, 1.0]\ng = [9.81]\n") + lawrun_test::kPlantsToml + R"(
[[scenario]]
name = "flat"
title = "flat"
figures = "-"
design = "flat"
ic_coordinates = "pvtol"
ic = [1.0, 0.0, 0.5, 0.0, 0.2, 0.0]
laws = )" + laws + "\nmethods = [\"dopri5\", \"sampled:100\"]\n" + keys + after;
}

TEST(LawrunLawScale, EachFactorIsOneMoreRunLabelledInItsFileName) {
  const ScenarioFile file = parse(flat_text("law_scale = { eps = [0.8, 1.2] }\n"));
  const auto& s = file.scenarios[0];
  ASSERT_EQ(s.law_scales.size(), 2u);
  EXPECT_EQ(s.law_scales[0].parameter, "eps");
  EXPECT_EQ(s.law_scales[1].factor, 1.2);
  EXPECT_EQ(s.law_scales[0].label(), "law eps = 0.8 × plant's");
  const auto runs = lawrun::plan_runs(file, registry());
  // 2 sweep points x 2 laws x 2 methods x (nominal, 0.8, 1.2).
  ASSERT_EQ(runs.size(), 2u * 2 * 2 * 3);
  EXPECT_FALSE(runs[0].law_model.has_value());
  EXPECT_EQ(runs[0].stem, "runs/flat/eps0.5_g9.81/pvtol.flat_bs__dopri5");
  EXPECT_EQ(runs[1].stem, "runs/flat/eps0.5_g9.81/pvtol.flat_bs__dopri5__law-eps-x0.8");
  EXPECT_EQ(runs[2].stem, "runs/flat/eps0.5_g9.81/pvtol.flat_bs__dopri5__law-eps-x1.2");
}

TEST(LawrunLawScale, ChangesTheLawsParameterVectorAndNothingElse) {
  // The initial condition is given on the chain and carried over with the plant's eps, so it
  // must not move when only the law's eps does.
  std::string text = flat_text("law_scale = { eps = [0.8] }\n");
  text.replace(text.find("ic_coordinates = \"pvtol\""), 24, "ic_coordinates = \"chain6\"");
  const auto runs = lawrun::plan_runs(parse(text), registry());
  const auto& nominal = runs[0].request;
  const auto& scaled = runs[1].request;
  ASSERT_TRUE(runs[1].law_model.has_value());
  // pvtol's parameters are m, J, g, eps; the law's are the plant's followed by its gains.
  EXPECT_EQ(scaled.plant_params, nominal.plant_params);
  EXPECT_EQ(nominal.plant_params[3], 0.5);
  EXPECT_EQ(nominal.law_params[3], 0.5);
  EXPECT_DOUBLE_EQ(scaled.law_params[3], 0.8 * 0.5);
  VectorXd others = scaled.law_params;
  others[3] = nominal.law_params[3];
  EXPECT_EQ(others, nominal.law_params) << "only eps may differ";
  EXPECT_EQ(scaled.x0, nominal.x0);
  EXPECT_NEAR(nominal.x0[0], 1.0 + 0.5 * std::sin(0.2), 1e-14) << "x = x1 + eps sin(theta) with the plant's eps";
  EXPECT_EQ(scaled.c0, nominal.c0);
  EXPECT_EQ(scaled.sim.t_end, nominal.sim.t_end);
  EXPECT_EQ(scaled.sim.method, nominal.sim.method);
  EXPECT_FALSE(scaled.disturbance || scaled.input_bias);
}

TEST(LawrunLawScale, BadValuesAreErrorsAtTheirLineNamingTheKey) {
  const std::string key = "law_scale = ";
  expect_error(flat_text("law_scale = { zeta = [0.8] }\n"), key,
               "key 'scenario[0].law_scale.zeta': unknown parameter 'zeta': no law of the scenario has it");
  // k is a gain of flat_smc, not a parameter of the plant the factor would multiply.
  expect_error(flat_text("law_scale = { k = [0.8] }\n"), key,
               "key 'scenario[0].law_scale.k': law 'pvtol.flat_bs' has no parameter 'k' of its plant 'pvtol' to scale "
               "(the plant's parameters: m, J, g, eps)");
  expect_error(flat_text("law_scale = { eps = [0.8] }\n", "", R"(["pvtol.flat_bs", "chain6.thesis_bs_derived"])"), key,
               "law 'chain6.thesis_bs_derived' has no parameter 'eps' of its plant 'chain6' to scale (the plant's "
               "parameters: none)");
  expect_error(flat_text("law_scale = { eps = [0.8, -1.2] }\n"), key,
               "key 'scenario[0].law_scale.eps': a factor must be positive, got -1.2");
  expect_error(flat_text("law_scale = { eps = [0.0] }\n"), key, "key 'scenario[0].law_scale.eps': a factor must be positive, got 0");
  expect_error(flat_text("law_scale = { eps = [nan] }\n"), key, "key 'scenario[0].law_scale.eps[0]': expected a finite number, got nan");
  expect_error(flat_text("law_scale = { eps = [inf] }\n"), key, "key 'scenario[0].law_scale.eps[0]': expected a finite number, got inf");
  expect_error(flat_text("law_scale = { eps = [1.0] }\n"), key, "factor 1 is the nominal run, which always runs");
  expect_error(flat_text("law_scale = { eps = [0.8, 0.8] }\n"), key, "key 'scenario[0].law_scale.eps': factor 0.8 is listed twice");
  expect_error(flat_text("law_scale = { eps = [] }\n"), key, "key 'scenario[0].law_scale.eps': expected a non-empty array of factors");
  expect_error(flat_text("law_scale = { eps = \"0.8\" }\n"), key, "key 'scenario[0].law_scale.eps': expected an array");
  expect_error(flat_text("law_scale = {}\n"), key, "key 'scenario[0].law_scale': expected at least one parameter");
  expect_error(flat_text("law_scale = [0.8]\n"), key, "key 'scenario[0].law_scale': expected a table");
}

TEST(LawrunInputBias, IsParsedAndResolvedToTheInputsIndex) {
  const ScenarioFile file =
      parse(flat_text("input_bias = { input = \"u2\", value = 0.5, description = \"a torque offset\" }\n"));
  ASSERT_TRUE(file.scenarios[0].input_bias.has_value());
  EXPECT_EQ(file.scenarios[0].input_bias->description, "a torque offset");
  const auto runs = lawrun::plan_runs(file, registry());
  ASSERT_TRUE(runs[0].request.input_bias.has_value());
  EXPECT_EQ(runs[0].request.input_bias->input, 1);  // pvtol's inputs are u1, u2
  EXPECT_EQ(runs[0].request.input_bias->value, 0.5);
}

TEST(LawrunInputBias, BadValuesAreErrorsAtTheirLineNamingTheKey) {
  const std::string key = "input_bias = ";
  expect_error(flat_text("input_bias = { input = \"u3\", value = 0.5, description = \"d\" }\n"), key,
               "key 'scenario[0].input_bias.input': plant 'pvtol' of law 'pvtol.flat_bs' has no input 'u3' (it has: u1, u2)");
  expect_error(flat_text("input_bias = { input = \"u1\", value = 0.5, description = \"d\" }\n", "",
                         R"(["pvtol.flat_bs", "chain6.thesis_bs_derived"])"),
               key, "plant 'chain6' of law 'chain6.thesis_bs_derived' has no input 'u1' (it has: u2)");
  expect_error(flat_text("input_bias = { input = \"u2\", value = inf, description = \"d\" }\n"), key,
               "key 'scenario[0].input_bias.value': expected a finite number, got inf");
  expect_error(flat_text("input_bias = { input = \"u2\", value = \"big\", description = \"d\" }\n"), key,
               "key 'scenario[0].input_bias.value': expected a number");
  expect_error(flat_text("input_bias = { input = \"u2\", value = 0.5 }\n"), key,
               "key 'scenario[0].input_bias.description': missing (required)");
  expect_error(flat_text("input_bias = { input = \"u2\", value = 0.5, description = \"d\", offset = 1 }\n"), key,
               "key 'scenario[0].input_bias.offset': unknown key");
}

TEST(LawrunRobustness, ListsScenariosAndSweepPoints) {
  const ScenarioFile file = parse(flat_text("", "\n[robustness]\nscenarios = [\"flat\"]\npoints = [{ eps = 1.0, g = 9.81 }]\n"));
  ASSERT_TRUE(file.robustness.has_value());
  EXPECT_EQ(file.robustness->scenarios, std::vector<std::string>{"flat"});
  ASSERT_EQ(file.robustness->points.size(), 1u);
  EXPECT_EQ(file.robustness->points[0].label(), "eps1_g9.81");
  // Without points: every sweep point.
  EXPECT_EQ(parse(flat_text("", "\n[robustness]\nscenarios = [\"flat\"]\n")).robustness->points.size(), 2u);
}

TEST(LawrunRobustness, BadValuesAreErrorsAtTheirLineNamingTheKey) {
  expect_error(flat_text("", "\n[robustness]\nscenarios = [\"flot\"]\n"), "scenarios = [\"flot\"]",
               "key 'robustness.scenarios': no scenario is named 'flot'");
  expect_error(flat_text("", "\n[robustness]\nscenarios = [\"flat\", \"flat\"]\n"), "scenarios = [\"flat\", ",
               "key 'robustness.scenarios': scenario 'flat' is listed twice");
  expect_error(flat_text("", "\n[robustness]\nscenarios = []\n"), "scenarios = []",
               "key 'robustness.scenarios': expected at least one scenario");
  expect_error(flat_text("", "\n[robustness]\nscenarios = [\"flat\"]\npoints = [{ eps = 0.7, g = 9.81 }]\n"),
               "{ eps = 0.7", "key 'robustness.points[0]': eps = 0.7, g = 9.81 is not a point of the sweep");
  expect_error(flat_text("", "\n[robustness]\nscenarios = [\"flat\"]\nlaws = []\n"), "laws = []",
               "key 'robustness.laws': unknown key");
}

// A plant x' = u that records the input it receives, and a law that commands u = (1, -2).
struct Recorded {
  std::vector<double> received;
};

TEST(LawrunInputBias, TheWrapperAddsExactlyTheBiasToWhatThePlantReceives) {
  Recorded seen;
  const auto plant = [&seen](const double*, const double* u, double* x_dot) {
    seen.received.assign(u, u + 2);
    x_dot[0] = u[0];
    x_dot[1] = u[1];
  };
  const auto law = [](const double*, const double*, double* u, double*) {
    u[0] = 1.0;
    u[1] = -2.0;
  };
  lawsim::ClosedLoop loop(lawsim::LoopDims{2, 2, 0}, lawsim::BiasedPlant(plant, 2, 1, 0.5), law);
  const VectorXd z = VectorXd::Zero(2);
  VectorXd z_dot(2);
  loop(0.0, z, z_dot);
  EXPECT_EQ(seen.received, (std::vector<double>{1.0, -1.5}));
  EXPECT_EQ(z_dot, (VectorXd(2) << 1.0, -1.5).finished());
  VectorXd u(2);
  loop.observe_input(z, u);
  EXPECT_EQ(u, (VectorXd(2) << 1.0, -2.0).finished()) << "the recorded input is the law's command";

  // Sampled with a zero-order hold for 2 s: the plant integrates u + bias, the rows show u.
  lawsim::SimOptions opt;
  opt.method = lawsim::Method::kSampled;
  opt.sample_rate = 10.0;
  opt.t_end = 2.0;
  opt.output_dt = 0.5;
  std::vector<VectorXd> rows;
  const auto summary = lawsim::simulate(loop, opt, VectorXd::Zero(2), VectorXd(),
                                        [&](double, const auto&, const auto& row_u, const auto&) { rows.push_back(row_u); });
  EXPECT_NEAR(summary.final_state[0], 2.0, 1e-12);
  EXPECT_NEAR(summary.final_state[1], -3.0, 1e-12);
  ASSERT_FALSE(rows.empty());
  for (const auto& row : rows) EXPECT_EQ(row, (VectorXd(2) << 1.0, -2.0).finished());
}

TEST(LawrunInputBias, ABiasedRunOfAGeneratedLawDiffersFromTheNominalOne) {
  // The same flat law and start with and without 0.5 on u2: execute() must route the bias into
  // the plant (the trajectories part), while the recorded inputs stay finite commands.
  const auto nominal = lawrun::plan_runs(parse(flat_text("")), registry());
  const auto biased = lawrun::plan_runs(
      parse(flat_text("input_bias = { input = \"u2\", value = 0.5, description = \"d\" }\n")), registry());
  auto request = nominal[0].request;
  request.sim.t_end = 2.0;
  auto biased_request = biased[0].request;
  biased_request.sim.t_end = 2.0;
  const auto a = lawrun::execute(request, nullptr);
  const auto b = lawrun::execute(biased_request, nullptr);
  EXPECT_GT((a.summary.final_state - b.summary.final_state).norm(), 1e-3);
}

}  // namespace

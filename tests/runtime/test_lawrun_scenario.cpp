// lawrun's scenario files: what a valid file means (defaults, the sweep, optional laws, initial
// conditions carried over by the design maps), and that bad input is rejected with a message
// naming the file, the line and the key. The shipped examples/pvtol/scenarios.toml must parse.

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "lawrun/running/region.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"
#include "scenario_parsing.hpp"

namespace {

using lawrun_test::error_of;
using lawrun_test::parse;
using lawrun_test::registry;

using lawrun::ScenarioFile;

// A valid backstepping scenario, on the design model and on the aircraft: `top` goes before it,
// `scenario_keys` into its table.
std::string scenario_text(const std::string& scenario_keys = "", const std::string& top = "") {
  return top + lawrun_test::kPlantsToml + R"(
[[scenario]]
name = "bs"
title = "backstepping"
figures = "4.16-4.17"
design = "3.3"
ic_coordinates = "chain6"
ic = [0.0, 0.0, 0.18, 0.0, 0.0, 0.0]
laws = ["chain6.thesis_bs_derived", "pvtol.thesis_bs_derived"]
)" + scenario_keys;
}

TEST(LawrunScenario, AValidFileGetsTheDocumentedDefaults) {
  const ScenarioFile file = parse(scenario_text());
  ASSERT_EQ(file.scenarios.size(), 1u);
  const auto& s = file.scenarios[0];
  EXPECT_EQ(s.duration, 20.0);
  ASSERT_EQ(s.methods.size(), 1u);
  EXPECT_EQ(s.methods[0].label(), "dopri5");
  EXPECT_TRUE(s.plot_method == s.methods[0]);
  EXPECT_EQ(file.run.max_steps, 1'000'000);
  // No sweep: one run per law and method, at the generated defaults.
  ASSERT_EQ(file.sweep_points().size(), 1u);
  EXPECT_EQ(file.sweep_points()[0].label(), "nominal");
  EXPECT_EQ(lawrun::plan_runs(file, registry()).size(), 2u);
}

TEST(LawrunScenario, TheSweepIsTheProductOfItsAxesInFileOrder) {
  // g before eps in the file: toml++ sorts keys by name, lawrun keeps the file's order.
  const ScenarioFile file = parse(scenario_text(
      R"(methods = ["dopri5", "sampled:100"])", "[sweep]\ng = [1.0, 9.81]\neps = [0.1, 0.5, 1.0]\n"));
  const auto points = file.sweep_points();
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].label(), "g1_eps0.1");
  EXPECT_EQ(points[5].label(), "g9.81_eps1");
  EXPECT_EQ(points[5].text(), "g = 9.81, eps = 1");
  EXPECT_EQ(lawrun::plan_runs(file, registry()).size(), 6u * 2 * 2);
}

TEST(LawrunScenario, SweptValuesReachThePlantAndTheLawByName) {
  const ScenarioFile file = parse(scenario_text("", "[sweep]\neps = [0.5]\ng = [9.81]\n"));
  const auto runs = lawrun::plan_runs(file, registry());
  const auto& pvtol = runs[1];
  ASSERT_EQ(std::string(pvtol.law->name), "pvtol.thesis_bs_derived");
  // pvtol's parameters are m, J, g, eps; the law's are the plant's followed by its gains.
  EXPECT_EQ(pvtol.request.plant_params[2], 9.81);
  EXPECT_EQ(pvtol.request.plant_params[3], 0.5);
  EXPECT_EQ(pvtol.request.law_params[2], 9.81);
  EXPECT_EQ(pvtol.request.law_params[3], 0.5);
  EXPECT_EQ(pvtol.stem, "runs/bs/eps0.5_g9.81/pvtol.thesis_bs_derived__dopri5");
}

TEST(LawrunScenario, OnItsOwnPlantTheInitialConditionIsUsedAsGiven) {
  const auto runs = lawrun::plan_runs(parse(scenario_text("", "[sweep]\neps = [0.5]\n")), registry());
  ASSERT_EQ(std::string(runs[0].law->name), "chain6.thesis_bs_derived");
  EXPECT_EQ(runs[0].request.x0, (Eigen::VectorXd(6) << 0.0, 0.0, 0.18, 0.0, 0.0, 0.0).finished());
}

// On pvtol the caption's chain state is carried over by the generated design map, at the run's eps.
TEST(LawrunScenario, AnInitialRollIsShiftedByEpsOnTheAircraft) {
  const ScenarioFile file = parse(lawrun_test::kPlantsToml + std::string(R"(
[sweep]
eps = [0.5]
[[scenario]]
name = "s"
title = "t"
figures = "4.10"
design = "3.2"
ic_coordinates = "chain6"
ic = [1.0, 0.5, 0.0, 0.3, 0.2, 0.5]
laws = ["pvtol.thesis_fosmc_derived"]
)"));
  const auto runs = lawrun::plan_runs(file, registry());
  const auto& x0 = runs[0].request.x0;
  EXPECT_NEAR(x0[0], 1.0 + 0.5 * std::sin(0.2), 1e-14);                // x = x1 + eps sin(theta)
  EXPECT_NEAR(x0[1], 0.5 + 0.5 * 0.5 * std::cos(0.2), 1e-14);          // vx = x2 + eps omega cos(theta)
  EXPECT_NEAR(x0[2], 0.0 - 0.5 * (std::cos(0.2) - 1.0), 1e-14);        // y = x3 - eps (cos(theta) - 1)
  EXPECT_NEAR(x0[3], 0.3 + 0.5 * 0.5 * std::sin(0.2), 1e-14);          // vy = x4 + eps omega sin(theta)
  EXPECT_EQ(x0[4], 0.2);
  EXPECT_EQ(x0[5], 0.5);
}

TEST(LawrunScenario, AnAbsentOptionalLawIsSkippedAndNoted) {
  const ScenarioFile file = parse(scenario_text(R"(optional_laws = ["chain6.no_such_law", "chain6.bs"])"));
  const auto& s = file.scenarios[0];
  ASSERT_EQ(s.laws.size(), 3u);
  EXPECT_EQ(std::string(s.laws[2]->name), "chain6.bs");
  ASSERT_EQ(s.absent_laws.size(), 1u);
  EXPECT_EQ(s.absent_laws[0], "chain6.no_such_law");
}

TEST(LawrunScenario, AnUnknownKeyIsAnErrorAtItsLine) {
  EXPECT_EQ(error_of("[run]\nduration = 1.0\nbogus = 2\n" + scenario_text()), "test.toml:3:9: key 'run.bogus': unknown key");
  EXPECT_NE(error_of(scenario_text("colour = \"red\"\n")).find("key 'scenario[0].colour': unknown key"), std::string::npos);
}

TEST(LawrunScenario, AnUnknownLawIsAnErrorListingTheKnownOnes) {
  std::string text = scenario_text();
  text.replace(text.find("chain6.thesis_bs_derived"), 24, "chain6.thesis_bs_typo");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("test.toml:"), std::string::npos) << error;
  EXPECT_NE(error.find("key 'scenario[0].laws': unknown law 'chain6.thesis_bs_typo' (known: "), std::string::npos) << error;
  EXPECT_NE(error.find("chain6.thesis_bs_derived"), std::string::npos) << error;
}

TEST(LawrunScenario, AnInitialConditionOfTheWrongLengthIsAnError) {
  std::string text = scenario_text();
  text.replace(text.find("[0.0, 0.0, 0.18, 0.0, 0.0, 0.0]"), 31, "[0.0, 0.0, 0.18, 0.0, 0.0]");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("key 'scenario[0].ic': expected 6 values (the states of plant 'chain6': x1, x2, x3, x4, x5, x6), "
                       "got 5"),
            std::string::npos)
      << error;
}

TEST(LawrunScenario, NonFiniteNumbersAreErrors) {
  std::string text = scenario_text();
  text.replace(text.find("0.18"), 4, "nan");
  EXPECT_NE(error_of(text).find("key 'scenario[0].ic[2]': expected a finite number, got nan"), std::string::npos)
      << error_of(text);
  EXPECT_NE(error_of("[run]\nduration = inf\n" + scenario_text()).find("key 'run.duration': expected a finite number"),
            std::string::npos);
}

TEST(LawrunScenario, OtherInconsistenciesAreErrorsNamingTheirKey) {
  const auto expect_error = [](const std::string& text, const std::string& part) {
    const std::string error = error_of(text);
    EXPECT_NE(error.find(part), std::string::npos) << "error: '" << error << "', expected '" << part << "'";
  };
  expect_error("[run\n" + scenario_text(), "test.toml:1:");
  expect_error(scenario_text("", "[sweep]\nzeta = [1.0]\n"), "key 'sweep.zeta': no plant or law of the scenarios has a parameter 'zeta'");
  expect_error(scenario_text("methods = [\"rk45\"]\n"), "key 'scenario[0].methods': expected \"dopri5\" or \"sampled:HZ\"");
  expect_error(scenario_text("methods = [\"sampled:0\"]\n"), "scenario[0].methods");
  expect_error(scenario_text("plot_method = \"sampled:100\"\n"), "key 'scenario[0].plot_method': must be one of");
  expect_error(scenario_text("disturbance = { state = \"omega\", amplitude = 0.1, frequency = 1.0, description = \"d\" }\n"),
               "key 'scenario[0].disturbance.state': plant 'chain6' of law 'chain6.thesis_bs_derived' has no state 'omega'");
  expect_error(scenario_text("", "[sweep]\neps = [0.1]\n[plots]\npoints = [{ eps = 0.2 }]\n"),
               "key 'plots.points[0]': eps = 0.2 is not a point of the sweep");
  expect_error(scenario_text("duration = 2000.0\n"), "gives more than 100000 rows per run");
  expect_error(scenario_text() + scenario_text().substr(scenario_text().find("[[scenario]]")), "key 'scenario[1].name': scenario 'bs' is defined twice");
  std::string wrong_ic_plant = scenario_text();
  wrong_ic_plant.replace(wrong_ic_plant.find("ic_coordinates = \"chain6\""), 25, "ic_coordinates = \"quad\"");
  expect_error(wrong_ic_plant, "key 'scenario[0].ic_coordinates': unknown plant 'quad'");
}

TEST(LawrunScenario, TheShippedScenarioFileParsesAndPlans) {
  const ScenarioFile file = lawrun::parse_scenario_file(LAWRUN_SCENARIOS, registry());
  EXPECT_GE(file.scenarios.size(), 5u);
  // plan_runs also evaluates every design map at every initial condition (they must agree).
  EXPECT_FALSE(lawrun::plan_runs(file, registry()).empty());
  // Issue #5's robustness comparison and region of attraction are part of the default job.
  ASSERT_TRUE(file.robustness.has_value());
  EXPECT_FALSE(file.robustness->scenarios.empty());
  ASSERT_FALSE(file.regions.empty());
  EXPECT_FALSE(lawrun::plan_regions(file, registry()).empty());
}

// `spec`: the caller's loader gets the path resolved against the scenario file's folder, and the
// file's names resolve against what it loaded, a spec's plant shadowing the built-in one of its name
// (with the built-in laws on it and the design maps that touch it). Here the "spec" is a copy of the
// built-in pvtol and one of its laws, told apart by address.
TEST(LawrunScenario, ASpecsPlantsAndLawsShadowTheBuiltInOnesOfTheirNames) {
  namespace gen = lawgen_generated;
  static const gen::PlantInfo spec_pvtol = gen::k_pvtol_plant;
  static gen::LawInfo spec_law = gen::k_pvtol_flat_bs_law;
  spec_law.plant = &spec_pvtol;
  const lawrun::Registry spec{{&spec_pvtol}, {&spec_law}, {}};

  const lawrun::Registry both = lawrun::with_spec(registry(), spec);
  EXPECT_EQ(both.find_plant("pvtol"), &spec_pvtol);
  EXPECT_EQ(both.find_plant("chain6"), &gen::k_chain6_plant);
  EXPECT_EQ(both.find_law("pvtol.flat_bs"), &spec_law);
  EXPECT_EQ(both.find_law("pvtol.flat_smc"), nullptr) << "a built-in law on a shadowed plant";
  EXPECT_EQ(both.find_law("chain6.bs"), &gen::k_chain6_bs_law);
  EXPECT_TRUE(both.design_maps.empty()) << "every built-in design map has the built-in pvtol as its true plant";

  const std::string text = R"(spec = "plant/pvtol.toml"
[plants.pvtol]
horizontal = ["x", "vx"]
vertical = ["y", "vy"]
roll = ["theta", "omega"]

[[scenario]]
name = "mine"
title = "my pvtol"
ic_coordinates = "pvtol"
ic = [0.5, 0.0, -0.3, 0.0, 0.1, 0.0]
laws = ["pvtol.flat_bs"]
)";
  std::vector<std::string> asked;
  const lawrun::SpecLoader loader = [&](const std::string& path) {
    asked.push_back(path);
    return lawrun::LoadedSpec{spec, "entry/derivation.json", "loaded"};
  };
  const ScenarioFile file = lawrun::parse_scenario_text(text, "scenarios/test.toml", registry(), loader);
  EXPECT_EQ(asked, std::vector<std::string>{"scenarios/plant/pvtol.toml"});
  EXPECT_EQ(file.spec, "scenarios/plant/pvtol.toml");
  ASSERT_EQ(file.scenarios.size(), 1u);
  EXPECT_EQ(file.scenarios[0].ic_plant, &spec_pvtol);
  EXPECT_EQ(file.scenarios[0].laws, std::vector<const gen::LawInfo*>{&spec_law});
  EXPECT_EQ(file.registry.find_plant("pvtol"), &spec_pvtol);
  EXPECT_EQ(lawrun::plan_runs(file, file.registry).size(), 1u);

  std::string absolute = text;
  absolute.replace(absolute.find("plant/pvtol.toml"), 16, "/abs/pvtol.toml");
  lawrun::parse_scenario_text(absolute, "scenarios/test.toml", registry(), loader);
  EXPECT_EQ(asked.back(), "/abs/pvtol.toml");

  const lawrun::SpecLoader failing = [](const std::string&) -> lawrun::LoadedSpec {
    throw lawrun::InputError("the loader's problem");
  };
  const auto error = [&](const lawrun::SpecLoader& load) {
    try {
      lawrun::parse_scenario_text(text, "test.toml", registry(), load);
    } catch (const lawrun::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(failing), "test.toml:1:8: key 'spec': the loader's problem");
  EXPECT_EQ(error({}), "test.toml:1:8: key 'spec': this program cannot load specs (lawrun can)");
}

}  // namespace

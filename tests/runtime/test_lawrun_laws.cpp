// The behaviour of the real generated laws that lawrun's report states, from the thesis' initial
// conditions: what converges, diverges or fails, with the reason in each test's name. The
// assertions are verdicts (lawrun/running/metrics.hpp), not points of a trajectory, and hold at every
// point of the eps and g sweep where the law depends on them.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"

namespace {

using lawsim::RunClass;

const lawrun::Registry& registry() {
  static const lawrun::Registry r = lawrun_test::generated_registry();
  return r;
}

constexpr const char* kFig4_1 = "[0.5, 0.0, 0.3, 0.1, 0.0, 0.0]";   // ASMC, the aircraft's state
constexpr const char* kFig4_10 = "[1.0, 0.5, 0.0, 0.3, 0.0, 0.5]";  // FOSMC, the chain's state
constexpr const char* kFig4_16 = "[0.0, 0.0, 0.18, 0.0, 0.0, 0.0]"; // backstepping, the chain's state

struct Ran {
  lawrun::ScenarioFile file;
  std::vector<lawrun::PlannedRun> runs;
  std::vector<lawrun::RunOutcome> outcomes;
};

// Runs `law` for 30 s from `ic` (in the coordinates of plant `ic_plant`) by `method`; laws of
// pvtol at every point of the eps, g sweep, laws of chain6 (which has neither) once.
Ran run(const std::string& law, const std::string& ic_plant, const std::string& ic, const std::string& method,
        long max_steps = 1'000'000) {
  const bool on_pvtol = law.rfind("pvtol.", 0) == 0;
  const std::string text = lawrun_test::kPlantsToml + std::string("[run]\nduration = 30.0\n") +
                           "max_steps = " + std::to_string(max_steps) + "\n" +
                           (on_pvtol ? "[sweep]\neps = [0.1, 0.5, 1.0]\ng = [1.0, 9.81]\n" : "") + R"(
[[scenario]]
name = "s"
title = "t"
figures = "-"
design = "-"
ic_coordinates = ")" + ic_plant + "\"\nic = " + ic + "\nlaws = [\"" + law + "\"]\nmethods = [\"" + method + "\"]\n";
  Ran ran{lawrun::parse_scenario_text(text, "test.toml", registry()), {}, {}};
  ran.runs = lawrun::plan_runs(ran.file, registry());
  for (const auto& r : ran.runs) ran.outcomes.push_back(lawrun::execute(r.request, nullptr));
  return ran;
}

std::string describe(const Ran& ran, std::size_t i) {
  return ran.runs[i].stem + ": " + ran.outcomes[i].verdict.text;
}

TEST(LawrunLaws, DerivedBacksteppingSettlesOnTheChainBecauseItsClosedLoopIsHurwitz) {
  const Ran ran = run("chain6.thesis_bs_derived", "chain6", kFig4_16, "dopri5");
  ASSERT_EQ(ran.outcomes.size(), 1u);
  EXPECT_EQ(ran.outcomes[0].verdict.run_class, RunClass::kConverged) << describe(ran, 0);
  // Its slowest roots, -1 +- 0.445i, bring |x| below 1e-3 well inside the 30 s.
  EXPECT_LT(ran.outcomes[0].verdict.time.value_or(30.0), 20.0) << describe(ran, 0);
}

TEST(LawrunLaws, PrintedBacksteppingDivergesOnTheChainBecauseTwoRootsAreInTheRightHalfPlane) {
  // Roots 0.58 +- 1.99i: 0.18 e^(0.58 t) passes the divergence bound 1e4 before t = 30.
  const Ran ran = run("chain6.thesis_bs_printed", "chain6", kFig4_16, "dopri5");
  EXPECT_EQ(ran.outcomes[0].verdict.run_class, RunClass::kDiverged) << describe(ran, 0);
}

TEST(LawrunLaws, DerivedFosmcSettlesOnTheChainWhenSampledAt1kHz) {
  // The sliding surface (1 + d/dt)^5 x1 is reached in finite time; on it x1 decays with a
  // five-fold pole at -1, and the 1 kHz chattering leaves |x| below the 1e-3 threshold.
  const Ran ran = run("chain6.thesis_fosmc_derived", "chain6", kFig4_10, "sampled:1000");
  EXPECT_EQ(ran.outcomes[0].verdict.run_class, RunClass::kConverged) << describe(ran, 0);
}

TEST(LawrunLaws, Dopri5CannotIntegrateFosmcAcrossItsSlidingSurfaceBecauseSignSwitchesEveryStep) {
  const Ran ran = run("chain6.thesis_fosmc_derived", "chain6", kFig4_10, "dopri5", 200'000);
  const auto& o = ran.outcomes[0];
  EXPECT_EQ(o.verdict.run_class, RunClass::kStalled) << describe(ran, 0);
  EXPECT_LT(o.summary.final_time, 30.0);
}

TEST(LawrunLaws, BoundaryLayerFosmcIsContinuousSoDopri5SettlesItOnTheChain) {
  if (registry().find_law("chain6.fosmc_bl") == nullptr) GTEST_SKIP() << "chain6.fosmc_bl is not in this registry";
  const Ran ran = run("chain6.fosmc_bl", "chain6", kFig4_10, "dopri5");
  EXPECT_EQ(ran.outcomes[0].verdict.run_class, RunClass::kConverged) << describe(ran, 0);
}

TEST(LawrunLaws, FosmcDoesNotSettleTheAircraftBecauseTheReductionToAChainIsNotRealizable) {
  for (const char* law : {"pvtol.thesis_fosmc_derived", "pvtol.thesis_fosmc_printed"}) {
    const Ran ran = run(law, "chain6", kFig4_10, "sampled:1000");
    ASSERT_EQ(ran.outcomes.size(), 6u);
    for (std::size_t i = 0; i < ran.outcomes.size(); ++i) {
      EXPECT_NE(ran.outcomes[i].verdict.run_class, RunClass::kConverged) << describe(ran, i);
    }
  }
}

TEST(LawrunLaws, BacksteppingDoesNotSettleTheAircraftBecauseTheReductionToAChainIsNotRealizable) {
  const Ran derived = run("pvtol.thesis_bs_derived", "chain6", kFig4_16, "dopri5");
  for (std::size_t i = 0; i < derived.outcomes.size(); ++i) {
    EXPECT_NE(derived.outcomes[i].verdict.run_class, RunClass::kConverged) << describe(derived, i);
  }
  // The printed law's linearization on pvtol has the real root 3.13: it runs away. As theta spins
  // up its thrust grows past 1e6 and dopri5 crawls: at some sweep points the stall monitor finds
  // the pace collapsed (the state's norm holding over a window) before |x| passes 1e4.
  const Ran printed = run("pvtol.thesis_bs_printed", "chain6", kFig4_16, "dopri5");
  for (std::size_t i = 0; i < printed.outcomes.size(); ++i) {
    const auto c = printed.outcomes[i].verdict.run_class;
    EXPECT_TRUE(c == RunClass::kDiverged || c == RunClass::kStalled) << describe(printed, i);
    EXPECT_GT(printed.outcomes[i].summary.max_abs_state.maxCoeff(), 1e3) << describe(printed, i);
  }
}

TEST(LawrunLaws, AsmcLosesTheRollAngleBecauseItsZeroDynamicsEpsThetaDdotEqualsGSinThetaAreUnstable) {
  // The aircraft spins (theta reaches hundreds of radians): tumbling, never "bounded".
  for (const char* law : {"pvtol.thesis_asmc_derived", "pvtol.thesis_asmc_printed"}) {
    const Ran ran = run(law, "pvtol", kFig4_1, "sampled:1000");
    std::size_t tumbling = 0;
    for (std::size_t i = 0; i < ran.outcomes.size(); ++i) {
      const auto& o = ran.outcomes[i];
      EXPECT_TRUE(o.verdict.run_class == RunClass::kTumbling || o.verdict.run_class == RunClass::kDiverged)
          << describe(ran, i);
      EXPECT_TRUE(o.roll_left_band || o.verdict.run_class == RunClass::kDiverged) << describe(ran, i);
      if (o.verdict.run_class == RunClass::kTumbling) ++tumbling;
    }
    EXPECT_GT(tumbling, 0u) << law;
  }
}

}  // namespace

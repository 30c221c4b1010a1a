// The run classes (simulation/run_class.hpp): each class from a small synthetic trajectory fed
// through the SummaryTracker as simulate() feeds it, the thresholds at their edges, and the stall
// monitor on a discontinuous and on a stiff-ish smooth loop simulated by dopri5.

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "simulation/closed_loop.hpp"
#include "simulation/run_class.hpp"
#include "simulation/simulate.hpp"
#include "simulation/summary.hpp"

namespace {

using Eigen::VectorXd;
using lawsim::kPi;
using lawsim::RunClass;
using lawsim::Summary;
using lawsim::Termination;

constexpr double kEnd = 40.0;
constexpr double kTailStart = 30.0;  // the last quarter, as simulate() passes it

// A plant state (position, angle) along `angle(t)` and `position(t)`, shown to the tracker every
// 0.01 as step points; the angle is an angle state unless `angles` says otherwise.
Summary track(const std::function<double(double)>& position, const std::function<double(double)>& angle,
              const std::vector<int>& angles = {1}, Termination termination = Termination::kCompleted) {
  lawsim::SummaryTracker tracker(2, 1, 1e-3, 1e6, angles, kTailStart);
  const VectorXd none(0), u = VectorXd::Zero(1);
  for (int k = 0; k <= 4000; ++k) {
    const double t = 0.01 * k;
    tracker.observe(t, (VectorXd(2) << position(t), angle(t)).finished(), none, u);
  }
  return tracker.finish(termination);
}

double decay(double t) { return std::exp(-t); }

TEST(RunClass, ADecayToRestConverged) {
  const auto v = lawsim::classify(track(decay, [](double t) { return 0.5 * std::exp(-t); }));
  EXPECT_EQ(v.run_class, RunClass::kConverged) << v.text;
  EXPECT_NEAR(*v.time, std::log(1.118034 / 1e-3), 0.02);  // |x| = sqrt(1.25) e^-t
}

TEST(RunClass, ComingToRestAtTwoPiConvergedAfterAFullRoll) {
  const auto s = track(decay, [](double t) { return 2.0 * kPi * (1.0 - std::exp(-t)); });
  const auto v = lawsim::classify(s);
  EXPECT_EQ(v.run_class, RunClass::kConvergedAfterRoll) << v.text;
  EXPECT_FALSE(s.settled);  // |x| is 2 pi at the end
  EXPECT_NE(v.text.find("1 x 2 pi"), std::string::npos) << v.text;
  // Two rolls the other way: at -4 pi.
  const auto twice = lawsim::classify(track(decay, [](double t) { return -4.0 * kPi * (1.0 - std::exp(-t)); }));
  EXPECT_EQ(twice.run_class, RunClass::kConvergedAfterRoll) << twice.text;
  EXPECT_NE(twice.text.find("-2 x 2 pi"), std::string::npos) << twice.text;
}

TEST(RunClass, AtRestAtTwoPiIsNoRollWithoutAnAngleState) {
  // The same trajectory when the registry does not call the state an angle: a displacement.
  const auto v = lawsim::classify(track(decay, [](double t) { return 2.0 * kPi * (1.0 - std::exp(-t)); }, {}));
  EXPECT_EQ(v.run_class, RunClass::kBounded) << v.text;
}

TEST(RunClass, SpinningIsTumbling) {
  // Three radians per second: many turns in the last quarter, far from "bounded".
  const auto v = lawsim::classify(track(decay, [](double t) { return 3.0 * t; }));
  EXPECT_EQ(v.run_class, RunClass::kTumbling) << v.text;
}

TEST(RunClass, KeepingOnRotatingSlowlyIsTumblingByTheFullTurn) {
  // A turn in just under the last part, sampled where the wrapped angle stays inside the band:
  // only the range of the angle over the last part shows it.
  lawsim::SummaryTracker tracker(2, 1, 1e-3, 1e6, {1}, kTailStart);
  const VectorXd none(0), u = VectorXd::Zero(1);
  for (const double t : {0.0, 10.0, 30.0, 40.0}) {
    const double angle = t < kTailStart ? 0.0 : (t - kTailStart) / 10.0 * lawsim::kFullTurn;  // 0, then 2 pi
    tracker.observe(t, (VectorXd(2) << 1.0, angle).finished(), none, u);
  }
  const Summary s = tracker.finish(Termination::kCompleted);
  ASSERT_LT(s.attitudes[0].tail_max_abs_wrapped, 1.5);
  EXPECT_EQ(lawsim::classify(s).run_class, RunClass::kTumbling);
}

// Numbers, not the constants, on either side of pi/2 = 1.5708, so that a wrong band fails.
TEST(RunClass, StayingOnItsSideOrUpsideDownIsTumbling) {
  for (const double rest : {1.59, kPi, -2.5, 2.0 * kPi + 2.0}) {
    const auto v = lawsim::classify(track([](double t) { return std::sin(t); }, [&](double t) { return rest * (1.0 - std::exp(-t)); }));
    EXPECT_EQ(v.run_class, RunClass::kTumbling) << rest << ": " << v.text;
  }
}

TEST(RunClass, UprightButNotAtRestIsBoundedWithoutConverging) {
  // Just inside the band, and a tumble early in the run that it recovered from.
  for (const double amplitude : {1.55, 0.3}) {
    const auto v = lawsim::classify(track([](double t) { return std::sin(t); },
                                          [&](double t) { return t < 5.0 ? 3.0 * t : amplitude * std::sin(t); }));
    EXPECT_EQ(v.run_class, RunClass::kBounded) << amplitude << ": " << v.text;
  }
}

TEST(RunClass, DivergedAndStalledTerminationsDecideFirst) {
  auto diverged = track(decay, [](double t) { return 3.0 * t; }, {1}, Termination::kDiverged);
  EXPECT_EQ(lawsim::classify(diverged).run_class, RunClass::kDiverged);
  for (const auto termination : {Termination::kStalled, Termination::kStepLimit, Termination::kStepSizeTooSmall}) {
    const auto v = lawsim::classify(track(decay, [](double t) { return 3.0 * t; }, {1}, termination));
    EXPECT_EQ(v.run_class, RunClass::kStalled) << v.text;
    EXPECT_EQ(v.time, kEnd);
    EXPECT_EQ(v.text.rfind("integrator stalled at t = 40", 0), 0u) << v.text;
  }
}

TEST(RunClass, NamesAndLabelsAreDistinct) {
  for (const auto a : lawsim::kRunClasses) {
    for (const auto b : lawsim::kRunClasses) {
      if (a == b) continue;
      EXPECT_STRNE(lawsim::to_string(a), lawsim::to_string(b));
      EXPECT_STRNE(lawsim::label(a), lawsim::label(b));
    }
  }
  EXPECT_STREQ(lawsim::label(RunClass::kStalled), "integrator stalled");
  EXPECT_STREQ(lawsim::label(RunClass::kConvergedAfterRoll), "converged after a full roll");
}

TEST(RunClass, TheThresholdSentenceCarriesTheConstants) {
  const std::string sentence = lawsim::thresholds_sentence(1e-3, 1e4);
  for (const char* part :
       {"0.001", "10000", "25 %", "1.571", "6.283", "1000 consecutive attempts", "1e-05", "0.01", "2-fold"}) {
    EXPECT_NE(sentence.find(part), std::string::npos) << part << " in " << sentence;
  }
}

TEST(RunClass, SimulateJudgesTumblingOverTheLastQuarterOfTheRun) {
  // theta = 15 exp(-t^2 / 25) beside a clock: 2.4 turns at the start, upright (below 0.3) from
  // t = 10 on; over 40 the last quarter is upright, so the run is bounded (the clock keeps |x|
  // from settling), not tumbling.
  // `+[]` makes a function pointer: the tests share one instantiation of the templates.
  const auto plant = +[](const double* x, const double*, double* x_dot) {
    x_dot[0] = -2.0 * x[1] / 25.0 * x[0];
    x_dot[1] = 1.0;
  };
  const auto law = +[](const double*, const double*, double*, double*) {};
  lawsim::ClosedLoop loop(lawsim::LoopDims{2, 0, 0}, plant, law);
  lawsim::SimOptions opt;
  opt.t_end = kEnd;
  opt.angle_states = {0};
  const Summary s = lawsim::simulate(loop, opt, (VectorXd(2) << 15.0, 0.0).finished(), VectorXd());
  EXPECT_EQ(lawsim::classify(s).run_class, RunClass::kBounded) << lawsim::classify(s).text;
  EXPECT_NEAR(s.attitudes.at(0).max_abs, 15.0, 1e-9);
  // Over 8 the last quarter starts at 6, where theta = 3.55 (upside down): tumbling.
  opt.t_end = 8.0;
  lawsim::ClosedLoop short_loop(lawsim::LoopDims{2, 0, 0}, plant, law);
  const Summary early = lawsim::simulate(short_loop, opt, (VectorXd(2) << 15.0, 0.0).finished(), VectorXd());
  EXPECT_EQ(lawsim::classify(early).run_class, RunClass::kTumbling) << lawsim::classify(early).text;
}

// --- the stall monitor ---------------------------------------------------------------------------

// Feeds `monitor` windows of kStallWindow attempts at the given paces, the state's norm growing
// by `growth` per window; returns the window that tripped it (1-based), or 0.
int trips_at(lawsim::StallMonitor& monitor, const std::vector<double>& paces, double growth = 1.0) {
  double t = 0.0, norm = 1.0;
  long attempts = 0;
  for (std::size_t w = 0; w < paces.size(); ++w) {
    for (long k = 0; k < lawsim::kStallWindow; ++k) {
      t += paces[w];
      norm *= std::pow(growth, 1.0 / lawsim::kStallWindow);
      if (monitor.stalled(t, ++attempts, norm)) return static_cast<int>(w) + 1;
    }
  }
  return 0;
}

// Paces in units of the time scale 10, as numbers, so that a wrong constant fails.
TEST(StallMonitor, ACollapseOfTheEstablishedPaceBelowTheBoundIsAStall) {
  lawsim::StallMonitor monitor(10.0, 0.0);
  EXPECT_EQ(trips_at(monitor, {2e-3, 2e-3, 1.5e-5, 1.5e-5}), 3);  // 133-fold, below 1e-4
}

TEST(StallMonitor, ACollapseWhileTheStateRunsAwayIsNoStall) {
  lawsim::StallMonitor growing(10.0, 0.0), held(10.0, 0.0);
  EXPECT_EQ(trips_at(growing, {2e-3, 2e-3, 1.5e-5, 1.5e-5}, 2.1), 0);  // escaping: a divergence
  EXPECT_EQ(trips_at(held, {2e-3, 2e-3, 1.5e-5, 1.5e-5}, 1.9), 3);
}

TEST(StallMonitor, AGradualSlowdownIsNoStall) {
  // A smooth run spinning up: 5-fold per window, down to 20-fold below its best, under 1e-4.
  lawsim::StallMonitor monitor(10.0, 0.0);
  EXPECT_EQ(trips_at(monitor, {2e-3, 4e-4, 1e-4, 9e-5, 9e-5}), 0);
}

TEST(StallMonitor, ACollapseAboveTheBoundIsNoStall) {
  lawsim::StallMonitor monitor(10.0, 0.0);
  EXPECT_EQ(trips_at(monitor, {1.0, 1.1e-4, 1.1e-4}), 0);  // 9000-fold, but 1.1e-5 of the scale
}

TEST(StallMonitor, WithoutAnEarlierPaceThereIsNoCollapse) {
  lawsim::StallMonitor monitor(10.0, 0.0);
  EXPECT_EQ(trips_at(monitor, {1e-9, 1e-9, 1e-9}), 0);
}

void integrator_plant(const double* /*x*/, const double* u, double* x_dot) { x_dot[0] = u[0]; }

TEST(StallDetection, DopriOnASignSwitchingLawStallsWithinTheBound) {
  // x' = -sign(x): at x = 0 from t = 1 on, the right-hand side jumps at every step.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = x[0] > 0.0 ? -1.0 : 1.0; };
  lawsim::ClosedLoop loop(lawsim::LoopDims{1, 1, 0}, integrator_plant, law);
  lawsim::SimOptions opt;
  opt.t_end = 20.0;
  opt.max_steps = 200'000;  // without the monitor the run ends here instead, far later
  const Summary s = lawsim::simulate(loop, opt, VectorXd::Constant(1, 1.0), VectorXd());
  const auto v = lawsim::classify(s);
  EXPECT_EQ(s.termination, Termination::kStalled);
  EXPECT_EQ(v.run_class, RunClass::kStalled) << v.text;
  EXPECT_NEAR(s.final_time, 1.0, 0.01);  // it stalls where the sliding starts
  // Within two windows of the onset (the smooth part before it takes a few steps only).
  EXPECT_LE(s.rhs_evals, 6 * 3 * 1000);
}

TEST(StallDetection, AStiffishSmoothRunIsNotStalled) {
  // A fast mode of -2000 beside a 50 rad/s oscillation and a slow mode, over 20: dopri5 runs at
  // its stability limit (h ~ 1.6e-3, some ten thousand steps), within a factor of ten of the
  // stall bound of 2e-4, and must complete.
  const auto plant = +[](const double* x, const double*, double* x_dot) {
    x_dot[0] = -2000.0 * (x[0] - std::cos(x[3]));
    x_dot[1] = 50.0 * x[2];
    x_dot[2] = -50.0 * x[1];
    x_dot[3] = -0.1 * x[3];
  };
  const auto law = +[](const double*, const double*, double*, double*) {};
  lawsim::ClosedLoop loop(lawsim::LoopDims{4, 0, 0}, plant, law);
  lawsim::SimOptions opt;
  opt.t_end = 20.0;
  const Summary s = lawsim::simulate(loop, opt, (VectorXd(4) << 0.0, 1.0, 0.0, 1.0).finished(), VectorXd());
  EXPECT_EQ(s.termination, Termination::kCompleted) << lawsim::classify(s).text;
  const double mean_advance = opt.t_end / static_cast<double>(s.accepted_steps + s.rejected_steps);
  EXPECT_LT(mean_advance, 10.0 * lawsim::kStallStepFraction * opt.t_end);  // it is stiff-ish indeed
}

TEST(StallDetection, SampledRunsOfASignSwitchingLawDoNotStall) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = x[0] > 0.0 ? -1.0 : 1.0; };
  lawsim::ClosedLoop loop(lawsim::LoopDims{1, 1, 0}, integrator_plant, law);
  lawsim::SimOptions opt;
  opt.method = lawsim::Method::kSampled;
  opt.sample_rate = 1000.0;
  opt.t_end = 20.0;
  const Summary s = lawsim::simulate(loop, opt, VectorXd::Constant(1, 1.0), VectorXd());
  EXPECT_EQ(s.termination, Termination::kCompleted);
}

}  // namespace

// lawrun's metrics on synthetic trajectories whose answers follow from the definitions in
// lawrun/running/metrics.hpp (the verdicts are the runtime's: test_run_class.cpp).

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "lawrun/running/metrics.hpp"
#include "simulation/run_class.hpp"

namespace {

using Eigen::VectorXd;
using lawrun::RollWatch;
using lawrun::TotalVariation;

constexpr double kPi = 3.14159265358979323846;

VectorXd scalar(double value) { return VectorXd::Constant(1, value); }

// A roll angle as the state of a one-state plant.
VectorXd roll_state(double theta) { return VectorXd::Constant(1, theta); }

TEST(LawrunTotalVariation, OfOnePeriodOfASineIsFourAmplitudes) {
  TotalVariation tv(1);
  const int n = 10'000;
  for (int k = 0; k <= n; ++k) tv.add(scalar(std::sin(2.0 * kPi * k / n)));
  EXPECT_NEAR(tv.value()[0], 4.0, 1e-6);
  EXPECT_NEAR(lawrun::per_unit_time(tv.value(), 2.0 * kPi)[0], 4.0 / (2.0 * kPi), 1e-6);
}

TEST(LawrunTotalVariation, OfASignSwitchingEverySampleIsTwicePerSample) {
  // What sign(s) does once a sampled sliding mode chatters: 2 per sample, per input.
  TotalVariation tv(2);
  for (int k = 0; k < 101; ++k) {
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    tv.add((VectorXd(2) << sign, 3.0).finished());
  }
  EXPECT_DOUBLE_EQ(tv.value()[0], 200.0);
  EXPECT_DOUBLE_EQ(tv.value()[1], 0.0);
}

TEST(LawrunTotalVariation, SkipsNonFiniteSamples) {
  TotalVariation tv(1);
  for (const double u : {0.0, 1.0, std::numeric_limits<double>::quiet_NaN(), 3.0}) tv.add(scalar(u));
  EXPECT_DOUBLE_EQ(tv.value()[0], 1.0);  // the steps into and out of NaN count nothing
}

TEST(LawrunTotalVariation, PerUnitTimeOfAnEmptySpanIsZero) {
  EXPECT_EQ(lawrun::per_unit_time(VectorXd::Constant(2, 5.0), 0.0), VectorXd::Zero(2));
}

TEST(LawrunRollWatch, FindsTheFirstSampleOutsideTheBand) {
  RollWatch watch(0);
  for (int k = 0; k <= 100; ++k) watch.observe(0.01 * k, roll_state(2.0 * 0.01 * k));  // theta = 2 t
  // 2 t reaches pi/2 at t = pi/4 = 0.785..., first sampled at t = 0.79.
  ASSERT_TRUE(watch.exit_time().has_value());
  EXPECT_NEAR(*watch.exit_time(), 0.79, 1e-12);
  EXPECT_DOUBLE_EQ(watch.max_abs(), 2.0);
}

TEST(LawrunRollWatch, ANegativeRollLeavesTheBandToo) {
  RollWatch watch(0);
  watch.observe(0.0, roll_state(0.0));
  watch.observe(1.0, roll_state(-1.6));
  EXPECT_EQ(watch.exit_time(), 1.0);
}

TEST(LawrunRollWatch, AnOscillationInsideTheBandNeverLeavesIt) {
  RollWatch watch(0);
  for (int k = 0; k <= 1000; ++k) watch.observe(0.01 * k, roll_state(1.5 * std::sin(0.01 * k)));
  EXPECT_FALSE(watch.exit_time().has_value());
  EXPECT_NEAR(watch.max_abs(), 1.5, 1e-6);
  EXPECT_LT(watch.max_abs(), lawsim::kAttitudeBand);
}

TEST(LawrunRollWatch, IgnoresNonFiniteStates) {
  RollWatch watch(0);
  watch.observe(0.0, roll_state(0.5));
  watch.observe(1.0, roll_state(std::numeric_limits<double>::infinity()));
  EXPECT_DOUBLE_EQ(watch.max_abs(), 0.5);
  EXPECT_FALSE(watch.exit_time().has_value());
}

}  // namespace

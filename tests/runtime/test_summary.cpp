// SummaryTracker on hand-made point sequences whose answers follow from the definitions.

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "simulation/summary.hpp"

namespace {

using Eigen::VectorXd;
using lawsim::SummaryTracker;
using lawsim::Termination;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

// A tracker for one state and one input with the usual thresholds.
SummaryTracker tracker() { return SummaryTracker(1, 1, 1e-3, 1e6); }

bool observe(SummaryTracker& t, double time, double x, double u = 0.0) {
  return t.observe(time, vec({x}), VectorXd(), vec({u}));
}

TEST(SummaryTracker, SettlingTimeIsTheLastEntryIntoTheBand) {
  SummaryTracker t = tracker();
  observe(t, 0.0, 1.0);
  observe(t, 1.0, 0.5e-3);  // enters: crossing at (1 - 1e-3) / (1 - 0.5e-3) of the step
  observe(t, 2.0, -2e-3);   // leaves again
  observe(t, 3.0, 0.0);     // enters: crossing halfway, at 2.5
  observe(t, 4.0, 0.9e-3);  // stays inside
  const auto s = t.finish(Termination::kCompleted);
  EXPECT_TRUE(s.settled);
  ASSERT_TRUE(s.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*s.settling_time, 2.5);
  EXPECT_EQ(s.final_time, 4.0);
  EXPECT_EQ(s.final_state_norm, 0.9e-3);
}

TEST(SummaryTracker, InterpolatesTheCrossingLinearly) {
  SummaryTracker t = tracker();
  observe(t, 0.0, 1.0);
  observe(t, 1.0, 0.5e-3);
  const auto s = t.finish(Termination::kCompleted);
  ASSERT_TRUE(s.settling_time.has_value());
  EXPECT_DOUBLE_EQ(*s.settling_time, (1.0 - 1e-3) / (1.0 - 0.5e-3));
}

TEST(SummaryTracker, AStartInsideTheBandSettlesAtTheStart) {
  SummaryTracker t = tracker();
  observe(t, 0.25, 1e-4);
  observe(t, 1.0, 1e-5);
  const auto s = t.finish(Termination::kCompleted);
  EXPECT_TRUE(s.settled);
  EXPECT_EQ(s.settling_time, 0.25);
}

TEST(SummaryTracker, EndingOutsideTheBandIsNotSettled) {
  SummaryTracker t = tracker();
  observe(t, 0.0, 1e-4);
  observe(t, 1.0, 1e-3);  // the band is |x| < threshold, strictly
  const auto s = t.finish(Termination::kCompleted);
  EXPECT_FALSE(s.settled);
  EXPECT_FALSE(s.settling_time.has_value());
}

TEST(SummaryTracker, UsesTheEuclideanNormOfTheWholePlantState) {
  SummaryTracker t(2, 0, 1e-3, 1e6);
  EXPECT_TRUE(t.observe(0.0, vec({3e-4, 4e-4}), VectorXd(), VectorXd()));  // |x| = 5e-4
  EXPECT_FALSE(t.observe(1.0, vec({6e5, 8e5 + 1.0}), VectorXd(), VectorXd()));  // |x| just over 1e6
  const auto s = t.finish(Termination::kDiverged);
  EXPECT_EQ(s.divergence_time, 1.0);
  EXPECT_FALSE(s.settled);
}

TEST(SummaryTracker, FlagsTheFirstDivergentPoint) {
  SummaryTracker t = tracker();
  EXPECT_TRUE(observe(t, 0.0, 1.0));
  EXPECT_TRUE(observe(t, 1.0, 1e6));  // at the bound is not past it
  EXPECT_FALSE(observe(t, 2.0, 1e6 * (1 + 1e-15)));
  EXPECT_FALSE(observe(t, 3.0, 2e6));
  const auto s = t.finish(Termination::kDiverged);
  EXPECT_TRUE(s.diverged());
  EXPECT_EQ(s.divergence_time, 2.0);
}

TEST(SummaryTracker, NonFiniteStateInputOrControllerStateIsDivergent) {
  {
    SummaryTracker t = tracker();
    EXPECT_FALSE(observe(t, 0.5, kNaN));
  }
  {
    SummaryTracker t = tracker();
    EXPECT_FALSE(observe(t, 0.5, 1e-6, std::numeric_limits<double>::infinity()));
    const auto s = t.finish(Termination::kDiverged);
    EXPECT_FALSE(s.settled);  // |x| is small, but the run diverged
    EXPECT_EQ(s.divergence_time, 0.5);
  }
  {
    SummaryTracker t = tracker();
    EXPECT_FALSE(t.observe(0.5, vec({0.0}), vec({kNaN}), vec({0.0})));
  }
}

TEST(SummaryTracker, NoDivergenceTimeUnlessTheRunDiverged) {
  SummaryTracker t = tracker();
  observe(t, 0.0, 1.0);
  const auto s = t.finish(Termination::kStepLimit);
  EXPECT_EQ(s.termination, Termination::kStepLimit);
  EXPECT_FALSE(s.divergence_time.has_value());
  EXPECT_FALSE(s.diverged());
}

TEST(SummaryTracker, TracksExtremesPerComponentIgnoringNaN) {
  SummaryTracker t(2, 2, 1e-3, 1e6);
  t.observe(0.0, vec({-3.0, 1.0}), VectorXd(), vec({0.5, -7.0}));
  t.observe(1.0, vec({2.0, -4.0}), VectorXd(), vec({-1.5, 2.0}));
  t.observe(2.0, vec({kNaN, 0.0}), VectorXd(), vec({kNaN, 0.0}));
  const auto s = t.finish(Termination::kDiverged);
  EXPECT_EQ(s.max_abs_state, vec({3.0, 4.0}));
  EXPECT_EQ(s.peak_abs_input, vec({1.5, 7.0}));
}

}  // namespace

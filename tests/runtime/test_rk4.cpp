// Rk4: fourth-order convergence, exactness where the theory says so, landing on stop times, and
// the Hermite continuous extension.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "integrators/rk4.hpp"

namespace {

using lawsim::Rk4;
using lawsim::StepStatus;
using Eigen::VectorXd;

// y' = y cos t, y(0) = 1: y = exp(sin t). Smooth and non-autonomous.
void exp_sin_rhs(double t, const VectorXd& y, VectorXd& dy) { dy[0] = y[0] * std::cos(t); }
double exp_sin(double t) { return std::exp(std::sin(t)); }

double error_at_end(double h, double t_end) {
  Rk4<> rk(h);
  rk.start(exp_sin_rhs, 0.0, VectorXd::Constant(1, 1.0));
  while (rk.t() < t_end) rk.step(exp_sin_rhs, t_end);
  return std::abs(rk.y()[0] - exp_sin(t_end));
}

TEST(Rk4, GlobalErrorDropsSixteenfoldWhenStepHalves) {
  const double e1 = error_at_end(0.1, 3.0);
  const double e2 = error_at_end(0.05, 3.0);
  const double e3 = error_at_end(0.025, 3.0);
  EXPECT_GT(e3, 1e-13);  // still well above roundoff, so the ratios measure truncation error
  EXPECT_GE(e1 / e2, 14.0);
  EXPECT_LE(e1 / e2, 18.0);
  EXPECT_GE(e2 / e3, 14.0);
  EXPECT_LE(e2 / e3, 18.0);
}

TEST(Rk4, IsExactForCubicQuadrature) {
  // With f independent of y, RK4 is Simpson's rule, which integrates cubics exactly.
  const auto f = [](double t, const VectorXd&, VectorXd& dy) { dy[0] = 4.0 * t * t * t - 3.0 * t * t + 1.0; };
  Rk4<> rk(0.25);
  rk.start(f, 0.0, VectorXd::Zero(1));
  while (rk.t() < 2.0) rk.step(f, 2.0);
  const double exact = 16.0 - 8.0 + 2.0;  // t^4 - t^3 + t at 2
  EXPECT_NEAR(rk.y()[0], exact, 1e-14 * exact);
}

TEST(Rk4, StepsOnTheGridAndLandsOnStopTimes) {
  const auto f = [](double, const VectorXd& y, VectorXd& dy) { dy = -y; };
  Rk4<> rk(0.1);
  rk.start(f, 0.0, VectorXd::Ones(2));
  std::vector<double> times;
  while (rk.t() < 0.35) {
    EXPECT_EQ(rk.step(f, 0.35), StepStatus::kAccepted);
    times.push_back(rk.t());
  }
  ASSERT_EQ(times.size(), 4u);
  EXPECT_EQ(times[0], 0.1);
  EXPECT_EQ(times[1], 0.2);
  EXPECT_EQ(times[2], 3 * 0.1);
  EXPECT_EQ(times[3], 0.35);  // exactly, not 0.35 +- roundoff
  // After an off-grid stop the grid resumes.
  rk.step(f, 1.0);
  EXPECT_EQ(rk.t(), 4 * 0.1);
  EXPECT_EQ(rk.stats().accepted_steps, 5);
  EXPECT_EQ(rk.stats().rejected_steps, 0);
  EXPECT_EQ(rk.stats().rhs_evals, 1 + 4 * 5);  // f at the start is reused by the first step
}

TEST(Rk4, StopWithinRoundoffOfAGridPointLeavesNoSliverStep) {
  const auto f = [](double, const VectorXd& y, VectorXd& dy) { dy = -y; };
  Rk4<> rk(0.1);
  rk.start(f, 0.0, VectorXd::Ones(1));
  // 0.3 is below the grid point 3 * 0.1 = 0.30000000000000004 by one ulp.
  while (rk.t() < 0.3) rk.step(f, 0.3);
  EXPECT_EQ(rk.t(), 0.3);
  EXPECT_EQ(rk.stats().accepted_steps, 3);
  rk.step(f, 1.0);
  EXPECT_EQ(rk.t(), 4 * 0.1);  // a full step, not one of 4e-17
}

double worst_interpolation_error(double h) {
  Rk4<> rk(h);
  rk.start(exp_sin_rhs, 0.0, VectorXd::Constant(1, 1.0));
  VectorXd y(1);
  double worst = 0.0;
  while (rk.t() < 3.0) {
    rk.step(exp_sin_rhs, 3.0);
    for (const double frac : {0.25, 0.5, 0.75}) {
      const double s = rk.t_prev() + frac * (rk.t() - rk.t_prev());
      rk.interpolate(s, y);
      worst = std::max(worst, std::abs(y[0] - exp_sin(s)));
    }
  }
  return worst;
}

TEST(Rk4, HermiteExtensionIsFourthOrderAndExactAtStepEnds) {
  const double e1 = worst_interpolation_error(0.1);
  const double e2 = worst_interpolation_error(0.05);
  EXPECT_GE(e1 / e2, 14.0);
  EXPECT_LE(e1 / e2, 18.0);

  Rk4<> rk(0.1);
  rk.start(exp_sin_rhs, 0.0, VectorXd::Constant(1, 1.0));
  rk.step(exp_sin_rhs, 1.0);
  const double y_prev = 1.0;
  VectorXd y(1);
  rk.interpolate(rk.t_prev(), y);
  EXPECT_EQ(y[0], y_prev);
  rk.interpolate(rk.t(), y);
  EXPECT_EQ(y[0], rk.y()[0]);
}

}  // namespace

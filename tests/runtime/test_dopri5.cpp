// Dopri5: meets its tolerance on problems with known solutions, error shrinks with tolerance,
// steps adapt to the solution, exact landing on stop times, dense output, FSAL bookkeeping and
// failure on non-smooth or non-finite right-hand sides.

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "integrators/dopri5.hpp"

namespace {

using lawsim::Dopri5;
using lawsim::Dopri5Options;
using lawsim::StepStatus;
using Eigen::VectorXd;

// y' = -y + sin t, y(0) = 1: y = 1.5 e^-t + (sin t - cos t) / 2.
void forced_decay_rhs(double t, const VectorXd& y, VectorXd& dy) { dy[0] = -y[0] + std::sin(t); }
double forced_decay(double t) { return 1.5 * std::exp(-t) + 0.5 * (std::sin(t) - std::cos(t)); }

struct Outcome {
  double max_error = 0.0;   // over the step ends, in units of the tolerance atol + rtol max|y|
  double end_error = 0.0;   // unscaled, at t_end
  long accepted = 0;
  long rejected = 0;
  long evals = 0;
};

Outcome run_forced_decay(double rtol, double atol, double t_end = 10.0) {
  Dopri5<> solver(Dopri5Options{rtol, atol});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1));
  Outcome run;
  double max_abs_y = 1.0;  // |y(0)|
  double max_abs_error = 0.0;
  while (solver.t() < t_end) {
    EXPECT_EQ(solver.step(forced_decay_rhs, t_end), StepStatus::kAccepted);
    max_abs_y = std::max(max_abs_y, std::abs(solver.y()[0]));
    max_abs_error = std::max(max_abs_error, std::abs(solver.y()[0] - forced_decay(solver.t())));
  }
  run.max_error = max_abs_error / (atol + rtol * max_abs_y);
  EXPECT_EQ(solver.t(), t_end);
  run.end_error = std::abs(solver.y()[0] - forced_decay(t_end));
  run.accepted = solver.stats().accepted_steps;
  run.rejected = solver.stats().rejected_steps;
  run.evals = solver.stats().rhs_evals;
  return run;
}

TEST(Dopri5, MeetsItsToleranceAlongTheSolution) {
  // The problem is contractive, so local errors within tolerance keep the global error within
  // the tolerance at the solution's scale (y passes through 0, so not relative to |y(t)|).
  for (const double rtol : {1e-4, 1e-6, 1e-8, 1e-10}) {
    for (const double atol : {1e-3 * rtol, rtol}) {
      const Outcome run = run_forced_decay(rtol, atol);
      EXPECT_LE(run.max_error, 1.0) << "rtol " << rtol << " atol " << atol;
    }
  }
}

TEST(Dopri5, ErrorShrinksWithTheTolerance) {
  const Outcome loose = run_forced_decay(1e-5, 1e-8);
  const Outcome medium = run_forced_decay(1e-7, 1e-10);
  const Outcome tight = run_forced_decay(1e-9, 1e-12);
  // A hundredfold tighter tolerance buys at least a tenfold smaller error.
  EXPECT_LT(medium.end_error, loose.end_error / 10.0);
  EXPECT_LT(tight.end_error, medium.end_error / 10.0);
}

TEST(Dopri5, LooserToleranceTakesFewerSteps) {
  const Outcome loose = run_forced_decay(1e-4, 1e-7);
  const Outcome tight = run_forced_decay(1e-9, 1e-12);
  // Local error ~ h^5: 1e5 in tolerance is 1e5^(1/5) = 10 in step size.
  const double ratio = static_cast<double>(tight.accepted) / static_cast<double>(loose.accepted);
  EXPECT_GT(ratio, 5.0);
  EXPECT_LT(ratio, 20.0);
}

TEST(Dopri5, StepSizeFollowsTheSolutionsTimeScale) {
  // y' = -50 (y - cos t), y(0) = 0: a transient of time constant 0.02, then y ~ cos t.
  // `+[]` makes a function pointer: the tests share one instantiation of the templates.
  const auto f = +[](double t, const VectorXd& y, VectorXd& dy) { dy[0] = -50.0 * (y[0] - std::cos(t)); };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Zero(1));
  double smallest_early = std::numeric_limits<double>::infinity();
  double largest_late = 0.0;
  while (solver.t() < 0.8) {
    solver.step(f, 0.8);
    const double h = solver.t() - solver.t_prev();
    if (solver.t() < 0.05) smallest_early = std::min(smallest_early, h);
    if (solver.t_prev() > 0.4) largest_late = std::max(largest_late, h);
  }
  EXPECT_GT(largest_late, 10.0 * smallest_early);
}

TEST(Dopri5, CountsSixEvaluationsPerAttemptThanksToFsal) {
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1));
  EXPECT_EQ(solver.stats().rhs_evals, 2);  // f(t0, y0) and the starting-step probe
  while (solver.t() < 5.0) solver.step(forced_decay_rhs, 5.0);
  const auto& s = solver.stats();
  EXPECT_EQ(s.rhs_evals, 2 + 6 * (s.accepted_steps + s.rejected_steps));

  // With a given first step there is no probe.
  Dopri5<> given(Dopri5Options{1e-8, 1e-10});
  given.start(forced_decay_rhs, 0.0, VectorXd::Ones(1), 0.01);
  EXPECT_EQ(given.stats().rhs_evals, 1);
}

TEST(Dopri5, RejectsATooLargeStepAndRecovers) {
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1), 5.0);
  solver.step(forced_decay_rhs, 10.0);
  EXPECT_GE(solver.stats().rejected_steps, 1);
  EXPECT_LT(solver.t(), 1.0);
  // Right after a rejection the step may not grow.
  EXPECT_LE(solver.proposed_step(), solver.t() - solver.t_prev());
  while (solver.t() < 10.0) solver.step(forced_decay_rhs, 10.0);
  EXPECT_LE(std::abs(solver.y()[0] - forced_decay(10.0)), 1e-10 + 1e-8 * std::abs(forced_decay(10.0)));
}

TEST(Dopri5, LandsExactlyOnStopTimes) {
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1));
  for (int k = 1; k <= 30; ++k) {
    const double stop = 0.37 * k;
    while (solver.t() < stop) solver.step(forced_decay_rhs, stop);
    ASSERT_EQ(solver.t(), stop);
    EXPECT_LE(std::abs(solver.y()[0] - forced_decay(stop)), 1e-10 + 1e-8 * 1.0);  // max |y| = |y(0)| = 1
  }
}

TEST(Dopri5, AStepCutShortByAStopKeepsTheProposedStepSize) {
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1));
  for (int i = 0; i < 5; ++i) solver.step(forced_decay_rhs, 10.0);
  const double proposal = solver.proposed_step();
  const double stop = solver.t() + 1e-3 * proposal;
  solver.step(forced_decay_rhs, stop);
  ASSERT_EQ(solver.t(), stop);
  // The controller would allow at most max_factor times the tiny step; the proposal must instead
  // be back where it was, so that frequent stops do not throttle the integration.
  EXPECT_GE(solver.proposed_step(), proposal);
}

// The largest dense-output error inside one step of size h from the exact y(1).
double dense_error_of_one_step(double h) {
  Dopri5<> solver(Dopri5Options{1.0, 1.0});  // loose enough to accept the step as given
  solver.start(forced_decay_rhs, 1.0, VectorXd::Constant(1, forced_decay(1.0)), h);
  EXPECT_EQ(solver.step(forced_decay_rhs, 1.0 + h), StepStatus::kAccepted);
  EXPECT_EQ(solver.stats().rejected_steps, 0);
  VectorXd y(1);
  double worst = 0.0;
  for (int i = 1; i < 10; ++i) {
    const double s = 1.0 + 0.1 * i * h;
    solver.interpolate(s, y);
    worst = std::max(worst, std::abs(y[0] - forced_decay(s)));
  }
  return worst;
}

TEST(Dopri5, DenseOutputIsOfFourthOrder) {
  // A fourth-order interpolant is off by O(h^5) within a step: halving h divides that by 32.
  const double e1 = dense_error_of_one_step(0.05);
  const double e2 = dense_error_of_one_step(0.025);
  EXPECT_GT(e2, 1e-14);  // above roundoff
  EXPECT_GE(e1 / e2, 28.0);
  EXPECT_LE(e1 / e2, 36.0);
}

TEST(Dopri5, DenseOutputIsExactAtTheStepEnds) {
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(forced_decay_rhs, 0.0, VectorXd::Ones(1));
  VectorXd y(1);
  while (solver.t() < 10.0) {
    const VectorXd y_prev = solver.y();
    solver.step(forced_decay_rhs, 10.0);
    solver.interpolate(solver.t_prev(), y);
    EXPECT_EQ(y[0], y_prev[0]);
    solver.interpolate(solver.t(), y);
    EXPECT_EQ(y[0], solver.y()[0]);
  }
}

TEST(Dopri5, ErrorIsProportionalToTheToleranceOnAnOscillator) {
  // y'' = -y, y(0) = 1, y'(0) = 0, over about three periods. Not contractive, so the global
  // error accumulates beyond the local tolerance, but it must scale with it: 1000 times tighter
  // gives 1000 times smaller, up to a factor 2 either way.
  const auto f = +[](double, const VectorXd& y, VectorXd& dy) {
    dy[0] = y[1];
    dy[1] = -y[0];
  };
  const auto error = [&](double tol) {
    Dopri5<> solver(Dopri5Options{tol, tol});
    solver.start(f, 0.0, Eigen::Vector2d(1.0, 0.0));
    while (solver.t() < 20.0) solver.step(f, 20.0);
    return (solver.y() - Eigen::Vector2d(std::cos(20.0), -std::sin(20.0))).norm();
  };
  const double ratio = error(1e-6) / error(1e-9);
  EXPECT_GE(ratio, 500.0);
  EXPECT_LE(ratio, 2000.0);
}

TEST(Dopri5, GivesUpAtASingularity) {
  // y' = 1 / (1 - t) has no solution past t = 1; the step size must collapse before it.
  const auto f = +[](double t, const VectorXd&, VectorXd& dy) { dy[0] = 1.0 / (1.0 - t); };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Zero(1));
  StepStatus status = StepStatus::kAccepted;
  for (int i = 0; i < 100000 && status == StepStatus::kAccepted; ++i) status = solver.step(f, 2.0);
  EXPECT_EQ(status, StepStatus::kStepSizeTooSmall);
  EXPECT_LT(solver.t(), 1.0);
  EXPECT_GT(solver.t(), 1.0 - 1e-6);
}

TEST(Dopri5, GivesUpWhereTheRightHandSideIsNotFinite) {
  const auto f = +[](double t, const VectorXd& y, VectorXd& dy) {
    dy[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : -y[0];
  };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Ones(1));
  StepStatus status = StepStatus::kAccepted;
  for (int i = 0; i < 100000 && status == StepStatus::kAccepted; ++i) status = solver.step(f, 1.0);
  ASSERT_EQ(status, StepStatus::kStepSizeTooSmall);
  const double t_failed = solver.t();
  const double y_failed = solver.y()[0];
  EXPECT_LE(t_failed, 0.5);
  EXPECT_GT(t_failed, 0.5 - 1e-6);
  EXPECT_NEAR(y_failed, std::exp(-t_failed), 1e-8);
  // A failed step changes nothing, so trying again fails the same way.
  EXPECT_EQ(solver.step(f, 1.0), StepStatus::kStepSizeTooSmall);
  EXPECT_EQ(solver.t(), t_failed);
  EXPECT_EQ(solver.y()[0], y_failed);
}

TEST(Dopri5, FailsCleanlyWhenTheStartIsNotFinite) {
  const auto f = +[](double, const VectorXd&, VectorXd& dy) { dy[0] = std::numeric_limits<double>::infinity(); };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Ones(1));
  EXPECT_EQ(solver.step(f, 1.0), StepStatus::kStepSizeTooSmall);
  EXPECT_EQ(solver.t(), 0.0);
}

TEST(Dopri5, AFarStopTimeDoesNotForbidTheSmallStepsNearTheStart) {
  // y' = -1e8 y needs steps below the stability bound 3.3e-8, far below 16 eps t_stop = 3.6e-6:
  // the step floor must follow t and the step scale, not t_stop.
  const auto f = +[](double, const VectorXd& y, VectorXd& dy) { dy[0] = -1e8 * y[0]; };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Ones(1));
  for (int i = 0; i < 100; ++i) ASSERT_EQ(solver.step(f, 1e9), StepStatus::kAccepted) << "step " << i;
  EXPECT_GT(solver.t(), 0.0);
  EXPECT_NEAR(solver.y()[0], std::exp(-1e8 * solver.t()), 1e-7);
}

TEST(Dopri5, FailsCleanlyWhenTheStartingStepUnderflowsToZero) {
  // f / tolerance overflows, so the starting-step heuristic gives 0: a zero step must fail, not
  // be accepted without moving t.
  const auto f = +[](double, const VectorXd&, VectorXd& dy) { dy[0] = 1e300; };
  Dopri5<> solver(Dopri5Options{1e-8, 1e-10});
  solver.start(f, 0.0, VectorXd::Zero(1));
  EXPECT_EQ(solver.step(f, 1.0), StepStatus::kStepSizeTooSmall);
  EXPECT_EQ(solver.t(), 0.0);
}

TEST(Dopri5, WorksWithFixedSizeVectors) {
  using Vec2 = Eigen::Vector2d;
  const auto f = +[](double, const Vec2& y, Vec2& dy) { dy << y[1], -y[0]; };
  Dopri5<Vec2> solver(Dopri5Options{1e-10, 1e-10});
  solver.start(f, 0.0, Vec2(0.0, 1.0));
  while (solver.t() < 2.0) solver.step(f, 2.0);
  EXPECT_NEAR(solver.y()[0], std::sin(2.0), 1e-9);
  EXPECT_NEAR(solver.y()[1], std::cos(2.0), 1e-9);
}

}  // namespace

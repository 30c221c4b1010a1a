// simulate(): the three methods against closed-form and exact discrete-time answers, the
// sample-and-hold contract, controller-state integration, disturbances, early stops, output rows
// and the summary on cases with known answers.

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "simulation/closed_loop.hpp"
#include "simulation/input_limits.hpp"
#include "simulation/simulate.hpp"

namespace {

using Eigen::VectorXd;
using lawsim::ClosedLoop;
using lawsim::LoopDims;
using lawsim::Method;
using lawsim::SimOptions;
using lawsim::Summary;
using lawsim::Termination;

VectorXd vec(std::initializer_list<double> values) {
  VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

struct Row {
  double t;
  VectorXd x, u, c;
};

// Collects output rows.
struct Recorder {
  std::vector<Row> rows;
  void operator()(double t, const Eigen::Ref<const VectorXd>& x, const Eigen::Ref<const VectorXd>& u,
                  const Eigen::Ref<const VectorXd>& c) {
    rows.push_back({t, x, u, c});
  }
};

// Plants are functions and capture-free laws are function pointers (`+[]`), so most tests share
// one closed-loop type and the simulation templates are compiled for it once, not once per lambda.

// The scalar plant x' = u.
void integrator_plant(const double* /*x*/, const double* u, double* x_dot) { x_dot[0] = u[0]; }

// The double integrator p' = v, v' = u.
void double_integrator(const double* x, const double* u, double* x_dot) {
  x_dot[0] = x[1];
  x_dot[1] = u[0];
}

SimOptions options(Method method, double t_end) {
  SimOptions opt;
  opt.method = method;
  opt.t_end = t_end;
  return opt;
}

// --- sampled data -------------------------------------------------------------------------------

TEST(Sampled, MatchesTheExactDiscreteTimeSolutionOfAHeldLinearFeedback) {
  // p'' = u with u = -k1 p - k2 v held over T: x_{k+1} = Ad x_k + Bd u_k, Ad = [1 T; 0 1],
  // Bd = [T^2/2; T]. Within a period p is a quadratic in t, which Dopri5 and its dense output
  // reproduce up to roundoff.
  const double k1 = 4.0, k2 = 2.0, rate = 10.0, period = 1.0 / rate;
  const auto law = [&](const double* x, const double*, double* u, double*) { u[0] = -k1 * x[0] - k2 * x[1]; };
  ClosedLoop loop(LoopDims{2, 1, 0}, double_integrator, law);
  SimOptions opt = options(Method::kSampled, 2.0);
  opt.sample_rate = rate;
  opt.output_dt = period / 4;
  Recorder rec;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0, 0.5}), VectorXd(), rec);
  ASSERT_EQ(s.termination, Termination::kCompleted);
  ASSERT_EQ(rec.rows.size(), 81u);

  double p = 1.0, v = 0.5;
  for (std::size_t k = 0; k < 20; ++k) {
    const double u = -k1 * p - k2 * v;
    for (std::size_t j = 0; j < 4; ++j) {
      const Row& row = rec.rows[4 * k + j];
      const double tau = static_cast<double>(j) * period / 4;
      EXPECT_NEAR(row.t, static_cast<double>(k) * period + tau, 1e-15);
      EXPECT_NEAR(row.x[0], p + v * tau + 0.5 * u * tau * tau, 1e-12) << "t = " << row.t;
      EXPECT_NEAR(row.x[1], v + u * tau, 1e-12) << "t = " << row.t;
      EXPECT_NEAR(row.u[0], u, 1e-12) << "t = " << row.t;  // the held sample, new at the instant
    }
    p += period * v + 0.5 * period * period * u;
    v += period * u;
  }
  EXPECT_EQ(rec.rows.back().t, 2.0);
  EXPECT_NEAR(s.final_state[0], p, 1e-12);
  EXPECT_NEAR(s.final_state[1], v, 1e-12);
}

TEST(Sampled, EvaluatesTheLawOnceAtEverySampleInstant) {
  // The law's controller state is a clock (c' = 1), so c at each call is the call's time.
  std::vector<double> call_times;
  const auto law = [&](const double* x, const double* c, double* u, double* c_dot) {
    call_times.push_back(c[0]);
    u[0] = -x[0];
    c_dot[0] = 1.0;
  };
  ClosedLoop loop(LoopDims{1, 1, 1}, integrator_plant, law);
  SimOptions opt = options(Method::kSampled, 1.05);
  opt.sample_rate = 20.0;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), vec({0.0}));
  ASSERT_EQ(call_times.size(), 21u);  // the instants 0, 0.05, ..., 1.00; 1.05 is the end
  for (std::size_t k = 0; k < call_times.size(); ++k) EXPECT_NEAR(call_times[k], 0.05 * static_cast<double>(k), 1e-12);
  EXPECT_EQ(s.law_evals, 21);
  // Between instants the held input makes x' constant, so x is exact: x_{k+1} = (1 - T) x_k.
  EXPECT_NEAR(s.final_state[0], std::pow(0.95, 21), 1e-12);
}

TEST(Sampled, AnInstantWithinRoundoffOfTheEndIsTheEnd) {
  // The period is 0.3 and 3 * 0.3 = 0.8999999999999999: no fourth sample for a sliver before 0.9.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kSampled, 0.9);
  opt.sample_rate = 10.0 / 3.0;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
  EXPECT_EQ(s.law_evals, 3);
  EXPECT_EQ(s.final_time, 0.9);
}

TEST(Sampled, ALimitedActuatorSaturatesWhatThePlantReceivesNotTheRecordedCommand) {
  // x' = u, u = -10 x, |u| <= 0.95, sampled at 100 Hz from x = 1: while 10 x > 0.95 the plant
  // receives -0.95, so x_k = 1 - 0.0095 k for k = 0..95 (x_95 = 0.0975, x_96 = 0.088); then
  // x_{k+1} = 0.9 x_k for the remaining 104 periods. Saturated 96 of 200 periods: 48% of the time.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -10.0 * x[0]; };
  SimOptions opt = options(Method::kSampled, 2.0);
  opt.sample_rate = 100.0;
  opt.limits = {{0, -0.95, 0.95}};
  ClosedLoop loop(LoopDims{1, 1, 0}, lawsim::SaturatedPlant(integrator_plant, 1, opt.limits), law);
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
  ASSERT_EQ(s.termination, Termination::kCompleted);
  EXPECT_NEAR(s.final_state[0], 0.088 * std::pow(0.9, 104), 1e-12);
  EXPECT_NEAR(s.saturated_fraction[0], 0.48, 1e-12);
  EXPECT_EQ(s.peak_abs_input[0], 10.0);  // the law's command, as recorded

  // Without limits: x_{k+1} = 0.9 x_k throughout, never saturated.
  SimOptions free = opt;
  free.limits.clear();
  ClosedLoop unlimited(LoopDims{1, 1, 0}, lawsim::SaturatedPlant(integrator_plant, 1, free.limits), law);
  const Summary f = lawsim::simulate(unlimited, free, vec({1.0}), VectorXd());
  EXPECT_NEAR(f.final_state[0], std::pow(0.9, 200), 1e-12);
  EXPECT_EQ(f.saturated_fraction[0], 0.0);
}

TEST(Sampled, ALimitOnAnInputThePlantHasNotIsRefused) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kSampled, 1.0);
  opt.sample_rate = 10.0;
  opt.limits = {{1, -1.0, 1.0}};
  EXPECT_THROW(lawsim::simulate(loop, opt, vec({1.0}), VectorXd()), std::invalid_argument);
  opt.limits = {{0, 1.0, -1.0}};
  EXPECT_THROW(lawsim::simulate(loop, opt, vec({1.0}), VectorXd()), std::invalid_argument);
}

TEST(Sampled, HoldsTheInputBetweenSamples) {
  // The plant sees one input value per period even though the law would vary continuously.
  std::vector<double> seen;
  const auto plant = [&](const double*, const double* u, double* x_dot) {
    seen.push_back(u[0]);
    x_dot[0] = u[0];
  };
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, plant, law);
  SimOptions opt = options(Method::kSampled, 0.5);
  opt.sample_rate = 10.0;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
  std::vector<double> distinct;
  for (const double u : seen) {
    if (distinct.empty() || u != distinct.back()) distinct.push_back(u);
  }
  EXPECT_EQ(distinct.size(), 5u);
  EXPECT_EQ(s.rhs_evals, static_cast<long>(seen.size()));
}

// --- continuous modes ---------------------------------------------------------------------------

TEST(Continuous, CountsOneLawEvaluationPerRightHandSide) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  for (const Method method : {Method::kRk4, Method::kDopri5}) {
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    const Summary s = lawsim::simulate(loop, options(method, 2.0), vec({1.0}), VectorXd());
    EXPECT_EQ(s.law_evals, s.rhs_evals);
    if (method == Method::kRk4) {
      EXPECT_EQ(s.accepted_steps, 2000);
      EXPECT_EQ(s.rhs_evals, 1 + 4 * 2000);
    }
  }
}

TEST(Continuous, IntegratesTheControllerStateAlongside) {
  // x' = u = -x, c' = x: x = x0 e^-t, c = x0 (1 - e^-t).
  const auto law = +[](const double* x, const double*, double* u, double* c_dot) {
    u[0] = -x[0];
    c_dot[0] = x[0];
  };
  for (const Method method : {Method::kRk4, Method::kDopri5}) {
    ClosedLoop loop(LoopDims{1, 1, 1}, integrator_plant, law);
    SimOptions opt = options(method, 3.0);
    opt.output_dt = 0.5;
    Recorder rec;
    lawsim::simulate(loop, opt, vec({2.0}), vec({0.0}), rec);
    ASSERT_EQ(rec.rows.size(), 7u);
    const double tol = opt.atol + opt.rtol * 2.0;  // Dopri5's tolerance at the scale of x; RK4 is far better
    for (const Row& row : rec.rows) {
      EXPECT_NEAR(row.x[0], 2.0 * std::exp(-row.t), tol);
      EXPECT_NEAR(row.c[0], 2.0 * (1.0 - std::exp(-row.t)), tol);
      EXPECT_NEAR(row.u[0], -row.x[0], 0.0);
    }
  }
}

TEST(Continuous, AddsTheDisturbanceToThePlant) {
  // With u = 0 and d = (0, cos t): v = sin t, p = 1 - cos t.
  const auto law = +[](const double*, const double*, double* u, double*) { u[0] = 0.0; };
  const auto disturbance = [](double t, const double*, double* d) {
    d[0] = 0.0;
    d[1] = std::cos(t);
  };
  for (const Method method : {Method::kRk4, Method::kDopri5, Method::kSampled}) {
    ClosedLoop loop(LoopDims{2, 1, 0}, double_integrator, law, disturbance);
    SimOptions opt = options(method, 2.5);
    opt.sample_rate = 7.0;
    const Summary s = lawsim::simulate(loop, opt, vec({0.0, 0.0}), VectorXd());
    EXPECT_NEAR(s.final_state[0], 1.0 - std::cos(2.5), 1e-9);
    EXPECT_NEAR(s.final_state[1], std::sin(2.5), 1e-9);
  }
}

TEST(Continuous, RecordingDoesNotChangeTheRun) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0] - x[1]; };
  for (const Method method : {Method::kRk4, Method::kDopri5, Method::kSampled}) {
    SimOptions opt = options(method, 5.0);
    opt.sample_rate = 50.0;
    ClosedLoop quiet(LoopDims{2, 1, 0}, double_integrator, law);
    const Summary a = lawsim::simulate(quiet, opt, vec({1.0, 0.0}), VectorXd());
    opt.output_dt = 1e-3;
    ClosedLoop recorded(LoopDims{2, 1, 0}, double_integrator, law);
    Recorder rec;
    const Summary b = lawsim::simulate(recorded, opt, vec({1.0, 0.0}), VectorXd(), rec);
    EXPECT_EQ(rec.rows.size(), 5001u);
    EXPECT_EQ(a.accepted_steps, b.accepted_steps);
    EXPECT_EQ(a.rhs_evals, b.rhs_evals);
    EXPECT_EQ(a.law_evals, b.law_evals);
    EXPECT_EQ(a.final_state, b.final_state);
  }
}

TEST(Continuous, OutputRowsSitOnTheGridAndEndAtTEnd) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  for (const Method method : {Method::kRk4, Method::kDopri5, Method::kSampled}) {
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    SimOptions opt = options(method, 1.005);
    opt.output_dt = 0.01;
    opt.sample_rate = 1000.0;
    Recorder rec;
    lawsim::simulate(loop, opt, vec({1.0}), VectorXd(), rec);
    ASSERT_EQ(rec.rows.size(), 102u);  // 0, 0.01, ..., 1.00, then 1.005
    for (std::size_t j = 0; j + 1 < rec.rows.size(); ++j) EXPECT_EQ(rec.rows[j].t, 0.01 * static_cast<double>(j));
    EXPECT_EQ(rec.rows.back().t, 1.005);
    if (method != Method::kSampled) {
      for (const Row& row : rec.rows) EXPECT_NEAR(row.x[0], std::exp(-row.t), opt.atol + opt.rtol * 1.0);
    }
  }
}

TEST(Continuous, AGridTimeWithinRoundoffOfTheEndIsLeftToTheFinalRow) {
  // 3 * 0.3 = 0.8999999999999999, just below t_end = 0.9: one row there, not two.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kDopri5, 0.9);
  opt.output_dt = 0.3;
  Recorder rec;
  lawsim::simulate(loop, opt, vec({1.0}), VectorXd(), rec);
  ASSERT_EQ(rec.rows.size(), 4u);
  EXPECT_EQ(rec.rows[2].t, 0.6);
  EXPECT_EQ(rec.rows[3].t, 0.9);
}

// --- summary ------------------------------------------------------------------------------------

TEST(SimulateSummary, ExponentialDecaySettlesAtTheKnownTime) {
  // x' = -x from 2: |x| = 2 e^-t < 1e-3 from t = ln 2000. RK4 with h = 1e-3 is accurate to ~1e-13
  // here, and linear interpolation of the norm over one step is off by at most h^2 / 8.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kRk4, 10.0);
  opt.step = 1e-3;
  const Summary s = lawsim::simulate(loop, opt, vec({-2.0}), VectorXd());
  EXPECT_EQ(s.termination, Termination::kCompleted);
  EXPECT_FALSE(s.diverged());
  EXPECT_TRUE(s.settled);
  ASSERT_TRUE(s.settling_time.has_value());
  EXPECT_NEAR(*s.settling_time, std::log(2000.0), 1.25e-7 + 1e-9);
  EXPECT_EQ(s.final_time, 10.0);
  EXPECT_NEAR(s.final_state_norm, 2.0 * std::exp(-10.0), 1e-10 * 2.0 * std::exp(-10.0));
  EXPECT_EQ(s.peak_abs_input[0], 2.0);  // |u| = |x| is largest at the start
  EXPECT_EQ(s.max_abs_state[0], 2.0);
  EXPECT_EQ(s.accepted_steps, 10000);
}

TEST(SimulateSummary, NotSettledBeforeTheSettlingTime) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  const Summary s = lawsim::simulate(loop, options(Method::kDopri5, 7.5), vec({2.0}), VectorXd());
  EXPECT_EQ(s.termination, Termination::kCompleted);
  EXPECT_FALSE(s.settled);
  EXPECT_FALSE(s.settling_time.has_value());
}

TEST(SimulateSummary, PeakInputAndMaxStateOfAnOscillator) {
  // p'' = -p from (0, 1): p = sin t, v = cos t, u = -sin t. Over [0, 4] the peaks are 1 at
  // t = pi/2; the step points miss the peak by at most h/2, i.e. by at most 1 - cos(h/2).
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{2, 1, 0}, double_integrator, law);
  SimOptions opt = options(Method::kRk4, 4.0);
  opt.step = 1e-2;
  const Summary s = lawsim::simulate(loop, opt, vec({0.0, 1.0}), VectorXd());
  const double miss = 1.0 - std::cos(opt.step / 2);
  EXPECT_LE(s.peak_abs_input[0], 1.0 + 1e-9);
  EXPECT_GE(s.peak_abs_input[0], 1.0 - miss - 1e-9);
  EXPECT_LE(s.max_abs_state[0], 1.0 + 1e-9);
  EXPECT_GE(s.max_abs_state[0], 1.0 - miss - 1e-9);
  EXPECT_NEAR(s.max_abs_state[1], 1.0, 1e-12);  // |v| = 1 at t = 0, and |cos| < 1 after
}

TEST(SimulateSummary, GrowthIsFlaggedAsDivergedWhereTheNormPassesTheBound) {
  // x' = x from 1 passes 1e6 at ln 1e6; detection is at the first step end past it.
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kRk4, 30.0);
  opt.step = 1e-3;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
  EXPECT_EQ(s.termination, Termination::kDiverged);
  EXPECT_TRUE(s.diverged());
  ASSERT_TRUE(s.divergence_time.has_value());
  const double t_cross = std::log(1e6);
  EXPECT_GE(*s.divergence_time, t_cross);
  EXPECT_LE(*s.divergence_time, t_cross + opt.step);
  EXPECT_EQ(s.final_time, *s.divergence_time);  // the run stopped there
  EXPECT_GT(s.final_state_norm, 1e6);
  EXPECT_FALSE(s.settled);
  EXPECT_EQ(s.accepted_steps, std::lround(*s.divergence_time / opt.step));
}

TEST(SimulateSummary, DivergenceWorksTheSameInEveryMethod) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = x[0]; };
  for (const Method method : {Method::kDopri5, Method::kSampled}) {
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    SimOptions opt = options(method, 30.0);
    opt.sample_rate = 1000.0;  // sampled: x_{k+1} = (1 + T) x_k, slightly slower than e^t
    const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
    EXPECT_EQ(s.termination, Termination::kDiverged);
    ASSERT_TRUE(s.divergence_time.has_value());
    EXPECT_GE(*s.divergence_time, std::log(1e6));
    if (method == Method::kSampled) {
      EXPECT_LE(*s.divergence_time, std::log(1e6) / (1000.0 * std::log1p(1e-3)) + 1e-3);
    }
  }
}

TEST(SimulateSummary, NonFiniteInputStopsTheRun) {
  // x' = u = -x from 1, but the law breaks down below 0.5 (at t = ln 2).
  const auto law = +[](const double* x, const double*, double* u, double*) {
    u[0] = x[0] < 0.5 ? std::numeric_limits<double>::quiet_NaN() : -x[0];
  };
  {
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    SimOptions opt = options(Method::kRk4, 2.0);
    const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
    EXPECT_EQ(s.termination, Termination::kDiverged);
    ASSERT_TRUE(s.divergence_time.has_value());
    EXPECT_GT(*s.divergence_time, std::log(2.0));
    EXPECT_LT(*s.divergence_time, std::log(2.0) + 2 * opt.step);
  }
  {
    // Dopri5 refuses every step into the NaN region, so its step size collapses at ln 2.
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    const Summary s = lawsim::simulate(loop, options(Method::kDopri5, 2.0), vec({1.0}), VectorXd());
    EXPECT_EQ(s.termination, Termination::kStepSizeTooSmall);
    EXPECT_FALSE(s.diverged());
    // It stops where the computed x reaches 0.5, which is ln 2 up to the relative error of x
    // (rtol 1e-8), as d(ln x)/dt = -1.
    EXPECT_LE(s.final_time, std::log(2.0) + 1e-7);
    EXPECT_GT(s.final_time, std::log(2.0) - 1e-6);
  }
}

TEST(SimulateSummary, ADivergentStartStopsAtOnce) {
  const auto law = +[](const double*, const double*, double* u, double*) {
    u[0] = std::numeric_limits<double>::infinity();
  };
  for (const Method method : {Method::kRk4, Method::kDopri5, Method::kSampled}) {
    ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
    SimOptions opt = options(method, 1.0);
    opt.sample_rate = 10.0;
    opt.output_dt = 0.1;
    Recorder rec;
    const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd(), rec);
    EXPECT_EQ(s.termination, Termination::kDiverged);
    EXPECT_EQ(s.divergence_time, 0.0);
    EXPECT_EQ(s.accepted_steps, 0);
    ASSERT_EQ(rec.rows.size(), 1u);  // the final row, at the start
    EXPECT_EQ(rec.rows[0].t, 0.0);
  }
}

TEST(SimulateSummary, StopsAtTheStepLimit) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  SimOptions opt = options(Method::kRk4, 1.0);
  opt.max_steps = 10;
  const Summary s = lawsim::simulate(loop, opt, vec({1.0}), VectorXd());
  EXPECT_EQ(s.termination, Termination::kStepLimit);
  EXPECT_EQ(s.accepted_steps, 10);
  EXPECT_NEAR(s.final_time, 0.01, 1e-15);
}

// --- options ------------------------------------------------------------------------------------

TEST(SimulateOptions, RejectsOutOfRangeValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto rejects = [](SimOptions opt) {
    EXPECT_THROW(lawsim::validate(opt), std::invalid_argument);
  };
  SimOptions good = options(Method::kSampled, 1.0);
  good.sample_rate = 10.0;
  EXPECT_NO_THROW(lawsim::validate(good));
  SimOptions o = good;
  o.t_end = 0.0;
  rejects(o);
  o = good;
  o.t_end = nan;
  rejects(o);
  o = good;
  o.sample_rate = 0.0;
  rejects(o);
  o = good;
  o.rtol = nan;
  rejects(o);
  o = good;
  o.atol = -1.0;
  rejects(o);
  o = good;
  o.output_dt = -0.1;
  rejects(o);
  o = good;
  o.max_steps = 0;
  rejects(o);
  o = good;
  o.method = Method::kRk4;
  o.step = 0.0;
  rejects(o);
  // rk4 does not use the tolerances.
  o.step = 1e-3;
  o.rtol = 0.0;
  EXPECT_NO_THROW(lawsim::validate(o));
}

TEST(SimulateOptions, RejectsMismatchedInitialConditions) {
  const auto law = +[](const double* x, const double*, double* u, double*) { u[0] = -x[0]; };
  ClosedLoop loop(LoopDims{1, 1, 0}, integrator_plant, law);
  EXPECT_THROW(lawsim::simulate(loop, options(Method::kDopri5, 1.0), vec({1.0, 2.0}), VectorXd()), std::invalid_argument);
  EXPECT_THROW(lawsim::simulate(loop, options(Method::kDopri5, 1.0), vec({1.0}), vec({0.0})), std::invalid_argument);
}

}  // namespace

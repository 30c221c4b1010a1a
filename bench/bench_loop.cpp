// Closed-loop simulation of the benchmark scenario (scenario.hpp) through lawgen's runtime, the
// path lawsim takes (lawsim/main.cpp's run_once: the registry's function pointers bound into a
// ClosedLoop, then simulate()), against hand-written loops on fixed-size arrays that call the
// generated law and plant directly:
//   rk4/…      fixed-step RK4, h = 1e-3, over the 20 s scenario; steps per second
//   dopri5/…   the scenario with dopri5, rtol 1e-8, atol 1e-10; time per run (its peers,
//              scipy and Octave, are timed by bench/run.sh)
//   grid/…     trajectories of a grid of starts sampled at 1 kHz for 20 s; trajectories per
//              CPU-second. The hand-written reference holds the law's outputs over each 1 ms
//              period and takes one RK4 step across it; lawgen integrates each period with
//              dopri5 (rtol 1e-8), as lawrun's region grids do, so this ratio also prices the
//              more careful integrator.
// Before timing, each hand-written loop must end where lawgen's does.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "bench/ratio_report.hpp"
#include "bench/scenario.hpp"
#include "registry.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/simulate.hpp"

namespace {

namespace gen = lawgen_generated;
namespace law = gen::pvtol_flat_bs;
namespace plant = gen::pvtol;

constexpr int kNx = law::kNumStates;
constexpr int kNc = law::kNumCtrlStates;
constexpr int kNz = kNx + kNc;
constexpr double kRk4Step = 1e-3;
constexpr double kSampleRate = 1000.0;  // Hz
constexpr double kCheckEarly = 1.0;     // s, an agreement check inside the transient
using Z = std::array<double, kNz>;
using X = std::array<double, kNx>;

const std::array<double, law::kNumParams> kLawParams = lawgen_bench::flat_bs_params();

// ---- lawgen's runtime ----

lawsim::Summary run_lawgen(lawsim::Method method, const X& x0, double t_end = lawgen_bench::kScenarioEnd) {
  const gen::LawInfo& info = gen::k_pvtol_flat_bs_law;
  const lawsim::LoopDims dims{info.plant->num_states, info.plant->num_inputs, info.num_ctrl_states};
  // The law's parameter vector begins with the plant's.
  lawsim::ClosedLoop loop(dims, lawsim::BoundPlant{info.plant->rhs, kLawParams.data()},
                          lawsim::BoundLaw{info.eval, kLawParams.data()});
  lawsim::SimOptions opt;
  opt.method = method;
  opt.t_end = t_end;
  opt.step = kRk4Step;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  opt.sample_rate = kSampleRate;
  opt.angle_states.assign(info.plant->angle_states, info.plant->angle_states + info.plant->num_angle_states);
  Eigen::VectorXd x(kNx), c(kNc);
  for (int i = 0; i < kNx; ++i) x[i] = x0[static_cast<std::size_t>(i)];
  info.ctrl_init(kLawParams.data(), c.data());
  return lawsim::simulate(loop, opt, x, c);
}

// ---- hand-written ----

Z start_of(const X& x0) {
  Z z{};
  std::copy(x0.begin(), x0.end(), z.begin());
  law::ctrl_init(kLawParams.data(), z.data() + kNx);
  return z;
}

// z' of the continuous loop.
inline void closed_loop(const Z& z, Z& z_dot) {
  double u[law::kNumInputs];
  law::eval(z.data(), z.data() + kNx, kLawParams.data(), u, z_dot.data() + kNx);
  plant::rhs(z.data(), u, kLawParams.data(), z_dot.data());
}

// One classic RK4 step of z' = f(z).
template <class F>
inline void rk4_step(F&& f, double h, Z& z) {
  Z k1, k2, k3, k4, stage;
  f(z, k1);
  for (int i = 0; i < kNz; ++i) stage[i] = z[i] + 0.5 * h * k1[i];
  f(stage, k2);
  for (int i = 0; i < kNz; ++i) stage[i] = z[i] + 0.5 * h * k2[i];
  f(stage, k3);
  for (int i = 0; i < kNz; ++i) stage[i] = z[i] + h * k3[i];
  f(stage, k4);
  for (int i = 0; i < kNz; ++i) z[i] += (h / 6.0) * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
}

long steps_of(double rate_or_inverse_step, double t_end = lawgen_bench::kScenarioEnd) {
  return std::lround(t_end * rate_or_inverse_step);
}

Z hand_rk4(const X& x0, double t_end = lawgen_bench::kScenarioEnd) {
  Z z = start_of(x0);
  const long steps = steps_of(1.0 / kRk4Step, t_end);
  for (long k = 0; k < steps; ++k) rk4_step(closed_loop, kRk4Step, z);
  return z;
}

// Zero-order hold: the law once per period, then one RK4 step with its outputs held.
Z hand_sampled(const X& x0, double t_end = lawgen_bench::kScenarioEnd) {
  Z z = start_of(x0);
  const double period = 1.0 / kSampleRate;
  const long samples = steps_of(kSampleRate, t_end);
  double u[law::kNumInputs], c_dot[kNc];
  const auto held = [&](const Z& y, Z& y_dot) {
    plant::rhs(y.data(), u, kLawParams.data(), y_dot.data());
    std::copy(c_dot, c_dot + kNc, y_dot.data() + kNx);
  };
  for (long k = 0; k < samples; ++k) {
    law::eval(z.data(), z.data() + kNx, kLawParams.data(), u, c_dot);
    rk4_step(held, period, z);
  }
  return z;
}

// How far the hand-written run ends from lawgen's, relative to each state's size (at least 1);
// aborts unless lawgen's run completed and that is within tol.
double require_same_end(const char* what, const lawsim::Summary& s, const Z& z, double tol) {
  double worst = 0.0;
  for (int i = 0; i < kNx; ++i) {
    worst = std::max(
        worst, std::abs(s.final_state[i] - z[static_cast<std::size_t>(i)]) / std::max(1.0, std::abs(s.final_state[i])));
  }
  if (s.termination != lawsim::Termination::kCompleted || !(worst <= tol)) {
    std::fprintf(stderr,
                 "bench_loop: %s: the hand-written loop ends %g from lawgen's (> %g), or lawgen's run ended early\n",
                 what, worst, tol);
    std::abort();
  }
  return worst;
}

// The grid's starts: the aircraft at rest at x0, y0 in {-10, 0, 10} m and theta0 in
// {-1, 0, 1} rad, inside lawrun's flat_roa region grid.
std::vector<X> grid_starts() {
  std::vector<X> starts;
  for (const double x : {-10.0, 0.0, 10.0}) {
    for (const double y : {-10.0, 0.0, 10.0}) {
      for (const double theta : {-1.0, 0.0, 1.0}) starts.push_back({x, 0.0, y, 0.0, theta, 0.0});
    }
  }
  return starts;
}

// ---- benchmarks ----

void BM_rk4_lawgen(benchmark::State& st) {
  long steps = 0;
  for (auto _ : st) {
    const lawsim::Summary s = run_lawgen(lawsim::Method::kRk4, lawgen_bench::kFig410Start);
    benchmark::DoNotOptimize(s.final_state.data());
    steps += s.accepted_steps;
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_rk4_hand(benchmark::State& st) {
  long steps = 0;
  for (auto _ : st) {
    const Z z = hand_rk4(lawgen_bench::kFig410Start);
    benchmark::DoNotOptimize(z.data());
    steps += steps_of(1.0 / kRk4Step);
  }
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

void BM_dopri5_lawgen(benchmark::State& st) {
  lawsim::Summary s;
  for (auto _ : st) {
    s = run_lawgen(lawsim::Method::kDopri5, lawgen_bench::kFig410Start);
    benchmark::DoNotOptimize(s.final_state.data());
  }
  st.counters["steps"] = static_cast<double>(s.accepted_steps);
  st.counters["rhs_evals"] = static_cast<double>(s.rhs_evals);
}

template <class RunOne>
void grid_throughput(benchmark::State& st, RunOne&& run_one) {
  const std::vector<X> starts = grid_starts();
  for (auto _ : st) {
    for (const X& x0 : starts) run_one(x0);
  }
  st.counters["traj_per_cpu_s"] = benchmark::Counter(
      static_cast<double>(st.iterations() * static_cast<long>(starts.size())), benchmark::Counter::kIsRate);
}

void BM_grid_lawgen(benchmark::State& st) {
  grid_throughput(st, [](const X& x0) {
    const lawsim::Summary s = run_lawgen(lawsim::Method::kSampled, x0);
    benchmark::DoNotOptimize(s.final_state.data());
  });
}

void BM_grid_hand(benchmark::State& st) {
  grid_throughput(st, [](const X& x0) {
    const Z z = hand_sampled(x0);
    benchmark::DoNotOptimize(z.data());
  });
}

BENCHMARK(BM_rk4_lawgen)->Name("rk4/lawgen")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_rk4_hand)->Name("rk4/hand")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_dopri5_lawgen)->Name("dopri5/lawgen")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_grid_lawgen)->Name("grid/lawgen")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_grid_hand)->Name("grid/hand")->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  std::printf("bench_loop, built with %s\n", LAWGEN_BENCH_FLAGS);
  // At the end of the runs, and early on, where the states are not yet near 0 and an error of
  // either loop would not have decayed away.
  double rk4_gap = 0.0, grid_gap = 0.0;
  for (const double t_end : {kCheckEarly, lawgen_bench::kScenarioEnd}) {
    rk4_gap =
        std::max(rk4_gap, require_same_end("rk4", run_lawgen(lawsim::Method::kRk4, lawgen_bench::kFig410Start, t_end),
                                           hand_rk4(lawgen_bench::kFig410Start, t_end), 1e-12));
    for (const X& x0 : grid_starts()) {
      grid_gap = std::max(grid_gap, require_same_end("grid", run_lawgen(lawsim::Method::kSampled, x0, t_end),
                                                     hand_sampled(x0, t_end), 1e-6));
    }
  }
  std::printf(
      "agreement at t = %g and %g: rk4 hand-written vs lawgen within %.1e, grid (%zu starts) within %.1e "
      "(relative)\n",
      kCheckEarly, lawgen_bench::kScenarioEnd, rk4_gap, grid_starts().size(), grid_gap);
  return lawgen_bench::run_with_ratios(argc, argv, {{"rk4/lawgen", "rk4/hand"}, {"grid/lawgen", "grid/hand"}});
}

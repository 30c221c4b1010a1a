// One closed-loop simulation run from t0 to t_end, by one of three methods:
//
//   kRk4      the continuous loop with classic RK4 on a fixed step;
//   kDopri5   the continuous loop with adaptive Dormand–Prince 5(4) (rtol, atol);
//   kSampled  sampled data, as the law runs on hardware: at each sample instant t0 + k/rate the law
//             is evaluated once, and its outputs (u and c') are held constant (zero-order hold)
//             while the plant is integrated with Dopri5 up to the next instant. The held
//             right-hand side jumps at every instant, so the integrator is restarted there
//             (carrying the step size over) instead of stepping across the jump; this is also the
//             sound way to simulate a discontinuous (e.g. sliding-mode) law, which would make an
//             adaptive integrator of the continuous loop crawl.
//
// The run stops early when the trajectory diverges (see SummaryTracker), when Dopri5's step size
// collapses or its progress stalls (StallMonitor, run_class.hpp: a sign-switching law under the
// continuous loop), or after max_steps accepted steps; the Summary says which, and classify()
// (run_class.hpp) what became of the run.
//
// Output rows, when asked for, come at t0 + j output_dt from the steppers' continuous extensions,
// so recording neither changes the steps nor costs evaluations that are counted; the last row is
// at the final time. In sampled mode the input recorded at a sample instant is the new sample.
//
// `Loop` is a ClosedLoop, or anything with its interface (dims(), counters(), operator(),
// sample(), held(), observe_input()). simulate() handles one run; nothing here is global and the
// steppers are templates over the vector type, so a batched simulator (many initial conditions or
// parameter sets in lock-step, one column each) can reuse the pieces.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "integrators/dopri5.hpp"
#include "integrators/rk4.hpp"
#include "integrators/stepper.hpp"
#include "simulation/run_class.hpp"
#include "simulation/summary.hpp"

namespace lawsim {

enum class Method { kRk4, kDopri5, kSampled };

struct SimOptions {
  Method method = Method::kDopri5;
  double t0 = 0.0;
  double t_end = 10.0;           // > t0
  double step = 1e-3;            // kRk4: the fixed step
  double rtol = 1e-8;            // kDopri5 and kSampled: Dopri5's tolerances
  double atol = 1e-10;
  double sample_rate = 0.0;      // kSampled: samples per unit of time (Hz when t is in seconds)
  double output_dt = 0.0;        // spacing of output rows; 0 for none
  long max_steps = 10'000'000;   // accepted steps before giving up (kStepLimit)
  double settle_threshold = 1e-3;
  double divergence_bound = 1e6;
  std::vector<int> angle_states;  // the plant's angle states (PlantInfo::angle_states), for classify()
  // The actuator limits the loop's plant saturates to (SaturatedPlant, input_limits.hpp), for the
  // summary's saturated fractions; the loop itself is not changed by them.
  InputLimits limits;
};

// Throws std::invalid_argument naming the first field that is out of range (non-finite values
// are out of range). Fields the method does not use are not checked.
inline void validate(const SimOptions& opt) {
  const auto require = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("SimOptions: ") + what);
  };
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  require(std::isfinite(opt.t0), "t0 must be finite");
  require(std::isfinite(opt.t_end) && opt.t_end > opt.t0, "t_end must be finite and greater than t0");
  if (opt.method == Method::kRk4) require(positive(opt.step), "step must be positive");
  if (opt.method != Method::kRk4) require(positive(opt.rtol) && positive(opt.atol), "rtol and atol must be positive");
  if (opt.method == Method::kSampled) require(positive(opt.sample_rate), "sample_rate must be positive");
  require(opt.output_dt == 0.0 || positive(opt.output_dt), "output_dt must be 0 or positive");
  require(opt.max_steps > 0, "max_steps must be positive");
  require(positive(opt.settle_threshold), "settle_threshold must be positive");
  require(positive(opt.divergence_bound), "divergence_bound must be positive");
}

namespace detail {

// The output grid t0 + j dt, each time handed out once. Grid times within 1e-6 dt of t_end are
// left out, because the final row is there.
class OutputGrid {
 public:
  OutputGrid(double t0, double dt, double t_end) : t0_(t0), dt_(dt), limit_(t_end - 1e-6 * dt) {}

  // Calls emit(s) for every grid time s < t not handed out yet, in order.
  template <class Emit>
  void emit_before(double t, Emit&& emit) {
    if (dt_ <= 0.0) return;
    for (double s = time(next_); s < t && s < limit_; s = time(++next_)) emit(s);
  }

  bool enabled() const { return dt_ > 0.0; }

 private:
  double time(long j) const { return t0_ + static_cast<double>(j) * dt_; }

  double t0_, dt_, limit_;
  long next_ = 0;
};

// After an accepted step of Dopri5: whether `stall` (when there is one) finds the run stalled.
template <class Stepper>
bool stalled(std::optional<StallMonitor>& stall, const Stepper& stepper) {
  return stall && stall->stalled(stepper.t(), stepper.stats().accepted_steps + stepper.stats().rejected_steps,
                                 stepper.y().norm());
}

// `stall` watches an adaptive stepper; none for a fixed-step one.
template <class Loop, class Stepper, class Sink>
Termination run_continuous(Loop& loop, Stepper& stepper, const SimOptions& opt, const Eigen::VectorXd& z0,
                           SummaryTracker& tracker, std::optional<StallMonitor>& stall, Sink& sink) {
  const auto nx = loop.dims().states;
  const auto nc = loop.dims().ctrl_states;
  auto rhs = [&loop](double t, const Eigen::VectorXd& z, Eigen::VectorXd& z_dot) { loop(t, z, z_dot); };
  OutputGrid grid(opt.t0, opt.output_dt, opt.t_end);
  Eigen::VectorXd u(loop.dims().inputs), u_row(loop.dims().inputs), z_row(z0.size());
  const auto emit = [&](double s) {
    stepper.interpolate(s, z_row);
    loop.observe_input(z_row, u_row);
    sink(s, z_row.head(nx), u_row, z_row.tail(nc));
  };

  stepper.start(rhs, opt.t0, z0);
  loop.observe_input(z0, u);
  Termination termination = Termination::kCompleted;
  if (!tracker.observe(opt.t0, z0.head(nx), z0.tail(nc), u)) termination = Termination::kDiverged;
  while (termination == Termination::kCompleted && stepper.t() < opt.t_end) {
    if (stepper.stats().accepted_steps >= opt.max_steps) {
      termination = Termination::kStepLimit;
    } else if (stepper.step(rhs, opt.t_end) != StepStatus::kAccepted) {
      termination = Termination::kStepSizeTooSmall;
    } else {
      grid.emit_before(stepper.t(), emit);
      loop.observe_input(stepper.y(), u);
      const auto& z = stepper.y();
      if (!tracker.observe(stepper.t(), z.head(nx), z.tail(nc), u)) {
        termination = Termination::kDiverged;
      } else if (stalled(stall, stepper)) {
        termination = Termination::kStalled;
      }
    }
  }
  if (grid.enabled()) sink(stepper.t(), stepper.y().head(nx), u, stepper.y().tail(nc));
  return termination;
}

template <class Loop, class Sink>
Termination run_sampled(Loop& loop, Dopri5<>& stepper, const SimOptions& opt, const Eigen::VectorXd& z0,
                        SummaryTracker& tracker, std::optional<StallMonitor>& stall, Sink& sink) {
  const auto nx = loop.dims().states;
  const auto nc = loop.dims().ctrl_states;
  Eigen::VectorXd u(loop.dims().inputs), c_dot(nc), z = z0, z_row(z0.size());
  auto held = [&](double t, const Eigen::VectorXd& y, Eigen::VectorXd& y_dot) { loop.held(t, y, u, c_dot, y_dot); };
  OutputGrid grid(opt.t0, opt.output_dt, opt.t_end);
  const auto emit = [&](double s) {
    stepper.interpolate(s, z_row);
    sink(s, z_row.head(nx), u, z_row.tail(nc));
  };

  const double period = 1.0 / opt.sample_rate;
  double t = opt.t0;
  Termination termination = Termination::kCompleted;
  for (long k = 0; termination == Termination::kCompleted && t < opt.t_end; ++k) {
    loop.sample(z, u, c_dot);
    // The input jumps here, so the sample instant is seen again with the new input.
    if (!tracker.observe(t, z.head(nx), z.tail(nc), u)) {
      termination = Termination::kDiverged;
      break;
    }
    // Instants are counted from t0, not accumulated; one within 1e-6 periods of t_end is t_end.
    double segment_end = opt.t0 + static_cast<double>(k + 1) * period;
    if (segment_end >= opt.t_end - 1e-6 * period) segment_end = opt.t_end;
    stepper.start(held, t, z, k == 0 ? 0.0 : stepper.proposed_step());
    while (termination == Termination::kCompleted && stepper.t() < segment_end) {
      if (stepper.stats().accepted_steps >= opt.max_steps) {
        termination = Termination::kStepLimit;
      } else if (stepper.step(held, segment_end) != StepStatus::kAccepted) {
        termination = Termination::kStepSizeTooSmall;
      } else {
        grid.emit_before(stepper.t(), emit);
        const auto& y = stepper.y();
        if (!tracker.observe(stepper.t(), y.head(nx), y.tail(nc), u)) {
          termination = Termination::kDiverged;
        } else if (stalled(stall, stepper)) {
          termination = Termination::kStalled;
        }
      }
    }
    t = stepper.t();
    z = stepper.y();
  }
  if (grid.enabled()) sink(t, z.head(nx), u, z.tail(nc));
  return termination;
}

}  // namespace detail

// Simulates `loop` from x(t0) = x0, c(t0) = c0 by opt.method and returns the run's summary.
// With opt.output_dt > 0, calls
//     sink(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& u,
//          const Eigen::Ref<const Eigen::VectorXd>& c)
// once per output row, in time order. Throws std::invalid_argument if opt fails validate() or
// x0, c0 or opt.angle_states do not match loop.dims().
template <class Loop, class Sink>
Summary simulate(Loop& loop, const SimOptions& opt, const Eigen::VectorXd& x0, const Eigen::VectorXd& c0,
                 Sink&& sink) {
  validate(opt);
  const auto dims = loop.dims();
  if (x0.size() != dims.states || c0.size() != dims.ctrl_states) {
    throw std::invalid_argument("simulate: x0 or c0 does not match the loop's dimensions");
  }
  for (const int i : opt.angle_states) {
    if (i < 0 || i >= dims.states) throw std::invalid_argument("simulate: an angle state is not a plant state");
  }
  for (const auto& l : opt.limits) {
    if (l.input < 0 || l.input >= dims.inputs || !(l.lo < l.hi))
      throw std::invalid_argument("simulate: an input limit is not a plant input's, or its range is empty");
  }
  Eigen::VectorXd z0(dims.states + dims.ctrl_states);
  z0 << x0, c0;
  const double duration = opt.t_end - opt.t0;
  SummaryTracker tracker(dims.states, dims.inputs, opt.settle_threshold, opt.divergence_bound, opt.angle_states,
                         opt.t_end - kTailFraction * duration, opt.limits);

  Termination termination;
  StepperStats stats;
  std::optional<StallMonitor> stall;
  if (opt.method == Method::kRk4) {
    Rk4<> stepper(opt.step);
    termination = detail::run_continuous(loop, stepper, opt, z0, tracker, stall, sink);
    stats = stepper.stats();
  } else {
    Dopri5<> stepper(Dopri5Options{opt.rtol, opt.atol});
    if (opt.method == Method::kDopri5) {
      stall.emplace(duration, opt.t0);
      termination = detail::run_continuous(loop, stepper, opt, z0, tracker, stall, sink);
    } else {
      stall.emplace(std::min(duration, 1.0 / opt.sample_rate), opt.t0);
      termination = detail::run_sampled(loop, stepper, opt, z0, tracker, stall, sink);
    }
    stats = stepper.stats();
  }

  Summary summary = tracker.finish(termination);
  if (termination == Termination::kStalled) {
    summary.stall_mean_step = stall->last_mean_step();
    summary.stall_min_mean_step = stall->min_mean_step();
  }
  summary.accepted_steps = stats.accepted_steps;
  summary.rejected_steps = stats.rejected_steps;
  summary.rhs_evals = loop.counters().plant_evals;
  summary.law_evals = loop.counters().law_evals;
  return summary;
}

// The same without output rows (opt.output_dt is ignored).
template <class Loop>
Summary simulate(Loop& loop, SimOptions opt, const Eigen::VectorXd& x0, const Eigen::VectorXd& c0) {
  opt.output_dt = 0.0;
  return simulate(loop, opt, x0, c0, [](double, const auto&, const auto&, const auto&) {});
}

}  // namespace lawsim

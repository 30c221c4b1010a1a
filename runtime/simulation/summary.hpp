// What a simulation run reports about itself, and the tracker that builds the report from the
// trajectory points as they come (nothing is stored, so memory does not grow with the run).
//
// The tracker sees the points the simulation shows it: the start and the end of every accepted
// step (and, in sampled mode, each sample instant once more with the new input). Extremes are
// therefore maxima over those points, not over the continuous trajectory between them.
//
// It also follows the plant's angle states (its periodic coordinates, see run_class.hpp), so that
// a run can be classified as having come to rest after a full roll, or as tumbling: the norm of x
// with the angles wrapped into [-pi, pi] gets its own settling band, and each angle's extremes
// over the run's last part (from `tail_start` on) are kept.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "simulation/input_limits.hpp"

namespace lawsim {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kFullTurn = 2.0 * kPi;  // one turn of an angle state

// The angle wrapped into [-pi, pi]: the same attitude.
inline double wrap_angle(double angle) { return angle - kFullTurn * std::round(angle / kFullTurn); }

enum class Termination {
  kCompleted,          // reached t_end
  kDiverged,           // a state or input was not finite, or |x| exceeded the divergence bound
  kStepSizeTooSmall,   // the adaptive step size collapsed (non-smooth or non-finite dynamics)
  kStepLimit,          // the allowed number of accepted steps was used up
  kStalled,            // the adaptive step size stayed far below the run's time scale (StallMonitor)
};

// A stable name for output: "completed", "diverged", "step_size_too_small", "step_limit",
// "stalled".
inline const char* to_string(Termination termination) {
  switch (termination) {
    case Termination::kCompleted: return "completed";
    case Termination::kDiverged: return "diverged";
    case Termination::kStepSizeTooSmall: return "step_size_too_small";
    case Termination::kStepLimit: return "step_limit";
    case Termination::kStalled: return "stalled";
  }
  return "unknown";
}

// One angle state over a run. Values are over the step points; "wrapped" is into [-pi, pi].
struct AttitudeRecord {
  Eigen::Index state = 0;    // its index in the plant state
  double max_abs = 0.0;      // max |angle| over the run, not wrapped
  double final_value = 0.0;  // not wrapped
  // Over the run's last part (t >= tail_start): the extremes, not wrapped (both 0 when the part
  // had no step point), and the largest |wrapped angle|.
  double tail_min = 0.0;
  double tail_max = 0.0;
  double tail_max_abs_wrapped = 0.0;
};

struct Summary {
  Termination termination = Termination::kCompleted;
  double final_time = 0.0;            // t_end, or where the run stopped
  Eigen::VectorXd final_state;        // plant state x at final_time
  double final_state_norm = 0.0;      // Euclidean |x| at final_time
  bool settled = false;               // |x| < settle threshold at final_time, and not diverged
  // The earliest time after which |x| stays below the threshold up to final_time: the crossing
  // in the last step that enters the band, located by linear interpolation of |x| over that step
  // (t0 if |x| never left the band). Empty when not settled.
  std::optional<double> settling_time;
  // The time of the first point found divergent; set exactly when termination == kDiverged.
  std::optional<double> divergence_time;
  Eigen::VectorXd peak_abs_input;     // max |u_i| per input
  // Per input, the fraction of the run's time its command was outside its actuator limits (the
  // actuator saturated), held from each point to the next; 0 for an input without limits.
  Eigen::VectorXd saturated_fraction;
  Eigen::VectorXd max_abs_state;      // max |x_i| per plant state
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evals = 0;                 // plant right-hand-side evaluations
  long law_evals = 0;                 // law evaluations that drove the trajectory

  // The same for x with its angle states wrapped into [-pi, pi] (equal to the above when the
  // plant has no angle state, or every angle ends within (-pi, pi)).
  bool settled_modulo_turns = false;
  std::optional<double> settling_time_modulo_turns;
  std::vector<AttitudeRecord> attitudes;  // one per angle state, in the order given
  // kStalled: the mean advance per attempt of the window that tripped the stall monitor, and the
  // bound it fell below.
  std::optional<double> stall_mean_step;
  double stall_min_mean_step = 0.0;

  bool diverged() const { return termination == Termination::kDiverged; }
};

namespace detail {

// When a norm entered a band [0, threshold) for the last time, from the points it is shown.
class BandEntry {
 public:
  explicit BandEntry(double threshold) : threshold_(threshold) {}

  void observe(double t, double norm) {
    // NaN compares false, so a NaN norm leaves the band like a large one.
    const bool in_band = norm < threshold_;
    if (in_band && !in_band_) {
      if (!seen_any_) {
        entry_ = t;
      } else {
        const double fraction = (prev_norm_ - threshold_) / (prev_norm_ - norm);
        entry_ = prev_t_ + (t - prev_t_) * fraction;
      }
    }
    in_band_ = in_band;
    seen_any_ = true;
    prev_t_ = t;
    prev_norm_ = norm;
  }

  bool in_band() const { return seen_any_ && in_band_; }
  double entry() const { return entry_; }
  double last_norm() const { return prev_norm_; }
  double last_time() const { return prev_t_; }

 private:
  double threshold_;
  bool seen_any_ = false;
  bool in_band_ = false;
  double entry_ = 0.0;
  double prev_t_ = 0.0;
  double prev_norm_ = 0.0;
};

}  // namespace detail

class SummaryTracker {
 public:
  // `settle_threshold` and `divergence_bound` apply to the Euclidean norm of the plant state;
  // `angle_states` are the indices of its angle states (each < num_states), `tail_start` where
  // the run's last part begins, `limits` the actuators' (for the saturated fractions).
  SummaryTracker(Eigen::Index num_states, Eigen::Index num_inputs, double settle_threshold, double divergence_bound,
                 const std::vector<int>& angle_states = {},
                 double tail_start = std::numeric_limits<double>::infinity(), InputLimits limits = {})
      : limits_(std::move(limits)),
        saturated_time_(Eigen::VectorXd::Zero(num_inputs)),
        saturated_(Eigen::ArrayXd::Zero(num_inputs)),
        band_(settle_threshold),
        wrapped_band_(settle_threshold),
        divergence_bound_(divergence_bound),
        tail_start_(tail_start),
        final_state_(Eigen::VectorXd::Zero(num_states)),
        wrapped_(num_states),
        peak_abs_input_(Eigen::VectorXd::Zero(num_inputs)),
        max_abs_state_(Eigen::VectorXd::Zero(num_states)) {
    for (const int i : angle_states) attitudes_.push_back(AttitudeRecord{i});
  }

  // Records the point (t, x, c, u); times must not decrease. Returns false if the point is
  // divergent (x, c or u not finite, or |x| > divergence bound), after which the caller stops.
  // Extremes ignore NaN components; an infinite one is kept as the maximum.
  bool observe(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& c,
               const Eigen::Ref<const Eigen::VectorXd>& u) {
    const double norm = x.norm();
    if (seen_any_) saturated_time_ += (t - last_t_) * saturated_.matrix();
    else first_t_ = t;
    seen_any_ = true;
    last_t_ = t;
    saturated_.setZero();
    for (const auto& l : limits_) saturated_[l.input] = (u[l.input] < l.lo || u[l.input] > l.hi) ? 1.0 : 0.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) max_abs_state_[i] = std::max(max_abs_state_[i], std::abs(x[i]));
    for (Eigen::Index i = 0; i < u.size(); ++i) peak_abs_input_[i] = std::max(peak_abs_input_[i], std::abs(u[i]));

    band_.observe(t, norm);
    wrapped_ = x;
    const bool in_tail = t >= tail_start_;
    for (auto& a : attitudes_) {
      const double angle = x[a.state];
      if (!std::isfinite(angle)) continue;
      wrapped_[a.state] = wrap_angle(angle);
      a.max_abs = std::max(a.max_abs, std::abs(angle));
      a.final_value = angle;
      if (!in_tail) continue;
      a.tail_min = seen_tail_ ? std::min(a.tail_min, angle) : angle;
      a.tail_max = seen_tail_ ? std::max(a.tail_max, angle) : angle;
      a.tail_max_abs_wrapped = std::max(a.tail_max_abs_wrapped, std::abs(wrapped_[a.state]));
    }
    seen_tail_ = seen_tail_ || in_tail;
    wrapped_band_.observe(t, attitudes_.empty() ? norm : wrapped_.norm());
    final_state_ = x;

    const bool divergent = !(norm <= divergence_bound_) || !c.allFinite() || !u.allFinite();
    if (divergent && !divergence_time_) divergence_time_ = t;
    return !divergent;
  }

  // The trajectory part of the summary (the caller adds the counters).
  Summary finish(Termination termination) const {
    Summary s;
    s.termination = termination;
    s.final_time = band_.last_time();
    s.final_state = final_state_;
    s.final_state_norm = band_.last_norm();
    s.settled = band_.in_band() && termination != Termination::kDiverged;
    if (s.settled) s.settling_time = band_.entry();
    s.settled_modulo_turns = wrapped_band_.in_band() && termination != Termination::kDiverged;
    if (s.settled_modulo_turns) s.settling_time_modulo_turns = wrapped_band_.entry();
    s.attitudes = attitudes_;
    if (termination == Termination::kDiverged) s.divergence_time = divergence_time_;
    s.peak_abs_input = peak_abs_input_;
    const double duration = last_t_ - first_t_;
    s.saturated_fraction = duration > 0 ? Eigen::VectorXd(saturated_time_ / duration)
                                        : Eigen::VectorXd::Zero(saturated_time_.size());
    s.max_abs_state = max_abs_state_;
    return s;
  }

 private:
  InputLimits limits_;
  Eigen::VectorXd saturated_time_;  // per input, the time spent saturated so far
  Eigen::ArrayXd saturated_;        // per input, 1 when the last point's command was saturated
  bool seen_any_ = false;
  double first_t_ = 0.0, last_t_ = 0.0;
  detail::BandEntry band_;
  detail::BandEntry wrapped_band_;  // of x with its angles wrapped
  double divergence_bound_;
  double tail_start_;
  bool seen_tail_ = false;
  std::vector<AttitudeRecord> attitudes_;
  std::optional<double> divergence_time_;
  Eigen::VectorXd final_state_;
  Eigen::VectorXd wrapped_;  // scratch: the last point with its angles wrapped
  Eigen::VectorXd peak_abs_input_;
  Eigen::VectorXd max_abs_state_;
};

}  // namespace lawsim

// What a simulation run reports about itself, and the tracker that builds the report from the
// trajectory points as they come (nothing is stored, so memory does not grow with the run).
//
// The tracker sees the points the simulation shows it: the start and the end of every accepted
// step (and, in sampled mode, each sample instant once more with the new input). Extremes are
// therefore maxima over those points, not over the continuous trajectory between them.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>

#include <Eigen/Core>

namespace lawsim {

enum class Termination {
  kCompleted,          // reached t_end
  kDiverged,           // a state or input was not finite, or |x| exceeded the divergence bound
  kStepSizeTooSmall,   // the adaptive step size collapsed (non-smooth or non-finite dynamics)
  kStepLimit,          // the allowed number of accepted steps was used up
};

// A stable name for output: "completed", "diverged", "step_size_too_small", "step_limit".
inline const char* to_string(Termination termination) {
  switch (termination) {
    case Termination::kCompleted: return "completed";
    case Termination::kDiverged: return "diverged";
    case Termination::kStepSizeTooSmall: return "step_size_too_small";
    case Termination::kStepLimit: return "step_limit";
  }
  return "unknown";
}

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
  Eigen::VectorXd max_abs_state;      // max |x_i| per plant state
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evals = 0;                 // plant right-hand-side evaluations
  long law_evals = 0;                 // law evaluations that drove the trajectory

  bool diverged() const { return termination == Termination::kDiverged; }
};

class SummaryTracker {
 public:
  // `settle_threshold` and `divergence_bound` apply to the Euclidean norm of the plant state.
  SummaryTracker(Eigen::Index num_states, Eigen::Index num_inputs, double settle_threshold, double divergence_bound)
      : settle_threshold_(settle_threshold),
        divergence_bound_(divergence_bound),
        final_state_(Eigen::VectorXd::Zero(num_states)),
        peak_abs_input_(Eigen::VectorXd::Zero(num_inputs)),
        max_abs_state_(Eigen::VectorXd::Zero(num_states)) {}

  // Records the point (t, x, c, u); times must not decrease. Returns false if the point is
  // divergent (x, c or u not finite, or |x| > divergence bound), after which the caller stops.
  // Extremes ignore NaN components; an infinite one is kept as the maximum.
  bool observe(double t, const Eigen::Ref<const Eigen::VectorXd>& x, const Eigen::Ref<const Eigen::VectorXd>& c,
               const Eigen::Ref<const Eigen::VectorXd>& u) {
    const double norm = x.norm();
    for (Eigen::Index i = 0; i < x.size(); ++i) max_abs_state_[i] = std::max(max_abs_state_[i], std::abs(x[i]));
    for (Eigen::Index i = 0; i < u.size(); ++i) peak_abs_input_[i] = std::max(peak_abs_input_[i], std::abs(u[i]));

    // NaN compares false, so a NaN norm leaves the band like a large one.
    const bool in_band = norm < settle_threshold_;
    if (in_band && !in_band_) {
      if (!seen_any_) {
        band_entry_ = t;
      } else {
        const double fraction = (prev_norm_ - settle_threshold_) / (prev_norm_ - norm);
        band_entry_ = prev_t_ + (t - prev_t_) * fraction;
      }
    }
    in_band_ = in_band;
    seen_any_ = true;
    prev_t_ = t;
    prev_norm_ = norm;
    final_state_ = x;

    const bool divergent = !(norm <= divergence_bound_) || !c.allFinite() || !u.allFinite();
    if (divergent && !divergence_time_) divergence_time_ = t;
    return !divergent;
  }

  // The trajectory part of the summary (the caller adds the counters).
  Summary finish(Termination termination) const {
    Summary s;
    s.termination = termination;
    s.final_time = prev_t_;
    s.final_state = final_state_;
    s.final_state_norm = prev_norm_;
    s.settled = seen_any_ && in_band_ && termination != Termination::kDiverged;
    if (s.settled) s.settling_time = band_entry_;
    if (termination == Termination::kDiverged) s.divergence_time = divergence_time_;
    s.peak_abs_input = peak_abs_input_;
    s.max_abs_state = max_abs_state_;
    return s;
  }

 private:
  double settle_threshold_;
  double divergence_bound_;
  bool seen_any_ = false;
  bool in_band_ = false;
  double band_entry_ = 0.0;
  double prev_t_ = 0.0;
  double prev_norm_ = 0.0;
  std::optional<double> divergence_time_;
  Eigen::VectorXd final_state_;
  Eigen::VectorXd peak_abs_input_;
  Eigen::VectorXd max_abs_state_;
};

}  // namespace lawsim

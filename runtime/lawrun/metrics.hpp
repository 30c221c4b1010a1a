// What lawrun measures about a run beyond lawsim's Summary, and the verdict it gives.
//
// Verdicts (classify()):
//   converged            reached t_end with the plant state's norm below the settle threshold,
//                        having stayed below it since the settling time
//   bounded              reached t_end without diverging, but not inside the threshold at the end
//   diverged             a state, input or controller state became non-finite, or the state's
//                        norm exceeded the divergence bound, at the time given
//   step_size_collapsed  the adaptive integrator stopped before t_end: its step size fell below
//                        roundoff, or it used up the step limit, which is set so high that only
//                        steps collapsed far below the output spacing can exhaust it (what dopri5
//                        does on a sliding-mode law whose sign() switches at every step)
//
// Chattering is measured by the total variation of each input, sum_k |u_(k+1) - u_k|, per unit
// of simulated time: how far the input travels per second. For a sampled run the sum runs over
// the law's samples, the values actually held, so that switching faster than the output rows is
// counted rather than aliased away; for a continuous run it runs over the output rows.
//
// RollWatch follows the roll angle over the output rows: its largest magnitude, and the first
// row at which it left (-pi/2, pi/2), i.e. the aircraft turned on its side.
//
// Non-finite values (a diverging run's last row) contribute nothing.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>

#include "simulation/summary.hpp"

namespace lawrun {

// pi/2: a roll angle of this magnitude or more has the aircraft on its side or upside down.
inline constexpr double kRollLimit = 1.57079632679489661923;

enum class VerdictKind { kConverged, kBounded, kDiverged, kStepSizeCollapsed };

// "converged", "bounded", "diverged", "step_size_collapsed".
const char* to_string(VerdictKind kind);

struct Verdict {
  VerdictKind kind = VerdictKind::kBounded;
  // kConverged: the settling time; kDiverged and kStepSizeCollapsed: where the run stopped.
  std::optional<double> time;
  std::string text;  // one line for tables, e.g. "diverged at t = 3.21"
};

// `last_step` is the integrator's step size just before it stopped, when known.
Verdict classify(const lawsim::Summary& summary, double t_end, std::optional<double> last_step);

class TotalVariation {
 public:
  explicit TotalVariation(Eigen::Index num_inputs);

  void add(const Eigen::Ref<const Eigen::VectorXd>& u);
  const Eigen::VectorXd& value() const { return total_; }

 private:
  bool seen_any_ = false;
  Eigen::VectorXd previous_;
  Eigen::VectorXd total_;
};

// `total` per unit of time over `span`; 0 for a span of zero length.
Eigen::VectorXd per_unit_time(const Eigen::VectorXd& total, double span);

class RollWatch {
 public:
  // `roll_index` is the state compared with (-pi/2, pi/2).
  explicit RollWatch(Eigen::Index roll_index) : roll_index_(roll_index) {}

  void observe(double t, const Eigen::Ref<const Eigen::VectorXd>& x);
  double max_abs() const { return max_abs_; }
  std::optional<double> exit_time() const { return exit_time_; }

 private:
  Eigen::Index roll_index_;
  double max_abs_ = 0.0;
  std::optional<double> exit_time_;
};

}  // namespace lawrun

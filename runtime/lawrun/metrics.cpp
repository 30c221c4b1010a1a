#include "lawrun/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace lawrun {

const char* to_string(VerdictKind kind) {
  switch (kind) {
    case VerdictKind::kConverged: return "converged";
    case VerdictKind::kBounded: return "bounded";
    case VerdictKind::kDiverged: return "diverged";
    case VerdictKind::kStepSizeCollapsed: return "step_size_collapsed";
  }
  return "unknown";
}

Verdict classify(const lawsim::Summary& summary, double t_end, std::optional<double> last_step) {
  using lawsim::Termination;
  switch (summary.termination) {
    case Termination::kDiverged:
      return {VerdictKind::kDiverged, summary.divergence_time,
              fmt::format("diverged at t = {:.3g}", summary.divergence_time.value_or(summary.final_time))};
    case Termination::kStepSizeTooSmall:
    case Termination::kStepLimit: {
      const std::string step = last_step ? fmt::format(", h ~ {:.1e}", *last_step) : std::string();
      return {VerdictKind::kStepSizeCollapsed, summary.final_time,
              fmt::format("step size collapsed at t = {:.3g}{}", summary.final_time, step)};
    }
    case Termination::kCompleted:
      break;
  }
  if (summary.settled) {
    return {VerdictKind::kConverged, summary.settling_time,
            fmt::format("converged, settles at t = {:.3g}", summary.settling_time.value_or(0.0))};
  }
  return {VerdictKind::kBounded, std::nullopt,
          fmt::format("bounded, not converged (|x({:.3g})| = {:.2g})", t_end, summary.final_state_norm)};
}

TotalVariation::TotalVariation(Eigen::Index num_inputs)
    : previous_(num_inputs), total_(Eigen::VectorXd::Zero(num_inputs)) {}

void TotalVariation::add(const Eigen::Ref<const Eigen::VectorXd>& u) {
  for (Eigen::Index i = 0; seen_any_ && i < u.size(); ++i) {
    const double step = std::abs(u[i] - previous_[i]);
    if (std::isfinite(step)) total_[i] += step;
  }
  seen_any_ = true;
  previous_ = u;
}

Eigen::VectorXd per_unit_time(const Eigen::VectorXd& total, double span) {
  return span > 0.0 ? Eigen::VectorXd(total / span) : Eigen::VectorXd::Zero(total.size());
}

void RollWatch::observe(double t, const Eigen::Ref<const Eigen::VectorXd>& x) {
  const double roll = std::abs(x[roll_index_]);
  if (!std::isfinite(roll)) return;
  max_abs_ = std::max(max_abs_, roll);
  if (!exit_time_ && roll >= kRollLimit) exit_time_ = t;
}

}  // namespace lawrun

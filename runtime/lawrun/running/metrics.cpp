#include "lawrun/running/metrics.hpp"

#include <algorithm>
#include <cmath>

namespace lawrun {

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
  if (!exit_time_ && roll >= lawsim::kAttitudeBand) exit_time_ = t;
}

}  // namespace lawrun

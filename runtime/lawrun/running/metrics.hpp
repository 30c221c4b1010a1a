// What lawrun measures about a run beyond lawsim's Summary. A run's verdict is the runtime's
// (simulation/run_class.hpp: classify()), the same words as lawsim's.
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

#include "simulation/run_class.hpp"

namespace lawrun {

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
  // `roll_index` is the state compared with (-pi/2, pi/2) (lawsim::kAttitudeBand).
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

// Actuator limits: the range each limited input can take (the spec's [limits], PlantInfo's
// limited_inputs / input_min / input_max). SaturatedPlant, passed to ClosedLoop in place of the
// plant, receives the law's command clamped to them; the input the loop records stays the law's
// command, and SummaryTracker reports per input the fraction of time the command was outside
// its range (the actuator saturated).
#pragma once

#include <algorithm>
#include <cassert>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace lawsim {

struct InputLimit {
  Eigen::Index input = 0;
  double lo = 0.0, hi = 0.0;  // lo < hi
};

using InputLimits = std::vector<InputLimit>;

// u with every limited input clamped into its range, written into `out` (u is left alone).
inline void saturate(const InputLimits& limits, const double* u, Eigen::VectorXd& out) {
  out = Eigen::Map<const Eigen::VectorXd>(u, out.size());
  for (const auto& l : limits) out[l.input] = std::clamp(out[l.input], l.lo, l.hi);
}

template <class Plant>
class SaturatedPlant {
 public:
  // `plant` in ClosedLoop's calling convention, with `num_inputs` inputs.
  SaturatedPlant(Plant plant, Eigen::Index num_inputs, InputLimits limits)
      : plant_(std::move(plant)), limits_(std::move(limits)), saturated_(num_inputs) {
    for ([[maybe_unused]] const auto& l : limits_) assert(0 <= l.input && l.input < num_inputs && l.lo < l.hi);
  }

  void operator()(const double* x, const double* u, double* x_dot) {
    saturate(limits_, u, saturated_);
    plant_(x, saturated_.data(), x_dot);
  }

 private:
  Plant plant_;
  InputLimits limits_;
  Eigen::VectorXd saturated_;
};

}  // namespace lawsim

// A plant whose actuators are offset: it receives u + bias on one of its inputs. Passed to
// ClosedLoop (simulation/closed_loop.hpp) in place of the plant, it models an unknown constant
// actuator error: the law computes u without knowing of the offset, and the input that the loop
// records (observe_input, the simulation's output rows) stays the law's command.
#pragma once

#include <cassert>
#include <utility>

#include <Eigen/Core>

namespace lawsim {

template <class Plant>
class BiasedPlant {
 public:
  // `plant` in ClosedLoop's calling convention; `input` indexes its `num_inputs` inputs.
  BiasedPlant(Plant plant, Eigen::Index num_inputs, Eigen::Index input, double bias)
      : plant_(std::move(plant)), biased_(num_inputs), input_(input), bias_(bias) {
    assert(0 <= input && input < num_inputs);
  }

  void operator()(const double* x, const double* u, double* x_dot) {
    biased_ = Eigen::Map<const Eigen::VectorXd>(u, biased_.size());
    biased_[input_] += bias_;
    plant_(x, biased_.data(), x_dot);
  }

 private:
  Plant plant_;
  Eigen::VectorXd biased_;  // u + bias, so that the caller's u is left alone
  Eigen::Index input_;
  double bias_;
};

}  // namespace lawsim

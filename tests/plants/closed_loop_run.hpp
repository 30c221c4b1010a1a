// Running a generated law on its plant from a registry entry, with parameters set by name: the
// small harness the plant-level behaviour tests share.
#pragma once

#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_bias.hpp"
#include "simulation/input_limits.hpp"
#include "simulation/simulate.hpp"

namespace lawgen_test {

// `LawInfo` is a generated registry's (each registry defines its own, so this is a template).
template <class LawInfo>
struct Run {
  const LawInfo* law = nullptr;
  std::map<std::string, double> plant_set, law_set;  // parameter overrides by name
  std::vector<double> x0, c0;                          // c0 empty: the law's defaults
  lawsim::SimOptions options;
  // Additive disturbance on the plant's state derivative, d(t, x, dx); empty for none.
  std::function<void(double, const double*, double*)> disturbance;
  // A constant offset the plant adds to one of the law's inputs (an actuator's trim error).
  int bias_input = 0;
  double bias = 0.0;
  // Saturate what the plant receives to its actuator limits (PlantInfo's, the spec's [limits]),
  // as lawsim does; the summary then counts the time each input saturated.
  bool limits = false;
};

template <class Info>
std::vector<double> params_of(const Info& info, int n, const char* const* names, const double* defaults,
                              const std::map<std::string, double>& set) {
  std::vector<double> p(defaults, defaults + n);
  for (const auto& [name, value] : set) {
    bool found = false;
    for (int i = 0; i < n; ++i)
      if (name == names[i]) {
        p[static_cast<size_t>(i)] = value;
        found = true;
      }
    if (!found) throw std::invalid_argument(std::string("no parameter ") + name + " in " + info.name);
  }
  return p;
}

template <class LawInfo>
lawsim::Summary simulate(const Run<LawInfo>& r) {
  const auto& law = *r.law;
  const auto& plant = *law.plant;
  const std::vector<double> pp = params_of(plant, plant.num_params, plant.param_names, plant.param_defaults, r.plant_set);
  const std::vector<double> lp = params_of(law, law.num_params, law.param_names, law.param_defaults, r.law_set);
  lawsim::LoopDims dims{plant.num_states, plant.num_inputs, law.num_ctrl_states};
  lawsim::SimOptions options = r.options;
  if (r.limits)
    for (int k = 0; k < plant.num_limited_inputs; ++k)
      options.limits.push_back({plant.limited_inputs[k], plant.input_min[k], plant.input_max[k]});
  // Without limits the saturation passes every input through unchanged.
  const lawsim::SaturatedPlant f(lawsim::BiasedPlant(lawsim::BoundPlant{plant.rhs, pp.data()}, plant.num_inputs, r.bias_input, r.bias),
                                 plant.num_inputs, options.limits);
  const lawsim::BoundLaw h{law.eval, lp.data()};
  Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(r.x0.data(), static_cast<Eigen::Index>(r.x0.size()));
  Eigen::VectorXd c0 = Eigen::VectorXd::Zero(law.num_ctrl_states);
  if (r.c0.empty()) law.ctrl_init(lp.data(), c0.data());
  else
    for (int i = 0; i < law.num_ctrl_states; ++i) c0(i) = r.c0[static_cast<size_t>(i)];
  if (r.disturbance) {
    auto d = [&](double t, const double* x, double* dx) { r.disturbance(t, x, dx); };
    lawsim::ClosedLoop loop(dims, f, h, d);
    return lawsim::simulate(loop, options, x0, c0);
  }
  lawsim::ClosedLoop loop(dims, f, h);
  return lawsim::simulate(loop, options, x0, c0);
}

}  // namespace lawgen_test

#include "laws/adaptive.hpp"

#include <stdexcept>

#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

bool AdaptationDesign::holds() const {
  for (const auto& r : surface_rate)
    if (!r.holds) return false;
  return rate.holds;
}

AdaptationDesign adapt(const AdaptationProblem& p) {
  if (p.states.size() != p.true_field.size()) throw std::invalid_argument("adapt: one derivative per state");
  if (p.surfaces.size() != p.targets.size() || p.surfaces.empty())
    throw std::invalid_argument("adapt: one target per surface, at least one surface");
  for (const auto& s : p.states)
    if (s.is_equal(p.estimate) || s.is_equal(p.unknown))
      throw std::invalid_argument("adapt: the unknown and its estimate are not states of the loop");

  AdaptationDesign d;
  // df/dtheta, memoized on the shared graph of the law (diff() would walk it as a tree).
  LieDerivative d_theta({p.unknown}, {ex(1)});
  std::vector<ex> sensitivity;
  for (const auto& f : p.true_field) sensitivity.push_back(d_theta(f));
  LieDerivative along_sensitivity(p.states, sensitivity);
  LieDerivative along_true(p.states, p.true_field);
  const ex error = p.unknown - p.estimate;
  ex sum_s_phi = 0, claimed = 0, sum_sq = 0;
  for (size_t i = 0; i < p.surfaces.size(); ++i) {
    const ex phi = tidy(along_sensitivity(p.surfaces[i]));
    if (contains_symbol(phi, p.unknown))
      throw std::invalid_argument("the unknown does not enter the loop affinely: d s" + std::to_string(i + 1) + "'/d " +
                                  symbol_name(p.unknown) + " still contains " + symbol_name(p.unknown));
    d.regressor.push_back(phi);
    d.surface_rate.push_back(check_identity(along_true(p.surfaces[i]), p.targets[i] + phi * error));
    sum_s_phi += p.surfaces[i] * phi;
    claimed += p.surfaces[i] * p.targets[i];
    sum_sq += GiNaC::pow(p.surfaces[i], 2);
  }
  d.estimate_rhs = p.gain * sum_s_phi;
  d.lyapunov = sum_sq / 2 + GiNaC::pow(error, 2) / (2 * p.gain);
  // V' along the loop with the estimate as a state: an independent differentiation, not the
  // algebra above rearranged.
  std::vector<ex> states = p.states, field = p.true_field;
  states.push_back(p.estimate);
  field.push_back(d.estimate_rhs);
  d.lyapunov_rate = LieDerivative(states, field)(d.lyapunov);
  d.claimed_rate = claimed;
  d.rate = check_identity(d.lyapunov_rate, d.claimed_rate);
  return d;
}

}  // namespace lawgen

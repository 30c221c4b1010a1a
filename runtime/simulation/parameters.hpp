// The constraints a spec or recipe declares on its parameters (positive = true, nonzero = true),
// and the parameters a generation folded into a law's code (fixed at their defaults), enforced on the values a run is given: the generated law table carries them with each plant and
// law (param_constraints), and lawsim and lawrun refuse a run that breaks one, before it starts.
//
// Unlike the rest of lawsim_core this needs the generated law_table.hpp on the include path: it
// is for the tools that link a registry.
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <fmt/format.h>

#include "law_table.hpp"

namespace lawsim {

namespace detail {

inline std::optional<std::string> check_constraints(const char* owner_kind, const char* owner,
                                                    const char* const* names, const double* defaults,
                                                    const lawgen_generated::ParamConstraint* constraints,
                                                    const Eigen::VectorXd& values) {
  using lawgen_generated::ParamConstraint;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values[i];
    const char* requirement = nullptr;
    switch (constraints[i]) {
      case ParamConstraint::kNone: break;
      case ParamConstraint::kPositive: requirement = v > 0.0 ? nullptr : "positive"; break;
      case ParamConstraint::kNonzero: requirement = v != 0.0 ? nullptr : "nonzero"; break;
      case ParamConstraint::kFixed:
        if (v != defaults[i]) {
          return fmt::format("parameter '{}' of {} '{}' is folded into its code at {} (lawgen generate --fold), "
                             "so the run cannot use {}: regenerate without folding it",
                             names[i], owner_kind, owner, defaults[i], v);
        }
        break;
    }
    if (requirement) {
      return fmt::format("parameter '{}' of {} '{}' must be {}, got {}", names[i], owner_kind, owner, requirement, v);
    }
  }
  return std::nullopt;
}

}  // namespace detail

// The first parameter of a run of `law` that breaks its constraint, in the plant's vector (one
// value per plant param) and then in the law's (its plant's params, then its own), described as
// "parameter 'eps' of plant 'pvtol' must be nonzero, got 0"; nothing when all hold.
inline std::optional<std::string> check_constraints(const lawgen_generated::LawInfo& law,
                                                    const Eigen::VectorXd& plant_params,
                                                    const Eigen::VectorXd& law_params) {
  const lawgen_generated::PlantInfo& plant = *law.plant;
  if (auto violation =
          detail::check_constraints("plant", plant.name, plant.param_names, plant.param_defaults,
                                    plant.param_constraints, plant_params)) {
    return violation;
  }
  return detail::check_constraints("law", law.name, law.param_names, law.param_defaults, law.param_constraints,
                                   law_params);
}

}  // namespace lawsim

// A recipe: one control design as data. It names the model the design works on, the design
// method and its settings; lawgen derives the law, checks it, and adds it to the project.
//
//   [law]           name, title, design = "backstepping"
//   [design_model]  kind = "integrator_chain", name, order, state_prefix, input
//   [backstepping]  gains = [c1, ..., cn]  (runtime parameters c1..cn with these defaults)
#pragma once

#include <string>

#include "spec/overrides.hpp"
#include "spec/project.hpp"

namespace lawgen {

void load_recipe(Project& project, const std::string& path, const std::string& label, Overrides& overrides);

}  // namespace lawgen

// A recipe: one control design as data (see examples/pvtol/recipes/). lawgen runs its derivation,
// checks every step, compares the thesis' displayed equations with what it derives, and adds the
// resulting laws to the project.
//
//   [law]          name, title; optional [thesis] makes it a comparison with the thesis
//   [model]        the model the derivation starts from: plant = "<spec's plant>", or
//                  kind = "integrator_chain", name, order, state_prefix, input
//   [parameters]   the recipe's own parameters (gains), as in a plant spec
//   [[step]]       the derivation, in order (laws/recipe_steps.hpp); the last steps choose every input
//   [thesis]       section, title, summary, symbols, [thesis.meaning], [thesis.bind], [thesis.display]
//   [source]       instead of [thesis], a named publication: cite, title, summary, symbols, and the
//                  same tables; its claims give the printed expression as `published`
//   [[claim]]      eq, what, quantity, thesis (or published), free, kind (laws/recipe.cpp)
//   [thesis_law]   the law exactly as the thesis prints it: [define], [design_model], [plant]
//
// Laws: "<model>.<name>" for a recipe without [thesis_law]; with one, "<name>_derived" (what the
// derivation gives) and "<name>_printed" (the thesis as printed), each on the model the recipe
// starts from and on its design model if it declares one.
#pragma once

#include <string>
#include <vector>

#include "spec/overrides.hpp"
#include "spec/parameters.hpp"
#include "spec/project.hpp"

namespace lawgen {

void load_recipe(Project& project, const std::string& path, const std::string& label, Overrides& overrides);

// The parameters recipe `path` declares ([parameters], with the overrides applied and validated),
// read without running its derivation; the symbols go into a scratch scope.
std::vector<Parameter> read_recipe_parameters(const std::string& path, Overrides& overrides);

}  // namespace lawgen

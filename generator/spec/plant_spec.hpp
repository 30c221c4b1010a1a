// Reads the plant part of a spec file ([plant], [parameters], [lagrangian] or [dynamics],
// [latex]) and derives its state model. See spec/project.hpp for the layout.
#pragma once

#include "model/plant.hpp"
#include "spec/overrides.hpp"
#include "spec/toml_table.hpp"
#include "symbolic/parse.hpp"

namespace lawgen {

// Consumes the plant keys of `root` (leaves [laws] to the caller).
Plant read_plant(TomlTable& root, const std::string& label, Scope& scope, Overrides& overrides);

}  // namespace lawgen

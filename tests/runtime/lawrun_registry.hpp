// The generated registry as lawrun sees it, for lawrun's tests: they run the real laws.
#pragma once

#include "lawrun/scenario/scenario.hpp"
#include "registry.hpp"

namespace lawrun_test {

inline lawrun::Registry generated_registry() {
  namespace gen = lawgen_generated;
  return {{gen::kPlants.begin(), gen::kPlants.end()},
          {gen::kLaws.begin(), gen::kLaws.end()},
          {gen::kDesignMaps.begin(), gen::kDesignMaps.end()}};
}

// The [plants] tables every test file needs: which states are displacement, velocity and roll.
inline constexpr const char* kPlantsToml = R"(
[plants.pvtol]
horizontal = ["x", "vx"]
vertical = ["y", "vy"]
roll = ["theta", "omega"]

[plants.chain6]
horizontal = ["x1", "x2"]
vertical = ["x3", "x4"]
roll = ["x5", "x6"]
)";

}  // namespace lawrun_test

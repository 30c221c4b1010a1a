// The scenario every benchmark uses, the one issue 12 measures: pvtol.flat_bs with unit gains,
// eps = 0.5, g = 9.81 (plant and law alike), from the initial condition of fig. 4.10's caption,
// (1, 0.5, 0, 0.3, 0, 0.5), read as the aircraft's state (x, vx, y, vy, theta, omega).
#pragma once

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "pvtol/laws/flat_bs.hpp"

namespace lawgen_bench {

namespace flat_bs = lawgen_generated::pvtol_flat_bs;

inline constexpr double kScenarioEnd = 20.0;  // s
inline constexpr std::array<double, flat_bs::kNumStates> kFig410Start = {1.0, 0.5, 0.0, 0.3, 0.0, 0.5};

// The law's parameter vector: the generated defaults, with the scenario's values set by name so
// that a reordering of the parameters cannot shift them.
inline std::array<double, flat_bs::kNumParams> flat_bs_params() {
  std::array<double, flat_bs::kNumParams> params;
  for (int i = 0; i < flat_bs::kNumParams; ++i) params[static_cast<std::size_t>(i)] = flat_bs::kParamDefaults[i];
  const auto set = [&](const char* name, double value) {
    for (int i = 0; i < flat_bs::kNumParams; ++i) {
      if (std::strcmp(flat_bs::kParamNames[i], name) == 0) {
        params[static_cast<std::size_t>(i)] = value;
        return;
      }
    }
    std::fprintf(stderr, "lawgen bench: flat_bs has no parameter '%s'\n", name);
    std::abort();
  };
  set("g", 9.81);
  set("eps", 0.5);
  for (const char* gain : {"c1", "c2", "c3", "c4", "d1", "d2", "d3", "d4"}) set(gain, 1.0);
  return params;
}

}  // namespace lawgen_bench

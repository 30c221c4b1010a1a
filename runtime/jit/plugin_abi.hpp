// The plugin ABI between a tool (lawsim, lawrun) and a law registry compiled into a shared object
// at run time (runtime/jit/loader.hpp): the .so is plugin_entry.cpp compiled together with a
// registry.hpp that lawgen has just generated, and exports one extern "C" function returning a
// PluginRecord. Include it after law_table.hpp (the tool's own, or the generated one in the
// plugin).
//
// The two sides are compiled against two copies of law_table.hpp (the tool's, built in; the
// plugin's, freshly generated), so the record carries the layout of PlantInfo and LawInfo as the
// plugin saw them: a field added, removed, resized or moved on one side only (a tool and a lawgen
// from different builds) is refused by name instead of read as garbage.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "law_table.hpp"

// The namespace the loader has lawgen generate into (lawgen generate --namespace), whatever the
// spec's [output] namespace: the plugin's types then have the tools' names.
#define LAWGEN_JIT_NAMESPACE lawgen_generated

namespace lawgen_jit {

// Raised whenever PluginRecord or the meaning of its fields changes.
inline constexpr std::uint32_t kAbiVersion = 1;
inline constexpr const char* kEntrySymbol = "lawgen_plugin_entry";

// sizeof, alignof and the offset of every field the tools read, of PlantInfo, LawInfo and
// DesignMapInfo, then sizeof(ParamConstraint).
using TableLayout = std::array<std::uint32_t, 43>;
inline constexpr std::size_t kLawLayoutAt = 18;  // where LawInfo's sizeof is

template <class Plant, class Law, class DesignMap, class Constraint>
constexpr TableLayout table_layout() {
#define LAWGEN_JIT_AT(type, field) static_cast<std::uint32_t>(offsetof(type, field))
  return {static_cast<std::uint32_t>(sizeof(Plant)), static_cast<std::uint32_t>(alignof(Plant)),
          LAWGEN_JIT_AT(Plant, name), LAWGEN_JIT_AT(Plant, title), LAWGEN_JIT_AT(Plant, num_states),
          LAWGEN_JIT_AT(Plant, num_inputs), LAWGEN_JIT_AT(Plant, num_params), LAWGEN_JIT_AT(Plant, state_names),
          LAWGEN_JIT_AT(Plant, input_names), LAWGEN_JIT_AT(Plant, param_names), LAWGEN_JIT_AT(Plant, param_defaults),
          LAWGEN_JIT_AT(Plant, param_constraints), LAWGEN_JIT_AT(Plant, rhs), LAWGEN_JIT_AT(Plant, num_angle_states),
          LAWGEN_JIT_AT(Plant, angle_states), LAWGEN_JIT_AT(Plant, state_units), LAWGEN_JIT_AT(Plant, input_units),
          LAWGEN_JIT_AT(Plant, param_units),
          static_cast<std::uint32_t>(sizeof(Law)), static_cast<std::uint32_t>(alignof(Law)),
          LAWGEN_JIT_AT(Law, name), LAWGEN_JIT_AT(Law, title), LAWGEN_JIT_AT(Law, plant),
          LAWGEN_JIT_AT(Law, num_ctrl_states), LAWGEN_JIT_AT(Law, num_params), LAWGEN_JIT_AT(Law, num_monitors),
          LAWGEN_JIT_AT(Law, ctrl_state_names), LAWGEN_JIT_AT(Law, ctrl_state_init), LAWGEN_JIT_AT(Law, param_names),
          LAWGEN_JIT_AT(Law, param_defaults), LAWGEN_JIT_AT(Law, param_constraints), LAWGEN_JIT_AT(Law, monitor_names),
          LAWGEN_JIT_AT(Law, eval), LAWGEN_JIT_AT(Law, monitors), LAWGEN_JIT_AT(Law, ctrl_init),
          LAWGEN_JIT_AT(Law, param_units),
          static_cast<std::uint32_t>(sizeof(DesignMap)), static_cast<std::uint32_t>(alignof(DesignMap)),
          LAWGEN_JIT_AT(DesignMap, law), LAWGEN_JIT_AT(DesignMap, true_plant), LAWGEN_JIT_AT(DesignMap, design_from_plant),
          LAWGEN_JIT_AT(DesignMap, plant_from_design),
          static_cast<std::uint32_t>(sizeof(Constraint))};
#undef LAWGEN_JIT_AT
}

inline constexpr TableLayout kTableLayout =
    table_layout<LAWGEN_JIT_NAMESPACE::PlantInfo, LAWGEN_JIT_NAMESPACE::LawInfo, LAWGEN_JIT_NAMESPACE::DesignMapInfo,
                 LAWGEN_JIT_NAMESPACE::ParamConstraint>();

// What the entry point returns: the registry's three lists (registry.hpp's kPlants, kLaws and
// kDesignMaps). abi_version comes first and stays first, so that a record of any version can be
// told apart before the rest is read.
struct PluginRecord {
  std::uint32_t abi_version;
  TableLayout layout;
  const char* fingerprint;  // the cache key the loader compiled the plugin for
  std::size_t num_plants;
  const LAWGEN_JIT_NAMESPACE::PlantInfo* const* plants;
  std::size_t num_laws;
  const LAWGEN_JIT_NAMESPACE::LawInfo* const* laws;
  std::size_t num_design_maps;
  const LAWGEN_JIT_NAMESPACE::DesignMapInfo* const* design_maps;
};

using PluginEntryFn = const PluginRecord* (*)();

}  // namespace lawgen_jit

// The one fixed source of every plugin the loader (loader.hpp) compiles: the generated registry
// and its entry point, the only symbol the shared object exports (it is compiled with
// -fvisibility=hidden, so that the plugin's copies of the generated inline tables and templates
// bind to themselves and never to a tool's own registry of the same names).
//
// The loader defines LAWGEN_PLUGIN_FINGERPRINT (a string literal: the cache key) and puts the
// generated folder on the include path.
#include <type_traits>

#include "registry.hpp"

#include "plugin_abi.hpp"

#ifndef LAWGEN_PLUGIN_FINGERPRINT
#error "LAWGEN_PLUGIN_FINGERPRINT must be defined by the loader"
#endif

extern "C" __attribute__((visibility("default"))) const lawgen_jit::PluginRecord* lawgen_plugin_entry() {
  namespace gen = LAWGEN_JIT_NAMESPACE;
  static constexpr lawgen_jit::PluginRecord record{
      lawgen_jit::kAbiVersion, lawgen_jit::kTableLayout, LAWGEN_PLUGIN_FINGERPRINT,
      gen::kPlants.size(),     gen::kPlants.data(),      gen::kLaws.size(),
      gen::kLaws.data(),       gen::kDesignMaps.size(),  gen::kDesignMaps.data()};
  return &record;
}

static_assert(std::is_same_v<decltype(&lawgen_plugin_entry), lawgen_jit::PluginEntryFn>,
              "the entry point has the type the loader calls it through");

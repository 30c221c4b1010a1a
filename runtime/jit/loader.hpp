// Simulating a law straight from a spec, with no rebuild of the tool: the loader runs the shipped
// lawgen on the spec into a private cache, compiles the generated registry with plugin_entry.cpp
// into a shared object with the system C++ compiler and loads it (dlopen), the way CasADi's JIT
// importer does. The tool then drives the laws exactly as its built-in ones: the same LawInfo.
//
// The cache, $XDG_CACHE_HOME/lawgen (else ~/.cache/lawgen, or a folder given), holds one entry per
// fingerprint of what was compiled: every file lawgen generated, the plugin sources, the compiler
// (path, size, time) and its flags. An entry is a folder <key>/ with lawgen's output in
// generated/ and the plugin in registry.so. lawgen runs every time (a changed spec, recipe or
// template changes what it generates and so the key); the compile only for a new key.
//
// Safety (docs/SECURITY.md): lawgen and the compiler run by posix_spawn with an argv, never a
// shell, and every path they get is absolute; the cache folder is created 0700 and refused,
// like an entry, when it is not the user's or is writable by group or others; an entry is built
// in a private temporary folder inside the cache and renamed into place whole, so that another
// process sees it complete or not at all; a failure leaves nothing behind but the cache folder.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "jit/plugin_abi.hpp"
#include "output/resource_path.hpp"

namespace lawgen_jit {

// Bad input or setup (a spec error, no lawgen, no compiler, an untrusted cache): one line for the
// user, exit status 2.
class JitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a tool needs beside itself: lawgen, and the folder holding plugin_entry.cpp and
// plugin_abi.hpp. Installed: <bin>/lawgen and <bin>/../share/lawgen/jit; in the build tree: the
// paths relative to the tool's folder that CMake records (lawgen_jit_tool in runtime/CMakeLists.txt).
struct JitResources {
  lawsim::ResourceSearch lawgen;
  lawsim::ResourceSearch plugin_source;
};

JitResources find_jit_resources(const std::filesystem::path& exe, const std::filesystem::path& lawgen_from_build,
                                const std::filesystem::path& plugin_source_from_build);

struct LoadOptions {
  std::filesystem::path spec;
  std::filesystem::path cache_dir;  // empty: default_cache_dir()
  std::filesystem::path lawgen;     // empty: resources.lawgen
  JitResources resources;
};

// The spec's registry (its registry.hpp's lists), valid for the rest of the process.
struct LoadedRegistry {
  std::vector<const LAWGEN_JIT_NAMESPACE::PlantInfo*> plants;
  std::vector<const LAWGEN_JIT_NAMESPACE::LawInfo*> laws;
  std::vector<const LAWGEN_JIT_NAMESPACE::DesignMapInfo*> design_maps;
  std::filesystem::path entry;  // the cache entry: generated/ (lawgen's output, report/ too) and registry.so
  bool compiled = false;        // false: the entry was in the cache
  double seconds = 0.0;         // what generating, compiling (unless cached) and loading took

  // lawgen's derivation report of the spec, in the entry (generated/report/derivation.json).
  std::filesystem::path derivation_report() const;
  // What a tool says of the load once its input is found good: "compiled SPEC (3 laws, 2.1 s):
  // ENTRY", or "cached ...".
  std::string describe(const std::filesystem::path& spec) const;
};

// $XDG_CACHE_HOME/lawgen when XDG_CACHE_HOME is an absolute path, else $HOME/.cache/lawgen.
std::filesystem::path default_cache_dir();

// The compiler the tool was built with. The loader runs $CXX if set (one program, no arguments),
// else this one if it is still there, else `c++` from $PATH.
const char* build_compiler();

// Generates, compiles (unless cached) and loads the registry of `options.spec`. Throws JitError.
LoadedRegistry load_spec(const LoadOptions& options);

}  // namespace lawgen_jit

// libFuzzer target: any bytes as a plant spec file. load_project must derive the project or throw
// SpecError (bad input) or DerivationError (an identity of the generator's own algebra failed),
// and never crash, hang or allocate without bound. The spec is written to a folder of the
// process's own, so that the recipes it may list are looked for there only.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "spec/errors.hpp"
#include "spec/project.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::filesystem::path folder = [] {
    const auto dir = std::filesystem::temp_directory_path() / ("lawgen_fuzz_spec_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
  const std::filesystem::path spec = folder / "spec.toml";
  std::ofstream(spec, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                 static_cast<std::streamsize>(size));
  try {
    (void)lawgen::load_project(spec.string(), lawgen::Overrides{});
  } catch (const lawgen::SpecError&) {
  } catch (const lawgen::DerivationError&) {
  }
  return 0;
}

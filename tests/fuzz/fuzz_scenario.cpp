// libFuzzer target: arbitrary bytes as a lawrun scenario file, parsed against the real generated
// registry. Bad input must end in lawrun::InputError (exit status 2 in lawrun); anything else
// escaping (another exception, a crash, a sanitizer report, a hang or a huge allocation) is a bug.
// Build and run: tests/fuzz/scenario/CMakeLists.txt.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "lawrun/scenario/scenario.hpp"
#include "lawrun_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lawrun::Registry registry = lawrun_test::generated_registry();
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const lawrun::ScenarioFile file = lawrun::parse_scenario_text(text, "fuzz.toml", registry);
    // What lawrun builds next from a parsed file, within the limits parsing has checked.
    (void)file.sweep_points();
  } catch (const lawrun::InputError&) {
    // The documented outcome of bad input.
  }
  return 0;
}

// libFuzzer target: any bytes as an expression of the spec language. parse_expression must give
// an expression or throw SpecError (its documented error), and never crash, hang or allocate
// without bound; anything else escaping is reported by libFuzzer as a crash.
#include <cstddef>
#include <cstdint>
#include <string>

#include "spec/errors.hpp"
#include "symbolic/parse.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const lawgen::Scope scope = [] {
    lawgen::Scope s;
    for (const char* name : {"x", "y", "theta", "eps", "u1"}) s.declare(name);
    return s;
  }();
  try {
    (void)lawgen::parse_expression(std::string(reinterpret_cast<const char*>(data), size), scope, {});
  } catch (const lawgen::SpecError&) {
  }
  return 0;
}

// Preloaded (LD_PRELOAD) into the real lawgen by check_determinism.sh. Creates GiNaC symbols
// before lawgen creates any of its own, which shifts every serial number lawgen's symbols get:
// GiNaC hashes symbols by serial, so its term order (and where it puts a sign) changes, as it
// would in a program that had created other symbols first. lawgen's output must not change.
//   LAWGEN_TEST_PRECREATE_COUNT    how many unnamed symbols to create (default 0)
//   LAWGEN_TEST_PRECREATE_SYMBOLS  space-separated names to create, in this order
// Says on stderr how many it created, so that the script can tell it was loaded.
#include <ginac/ginac.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct PrecreatedSymbols {
  std::vector<GiNaC::symbol> symbols;  // kept alive for the whole run

  PrecreatedSymbols() {
    if (const char* n = std::getenv("LAWGEN_TEST_PRECREATE_COUNT"))
      for (long i = std::strtol(n, nullptr, 10); i > 0; --i) symbols.emplace_back();
    if (const char* names = std::getenv("LAWGEN_TEST_PRECREATE_SYMBOLS")) {
      std::istringstream in(names);
      for (std::string name; in >> name;) symbols.emplace_back(name);
    }
    std::fprintf(stderr, "precreate_symbols: %zu GiNaC symbols created before lawgen's\n", symbols.size());
  }
};

// Constructed when the preloaded library is initialized: after libginac (a dependency), before
// the executable's own static initializers and main.
const PrecreatedSymbols precreated;

}  // namespace

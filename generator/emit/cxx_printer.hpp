// Prints an ExprGraph as the body of a branch-free C++ function templated on `Scalar`.
//
// What the emitted code promises, and how the printer keeps it:
//   - only <cmath>: elementary functions are called unqualified after `using std::sin;` etc., so a
//     SIMD or autodiff Scalar can supply its own overloads by argument-dependent lookup;
//   - no branches, in the object code too: sign(a) is Scalar((a > 0) - (a < 0)) (an int
//     difference of comparisons), sign_nz(a) is copysign(1, a), sat(a) is fmin(1, fmax(-1, a)).
//     GCC and clang compile these without a conditional jump at -O0 to -O3 (checked on x86-64
//     by tests/generator/object_code). Calls into libm (sin, fmin; fmin and copysign for float at -O0) are
//     allowed: a call is not a branch of the law. The one exception needs a flag: under the
//     default -fmath-errno both compilers guard an inlined sqrt with a jump to the library call
//     that sets errno for a negative argument, so branch-free object code needs -fno-math-errno
//     (implied by -ffast-math; the generated code never reads errno);
//   - literals are Scalar(...): integers as Scalar(3), dyadic rationals exactly (Scalar(0.25)),
//     others as a constant quotient Scalar(1.0/3.0) that the compiler folds;
//   - small integer powers are products (x*x*x); negative powers become divisions.
// Every operator and call printed is counted: the function's "Total ops".
#pragma once

#include <set>
#include <string>
#include <vector>

#include "emit/cse.hpp"
#include "emit/expr_graph.hpp"

namespace lawgen::emit {

struct PrintedBody {
  std::vector<std::string> temporaries;  // "const Scalar _tmp0 = ...;" without indentation
  std::vector<std::string> outputs;      // right-hand sides, in root order
  std::set<std::string> std_functions;   // names needing `using std::name;`
  std::vector<bool> symbol_used;         // per graph symbol
  long ops = 0;
};

PrintedBody print_cxx(const ExprGraph& g, const Schedule& s, const std::vector<int>& roots);

// A rational as a Scalar literal, per the rules above.
std::string cxx_literal(const GiNaC::numeric& v);

}  // namespace lawgen::emit

// Prints an ExprGraph as the body of a branch-free function, in the dialect of one target
// language: what every target shares (precedence, products and powers, the branch-free forms of
// sign, sign_nz and sat, operation counts) is here; a Dialect supplies only how the target spells
// a literal, a libm function, the scalar type and an int converted to it (cxx_printer.hpp for
// C++ templates on Scalar, c_printer.hpp for C99 double and float).
//
// What the emitted code promises, and how the printer keeps it:
//   - no branches, in the object code too: sign(a) is the int difference (a > 0) - (a < 0)
//     converted once to the scalar, sign_nz(a) is copysign(1, a), sat(a) is fmin(1, fmax(-1, a)).
//     GCC and clang compile these without a conditional jump at -O0 to -O3 (checked on x86-64
//     by tests/generator/object_code). Calls into libm (sin, fmin; fmin and copysign for float at -O0) are
//     allowed: a call is not a branch of the law. The one exception needs a flag: under the
//     default -fmath-errno both compilers guard an inlined sqrt with a jump to the library call
//     that sets errno for a negative argument, so branch-free object code needs -fno-math-errno
//     (implied by -ffast-math; the generated code never reads errno);
//   - literals are exact where a double can be: integers and dyadic rationals as decimals, others
//     as a constant quotient (1.0/3.0) that the compiler folds (Literal below);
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
  std::vector<std::string> temporaries;  // "const <scalar> _tmp0 = ...;" without indentation
  std::vector<std::string> outputs;      // right-hand sides, in root order
  std::set<std::string> std_functions;   // the libm functions called, by their double names
  std::vector<bool> symbol_used;         // per graph symbol
  long ops = 0;
};

// A rational constant as the decimal text every target starts from.
struct Literal {
  enum Kind {
    kInteger,   // text "3"
    kExact,     // a dyadic rational, text its exact decimal "0.25"
    kQuotient,  // text / denominator, both "N.0", exact doubles: the quotient is correctly rounded
    kRounded,   // text the 17-digit decimal of the nearest double
  } kind;
  std::string text, denominator;
};
Literal literal_of(const GiNaC::numeric& v);

class Dialect {
 public:
  virtual ~Dialect() = default;
  virtual std::string scalar() const = 0;                               // the type of locals
  virtual std::string literal(const GiNaC::numeric& v) const = 0;       // an atom
  virtual std::string function(const std::string& libm_name) const = 0;  // "sin" as called
  virtual std::string from_int(const std::string& int_expression) const = 0;  // an atom
  // The statement that makes a libm function callable in a body ("using std::sin;"), or "".
  virtual std::string using_declaration(const std::string& libm_name) const = 0;
  // Whether a parameter the body does not read goes unnamed (C++); C99 names it and casts it to void.
  virtual bool unnamed_parameters() const = 0;
};

// A double as the shortest decimal that reads back exactly, with a ".0" if it needs one.
std::string double_literal(double v);

PrintedBody print_body(const ExprGraph& g, const Schedule& s, const std::vector<int>& roots, const Dialect& d);

}  // namespace lawgen::emit

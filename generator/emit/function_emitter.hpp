// Turns a set of symbolic outputs into the body of one generated function: canonical graph,
// common subexpressions, printing. The function's signature is a list of pointer arguments —
// inputs (const Scalar*) whose elements are given symbols, outputs (Scalar*) whose elements are
// given expressions. Inputs are unpacked into named locals (`const Scalar theta = state[4];`) so
// that the body reads like the math; only the locals and arguments the body uses are emitted.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

namespace lawgen::emit {

struct ArrayIn {
  std::string name;
  std::vector<GiNaC::ex> symbols;  // symbols[i] is name[i]; symbol names become local names
};

struct ArrayOut {
  std::string name;
  std::vector<GiNaC::ex> values;  // name[i] = values[i]
};

struct FunctionDef {
  std::string name;
  std::vector<ArrayIn> inputs;
  std::vector<ArrayOut> outputs;
  // Inputs whose values the code holds as numbers (folded parameters, `lawgen generate --fold`):
  // symbol -> exact rational. Their array entries are not read.
  GiNaC::exmap constants = {};
};

struct EmittedFunction {
  std::string name;
  std::string parameters;         // "const Scalar* state, ..., Scalar* state_dot" (the dialect's scalar)
  std::vector<std::string> body;  // statements, unindented
  long ops = 0;                   // operators and calls, see expr_printer.hpp
  size_t temporaries = 0;
};

class Dialect;

// Throws std::invalid_argument when an output uses a symbol that is no input. Without a dialect:
// C++, templated on Scalar (cxx_printer.hpp).
EmittedFunction emit_function(const FunctionDef& def, const Dialect& dialect);
EmittedFunction emit_function(const FunctionDef& def);

}  // namespace lawgen::emit

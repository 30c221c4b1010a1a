// The identifiers a generated header declares beside its fixed ones. Index constants are made
// from spec names (kStateTheta in C++, <PREFIX>_STATE_THETA in C99); two names that become one
// identifier (x and X, a_b and aB), or a name that becomes a fixed declaration's, are refused
// with both names (a SpecError at the spec), not left to the compiler.
#pragma once

#include <map>
#include <string>
#include <utility>

namespace lawgen::emit {

// "lawgen_generated" -> "LAWGEN_GENERATED": the C99 macros' and constants' spelling.
std::string upper(std::string s);

// The identifiers one header (`header`: "law pvtol.flat_bs", from `file`) declares in one language.
class Identifiers {
 public:
  Identifiers(std::string file, std::string header) : file_(std::move(file)), header_(std::move(header)) {}

  // Declares `id` for `what` ("state 'theta'"); a SpecError when it is declared already.
  void add(const std::string& id, const std::string& what);

 private:
  std::string file_, header_;
  std::map<std::string, std::string> taken_;
};

// The fixed declarations of the templates that an index constant could spell (kStateNames is
// kState + "Names"), reserved before any index constant is added; `macro` is the header's C99
// prefix (LAWGEN_GENERATED_PVTOL_FLAT_BS).
void reserve_fixed(const std::string& macro, Identifiers& cxx, Identifiers& c);

// The C++ and C99 index constants of `name`, one of the names of `kind` ("state", "param"),
// declared in both: {kStateTheta, <macro>_STATE_THETA}. `what` names it in an error ("parameter").
std::pair<std::string, std::string> add_index_constant(const std::string& name, const std::string& kind,
                                                       const std::string& what, const std::string& macro,
                                                       Identifiers& cxx, Identifiers& c);

}  // namespace lawgen::emit

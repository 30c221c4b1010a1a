// Expression strings from spec files, read into GiNaC expressions under lawgen's rules:
//  - every name must be declared (states, inputs, parameters, recipe symbols); an undeclared name
//    is an error that names it;
//  - decimal literals are read exactly as rationals ("0.1" is 1/10, never a binary float), so that
//    derivations stay exact and printing stays canonical;
//  - sign(), sat() and the usual elementary functions are available, each with its number of
//    arguments checked; exponents are constant numbers; -x^2 is -(x^2), a^b^c is rejected;
//  - bounded, so that no input exhausts the stack, memory or time: at most 100 000 characters,
//    256 levels of nesting, literals of 100 digits and exponent +-400, powers x^(p/q) with
//    |p|, q <= 1000 and exact numeric powers of about 10 000 digits.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "spec/errors.hpp"

namespace lawgen {

// Names visible to expressions. Symbols are GiNaC realsymbols: every quantity here is real.
class Scope {
 public:
  Scope() = default;
  explicit Scope(const Scope* parent) : parent_(parent) {}

  // Declares a new real symbol; declaring a name twice in one scope is an error.
  GiNaC::realsymbol declare(const std::string& name, const std::string& latex = "");
  // Makes `name` stand for an expression (e.g. a recipe definition z5 = x5 + v).
  void define(const std::string& name, const GiNaC::ex& value);

  bool contains(const std::string& name) const;
  GiNaC::ex lookup(const std::string& name) const;  // throws std::out_of_range
  GiNaC::realsymbol symbol(const std::string& name) const;  // a declared symbol, not a definition

  // LaTeX spelling of a symbol for reports: the declared one, else a default (greek letters,
  // trailing digits as subscripts).
  std::string latex_of(const std::string& name) const;

  GiNaC::symtab table() const;  // everything visible, inner scopes shadowing outer ones

 private:
  const Scope* parent_ = nullptr;
  std::map<std::string, GiNaC::ex> names_;
  std::map<std::string, std::string> latex_;
};

// Default LaTeX for an identifier: "theta" -> "\theta", "x12" -> "x_{12}", "z_hat" -> "\hat{z}".
std::string default_latex(const std::string& name);

// True for a name usable as a symbol: a C identifier, not a C++ keyword, not a function name of
// the expression language, not reserved by the emitted code (leading underscore).
bool is_valid_symbol_name(const std::string& name, std::string* why);

// Parses `text`; errors are SpecErrors at `where`.
GiNaC::ex parse_expression(const std::string& text, const Scope& scope, const Location& where);

// Rewrites decimal literals as exact rationals: "0.25*x + 1e-3" -> "(25/100)*x + (1/1000)";
// throws std::invalid_argument for a literal beyond the bounds above.
std::string exact_decimals(const std::string& text);

}  // namespace lawgen

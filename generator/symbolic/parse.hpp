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

#include <string>

#include "spec/errors.hpp"
#include "symbolic/scope.hpp"

namespace lawgen {

// Parses `text`; errors are SpecErrors at `where`.
GiNaC::ex parse_expression(const std::string& text, const Scope& scope, const Location& where);

// Rewrites decimal literals as exact rationals: "0.25*x + 1e-3" -> "(25/100)*x + (1/1000)";
// throws std::invalid_argument for a literal beyond the bounds above.
std::string exact_decimals(const std::string& text);

}  // namespace lawgen

// Numeric evaluation of expressions at a point, visiting every distinct subexpression once.
//  - evaluate_exact: rational arithmetic, exact; for expressions without transcendental functions.
//  - evaluate_float: GiNaC/CLN floating point at a chosen number of decimal digits (default 40),
//    the reference against which generated double and float code is checked.
#pragma once

#include <ginac/ginac.h>

namespace lawgen {

// Throws std::invalid_argument if `e` holds a function or a symbol without a value.
GiNaC::numeric evaluate_exact(const GiNaC::ex& e, const GiNaC::exmap& point);

// Throws std::domain_error on division by zero or a non-real result.
GiNaC::numeric evaluate_float(const GiNaC::ex& e, const GiNaC::exmap& point, int digits = 40);

// Whether `e` contains any function call (sin, sign, ...).
bool has_functions(const GiNaC::ex& e);

}  // namespace lawgen

// The names a spec may give its symbols, and what else the expression language calls by name.
// Every symbol name becomes a C and C++ identifier in the generated code, so a valid one is an
// identifier that no keyword, called function or macro of that code can capture.
#pragma once

#include <cstddef>
#include <map>
#include <string>

namespace lawgen {

// The functions of the expression language, with their number of arguments.
const std::map<std::string, size_t>& expression_functions();

// Default LaTeX for an identifier: "theta" -> "\theta", "x12" -> "x_{12}", "z_hat" -> "\hat{z}".
std::string default_latex(const std::string& name);

// True for a name usable as a symbol: a C identifier beginning with a letter that is no keyword
// of C or C++, no function the generated code calls (the expression language's, libm's, their
// float forms), no name the generated functions declare, and no macro <cmath>/<math.h> define;
// else false with the reason in `why`.
bool is_valid_symbol_name(const std::string& name, std::string* why);

}  // namespace lawgen

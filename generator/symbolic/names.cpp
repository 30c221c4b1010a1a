#include "symbolic/names.hpp"

#include <cctype>
#include <set>

namespace lawgen {

namespace {

const std::set<std::string>& greek_letters() {
  static const std::set<std::string> names{
      "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
      "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
      "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Phi", "Psi", "Omega"};
  return names;
}

// A name becomes a C and C++ identifier in the generated code (a local, a namespace, part of a
// function name), so every name the generated code could read differently is refused.
const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names{
      // C++20 keywords and alternative tokens ([lex.key], [lex.digraph]).
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
      "catch", "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const",
      "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await", "co_return",
      "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum",
      "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int",
      "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq", "nullptr", "operator", "or",
      "or_eq", "private", "protected", "public", "register", "reinterpret_cast", "requires", "return",
      "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct", "switch",
      "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
      "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq",
      // C keywords that C++ lacks (C99 to C23; the others begin with '_', which no name may).
      "restrict", "typeof", "typeof_unqual",
      // Names the emitted code declares: the arguments and the scalar type.
      "Scalar", "std", "state", "input", "params", "ctrl", "ctrl_dot", "state_dot", "monitor", "out", "coeffs",
      "plant_state", "plant_params", "design_state",
      // Macros that <cmath> (GCC's and clang's C++17) and <math.h> (C99 and GNU C11) define, or the
      // compilers predefine, apart from the families refused by prefix (reserved_name_prefixes):
      // a local of such a name would be rewritten by the preprocessor.
      "BIG_ENDIAN", "BYTE_ORDER", "EXIT_FAILURE", "EXIT_SUCCESS", "FD_CLR", "FD_ISSET", "FD_SET",
      "FD_SETSIZE", "FD_ZERO", "INFINITY", "LITTLE_ENDIAN", "MATH_ERREXCEPT", "MATH_ERRNO", "MAXFLOAT",
      "MB_CUR_MAX", "NAN", "NFDBITS", "NULL", "PDP_ENDIAN", "RAND_MAX", "WCONTINUED", "WEXITED",
      "WEXITSTATUS", "WIFCONTINUED", "WIFEXITED", "WIFSIGNALED", "WIFSTOPPED", "WNOHANG", "WNOWAIT",
      "WSTOPPED", "WSTOPSIG", "WTERMSIG", "WUNTRACED", "alloca", "be16toh", "be32toh", "be64toh",
      "fpclassify", "htobe16", "htobe32", "htobe64", "htole16", "htole32", "htole64", "isfinite",
      "isgreater", "isgreaterequal", "isinf", "isless", "islessequal", "islessgreater", "isnan",
      "isnormal", "issubnormal", "isunordered", "le16toh", "le32toh", "le64toh", "linux", "math_errhandling",
      "signbit", "unix", "i386", "errno", "assert",
      // GiNaC's constants and its derivative operator.
      "Pi", "Euler", "Catalan", "I", "D"};
  return names;
}

// libm's functions the emitted code calls besides the expression language's own (sign_nz is
// copysign, sat is fmin/fmax, abs is fabs).
constexpr const char* kEmittedLibm[] = {"copysign", "fmin", "fmax", "fabs"};

// A function name the generated code may call: the expression language's and kEmittedLibm, each
// also in the float form C calls (sinf, copysignf, ...).
bool is_called_function(const std::string& name) {
  auto called = [](const std::string& f) {
    if (expression_functions().count(f)) return true;
    for (const char* libm : kEmittedLibm)
      if (f == libm) return true;
    return false;
  };
  return called(name) || (name.size() > 1 && name.back() == 'f' && called(name.substr(0, name.size() - 1)));
}

// Macro families of <math.h> (M_PI, FP_NAN, HUGE_VALF, SNANF, ...) and lawgen's own macros
// (LAWGEN_GENERATED_..._H guards, LAWGEN_GENERATED_C_API).
constexpr const char* kReservedPrefixes[] = {"M_", "FP_", "HUGE_VAL", "SNAN", "LAWGEN_"};

}  // namespace

const std::map<std::string, size_t>& expression_functions() {
  static const std::map<std::string, size_t> arity{
      {"sin", 1},  {"cos", 1},  {"tan", 1},  {"exp", 1},  {"log", 1},  {"sqrt", 1},  {"abs", 1},
      {"sign", 1}, {"sat", 1},  {"atan", 1}, {"tanh", 1}, {"sinh", 1}, {"cosh", 1},  {"asin", 1},
      {"acos", 1}, {"sign_nz", 1}, {"atan2", 2}, {"pow", 2}};
  return arity;
}

std::string default_latex(const std::string& name) {
  // Split "base[_]digits" and "base_suffix".
  std::string base = name, sub;
  auto us = name.find('_');
  if (us != std::string::npos && us > 0 && us + 1 < name.size()) {
    base = name.substr(0, us);
    sub = name.substr(us + 1);
  } else {
    size_t i = name.size();
    while (i > 0 && std::isdigit(static_cast<unsigned char>(name[i - 1]))) --i;
    if (i > 0 && i < name.size()) {
      base = name.substr(0, i);
      sub = name.substr(i);
    }
  }
  auto spell = [](const std::string& s) {
    if (s == "eps") return std::string("\\epsilon");
    if (greek_letters().count(s)) return "\\" + s;
    return s.size() > 1 ? "\\mathrm{" + s + "}" : s;
  };
  if (sub == "hat") return "\\hat{" + spell(base) + "}";
  if (sub == "tilde") return "\\tilde{" + spell(base) + "}";
  if (sub == "dot") return "\\dot{" + spell(base) + "}";
  if (sub == "ddot") return "\\ddot{" + spell(base) + "}";
  if (sub.empty()) return spell(base);
  return spell(base) + "_{" + (sub.size() > 1 && !std::isdigit(static_cast<unsigned char>(sub[0]))
                                   ? spell(sub)
                                   : sub) +
         "}";
}

bool is_valid_symbol_name(const std::string& name, std::string* why) {
  auto fail = [&](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (name.empty()) return fail("empty name");
  if (!(std::isalpha(static_cast<unsigned char>(name[0])))) return fail("must start with a letter");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
      return fail("may contain only letters, digits and '_'");
  if (reserved_names().count(name) || is_called_function(name))
    return fail("'" + name + "' is reserved (a keyword, a function or a macro of the generated code's C/C++)");
  for (const char* prefix : kReservedPrefixes)
    if (name.rfind(prefix, 0) == 0)
      return fail("names beginning with '" + std::string(prefix) + "' are reserved (macros of <math.h> or lawgen)");
  return true;
}

}  // namespace lawgen

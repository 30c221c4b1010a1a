#include "symbolic/parse.hpp"

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "symbolic/functions.hpp"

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
      // Names the emitted code declares or calls besides the expression language's functions: the
      // arguments, the scalar type, libm's functions and their float forms (C calls sinf, ...).
      "Scalar", "std", "state", "input", "params", "ctrl", "ctrl_dot", "state_dot", "monitor", "out",
      "copysign", "fmin", "fmax", "fabs", "sinf", "cosf", "tanf", "expf", "logf", "sqrtf", "atanf",
      "atan2f", "tanhf", "sinhf", "coshf", "asinf", "acosf", "powf", "copysignf", "fminf", "fmaxf",
      "fabsf",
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
      // Functions and constants of the expression language.
      "sin", "cos", "tan", "exp", "log", "sqrt", "abs", "sign", "sat", "atan", "atan2", "tanh",
      "sinh", "cosh", "asin", "acos", "pow", "sign_nz", "Pi", "Euler", "Catalan", "I", "D"};
  return names;
}

// Macro families of <math.h> (M_PI, FP_NAN, HUGE_VALF, SNANF, ...) and lawgen's own macros
// (LAWGEN_GENERATED_..._H guards, LAWGEN_GENERATED_C_API).
constexpr const char* kReservedPrefixes[] = {"M_", "FP_", "HUGE_VAL", "SNAN", "LAWGEN_"};

}  // namespace

GiNaC::realsymbol Scope::declare(const std::string& name, const std::string& latex) {
  if (names_.count(name)) throw std::invalid_argument("symbol '" + name + "' declared twice");
  GiNaC::realsymbol s(name, latex.empty() ? default_latex(name) : latex);
  names_[name] = s;
  if (!latex.empty()) latex_[name] = latex;
  return s;
}

void Scope::define(const std::string& name, const GiNaC::ex& value) {
  if (names_.count(name)) throw std::invalid_argument("name '" + name + "' defined twice");
  names_[name] = value;
}

bool Scope::contains(const std::string& name) const {
  return names_.count(name) || (parent_ && parent_->contains(name));
}

GiNaC::ex Scope::lookup(const std::string& name) const {
  auto it = names_.find(name);
  if (it != names_.end()) return it->second;
  if (parent_) return parent_->lookup(name);
  throw std::out_of_range("unknown name '" + name + "'");
}

GiNaC::realsymbol Scope::symbol(const std::string& name) const {
  const GiNaC::ex e = lookup(name);
  if (!GiNaC::is_a<GiNaC::realsymbol>(e)) throw std::out_of_range("'" + name + "' is not a symbol");
  return GiNaC::ex_to<GiNaC::realsymbol>(e);
}

std::string Scope::latex_of(const std::string& name) const {
  auto it = latex_.find(name);
  if (it != latex_.end()) return it->second;
  if (parent_ && parent_->contains(name)) return parent_->latex_of(name);
  return default_latex(name);
}

GiNaC::symtab Scope::table() const {
  GiNaC::symtab t = parent_ ? parent_->table() : GiNaC::symtab{};
  for (const auto& [name, value] : names_) t[name] = value;
  return t;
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
  if (reserved_names().count(name))
    return fail("'" + name + "' is reserved (a keyword, a function or a macro of the generated code's C/C++)");
  for (const char* prefix : kReservedPrefixes)
    if (name.rfind(prefix, 0) == 0)
      return fail("names beginning with '" + std::string(prefix) + "' are reserved (macros of <math.h> or lawgen)");
  return true;
}

namespace {

// Bounds on what one expression may ask of the generator, so that no input exhausts its stack,
// memory or time: an exact 2^(10^10) alone would take over a gigabyte.
constexpr size_t kMaxExpressionChars = 100000;
constexpr int kMaxNesting = 256;          // parentheses, function calls, exponents
constexpr size_t kMaxLiteralDigits = 100;
constexpr long kMaxLiteralExponent = 400;  // |e| of 1.5e-3
constexpr long kMaxPowerExponent = 1000;   // |p| and q of x^(p/q)
constexpr long kMaxNumberBits = 32768;     // an exact power of numbers: about 10 000 digits

// Text for a message: long input is cut, so that an error never repeats a megabyte back.
std::string excerpt(const std::string& text) {
  constexpr size_t kShown = 60;
  if (text.size() <= kShown) return text;
  return text.substr(0, kShown) + "... (" + std::to_string(text.size()) + " characters)";
}

// A decimal literal as read: its value is digits * 10^shift, exactly.
struct Literal {
  std::string digits;
  long shift = 0;
  bool decimal = false;  // has a point or an exponent
};

// Reads the literal at text[i] (a digit, or '.' before a digit) and moves i past it. A literal
// beyond the bounds is a std::invalid_argument naming it.
Literal read_literal(const std::string& text, size_t& i) {
  const size_t n = text.size(), start = i;
  auto digit = [&](size_t k) { return k < n && std::isdigit(static_cast<unsigned char>(text[k])); };
  auto sign_at = [&](size_t k) { return k < n && (text[k] == '+' || text[k] == '-'); };
  Literal lit;
  std::string frac;
  while (digit(i)) lit.digits += text[i++];
  if (i < n && text[i] == '.') {
    lit.decimal = true;
    ++i;
    while (digit(i)) frac += text[i++];
  }
  long exp10 = 0;
  if (i < n && (text[i] == 'e' || text[i] == 'E') && (digit(i + 1) || (sign_at(i + 1) && digit(i + 2)))) {
    lit.decimal = true;
    ++i;
    const bool negative = text[i] == '-';
    if (sign_at(i)) ++i;
    // The exponent may have any number of digits; stop accumulating once it is out of bounds.
    for (; digit(i); ++i)
      if (exp10 <= kMaxLiteralExponent) exp10 = exp10 * 10 + (text[i] - '0');
    if (negative) exp10 = -exp10;
  }
  const std::string spelled = excerpt(text.substr(start, i - start));
  if (lit.digits.size() + frac.size() > kMaxLiteralDigits)
    throw std::invalid_argument("number '" + spelled + "' has more than " + std::to_string(kMaxLiteralDigits) +
                                " digits");
  if (exp10 > kMaxLiteralExponent || exp10 < -kMaxLiteralExponent)
    throw std::invalid_argument("number '" + spelled + "' has an exponent beyond +-" +
                                std::to_string(kMaxLiteralExponent));
  lit.digits += frac;
  lit.digits.erase(0, std::min(lit.digits.find_first_not_of('0'), lit.digits.size() - 1));  // "025" -> "25"
  if (lit.digits.empty()) lit.digits = "0";
  lit.shift = exp10 - static_cast<long>(frac.size());
  return lit;
}

// The functions of the expression language and their number of arguments.
const std::map<std::string, size_t>& function_arity() {
  static const std::map<std::string, size_t> arity{
      {"sin", 1},  {"cos", 1},  {"tan", 1},  {"exp", 1},  {"log", 1},  {"sqrt", 1},  {"abs", 1},
      {"sign", 1}, {"sat", 1},  {"atan", 1}, {"tanh", 1}, {"sinh", 1}, {"cosh", 1},  {"asin", 1},
      {"acos", 1}, {"sign_nz", 1}, {"atan2", 2}, {"pow", 2}};
  return arity;
}

// Recursive descent over the expression language, building GiNaC expressions directly:
//   sum     := product (('+' | '-') product)*
//   product := signed (('*' | '/') signed)*
//   signed  := ('+' | '-')* power                  -x^2 is -(x^2), a*-b is a*(-b)
//   power   := primary ('^' ('+' | '-')* primary)?  a^b^c is rejected as ambiguous
//   primary := number | name | function '(' sum (',' sum)* ')' | '(' sum ')'
// Every recursion passes through `signed`, which bounds the nesting.
class ExpressionReader {
 public:
  ExpressionReader(const std::string& text, const Scope& scope, const Location& where)
      : text_(text), scope_(scope), where_(where) {}

  GiNaC::ex read() {
    const GiNaC::ex e = sum();
    skip_space();
    if (pos_ < text_.size()) fail(pos_, "unexpected " + describe(pos_));
    return e;
  }

 private:
  GiNaC::ex sum() {
    GiNaC::exvector terms{product()};
    for (skip_space(); pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-'); skip_space()) {
      const bool minus = text_[pos_++] == '-';
      const GiNaC::ex t = product();
      terms.push_back(minus ? -t : t);
    }
    return terms.size() == 1 ? terms.front() : GiNaC::ex(GiNaC::add(terms));
  }

  GiNaC::ex product() {
    GiNaC::exvector factors{signed_power()};
    for (skip_space(); pos_ < text_.size() && (text_[pos_] == '*' || text_[pos_] == '/'); skip_space()) {
      const size_t at = pos_;
      const bool divide = text_[pos_++] == '/';
      const GiNaC::ex f = signed_power();
      // Checked here: GiNaC's pow() leaks the power it allocated when its evaluation throws.
      if (divide && f.is_zero()) fail(at, "division by zero");
      factors.push_back(divide ? GiNaC::pow(f, -1) : f);
    }
    return factors.size() == 1 ? factors.front() : GiNaC::ex(GiNaC::mul(factors));
  }

  GiNaC::ex signed_power() {
    if (++depth_ > kMaxNesting)
      fail(pos_, "nested more than " + std::to_string(kMaxNesting) + " levels deep");
    const bool negative = read_signs();
    const GiNaC::ex e = power();
    --depth_;
    return negative ? -e : e;
  }

  GiNaC::ex power() {
    const GiNaC::ex base = primary();
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != '^') return base;
    const size_t at = pos_++;
    const bool negative = read_signs();
    GiNaC::ex exponent = primary();
    if (negative) exponent = -exponent;
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == '^') fail(pos_, "a^b^c is ambiguous: write (a^b)^c or a^(b^c)");
    return raise(base, exponent, at);
  }

  // base^exponent with a constant exponent of bounded size, and a bounded result when both are
  // numbers (GiNaC computes numeric powers exactly, at once).
  GiNaC::ex raise(const GiNaC::ex& base, const GiNaC::ex& exponent, size_t at) const {
    if (!GiNaC::is_a<GiNaC::numeric>(exponent) || !GiNaC::ex_to<GiNaC::numeric>(exponent).is_rational())
      fail(at, "the exponent must be a constant number");
    const GiNaC::numeric& p = GiNaC::ex_to<GiNaC::numeric>(exponent);
    const GiNaC::numeric bound(kMaxPowerExponent);
    if (GiNaC::abs(p.numer()) > bound || p.denom() > bound)
      fail(at, "the exponent " + excerpt(number_text(p)) + " is too large (at most " +
                   std::to_string(kMaxPowerExponent) + " in magnitude)");
    if (GiNaC::is_a<GiNaC::numeric>(base)) {
      const GiNaC::numeric& b = GiNaC::ex_to<GiNaC::numeric>(base);
      // Checked here, as in product(): GiNaC's pow() would throw and leak.
      if (b.is_zero() && p.is_negative()) fail(at, "division by zero");
      if (b.is_zero() && p.is_zero()) fail(at, "0^0 is undefined");
      if (b.is_rational()) {
        const long bits = static_cast<long>(b.numer().int_length() + b.denom().int_length());
        if (bits * GiNaC::abs(p.numer()).to_long() > kMaxNumberBits * p.denom().to_long())
          fail(at, "the exact power of numbers would have more than about " +
                       std::to_string(kMaxNumberBits * 3 / 10) + " digits");
      }
    }
    return GiNaC::pow(base, exponent);
  }

  GiNaC::ex primary() {
    skip_space();
    if (pos_ >= text_.size()) fail(pos_, "unexpected end of the expression");
    const char c = text_[pos_];
    const auto digit = [&](size_t k) {
      return k < text_.size() && std::isdigit(static_cast<unsigned char>(text_[k]));
    };
    if (digit(pos_) || (c == '.' && digit(pos_ + 1))) {
      const size_t at = pos_;
      try {
        const Literal lit = read_literal(text_, pos_);
        return GiNaC::numeric(lit.digits.c_str()) * GiNaC::numeric(10).power(lit.shift);
      } catch (const std::invalid_argument& e) {
        fail(at, e.what());
      }
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t at = pos_;
      while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_'))
        ++pos_;
      const std::string name = text_.substr(at, pos_ - at);
      skip_space();
      if (pos_ < text_.size() && text_[pos_] == '(') return call(name, at);
      if (function_arity().count(name)) fail(at, "'" + name + "' is a function: write " + name + "(...)");
      if (!scope_.contains(name))
        throw SpecError(where_, "undeclared symbol '" + excerpt(name) + "' in expression '" + excerpt(text_) + "'");
      return scope_.lookup(name);
    }
    if (c == '(') {
      ++pos_;
      const GiNaC::ex e = sum();
      expect(')');
      return e;
    }
    if (c == '{' || c == '[')
      fail(pos_, std::string("'") + c + "': lists and matrices are not part of the expression language");
    fail(pos_, "unexpected " + describe(pos_));
  }

  GiNaC::ex call(const std::string& name, size_t at) {
    const auto known = function_arity().find(name);
    if (known == function_arity().end())
      fail(at, scope_.contains(name) ? "'" + excerpt(name) + "' is not a function"
                                     : "unknown function '" + excerpt(name) + "'");
    ++pos_;  // '('
    GiNaC::exvector args;
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == ')') {
      ++pos_;
    } else {
      args.push_back(sum());
      for (skip_space(); pos_ < text_.size() && text_[pos_] == ','; skip_space()) {
        ++pos_;
        args.push_back(sum());
      }
      expect(')');
    }
    if (args.size() != known->second)
      fail(at, "function '" + name + "' takes " + std::to_string(known->second) +
                   (known->second == 1 ? " argument" : " arguments") + ", got " + std::to_string(args.size()));
    const GiNaC::ex& x = args[0];
    if (name == "sin") return GiNaC::sin(x);
    if (name == "cos") return GiNaC::cos(x);
    if (name == "tan") return GiNaC::tan(x);
    if (name == "exp") return GiNaC::exp(x);
    if (name == "log") return GiNaC::log(x);
    if (name == "sqrt") return GiNaC::sqrt(x);
    if (name == "abs") return GiNaC::abs(x);
    if (name == "sign") return sign(x);
    if (name == "sat") return sat(x);
    if (name == "atan") return GiNaC::atan(x);
    if (name == "tanh") return GiNaC::tanh(x);
    if (name == "sinh") return GiNaC::sinh(x);
    if (name == "cosh") return GiNaC::cosh(x);
    if (name == "asin") return GiNaC::asin(x);
    if (name == "acos") return GiNaC::acos(x);
    if (name == "sign_nz") return sign_nz(x);
    if (name == "atan2") return GiNaC::atan2(x, args[1]);
    return raise(x, args[1], at);  // pow
  }

  bool read_signs() {
    bool negative = false;
    for (skip_space(); pos_ < text_.size() && (text_[pos_] == '+' || text_[pos_] == '-'); skip_space())
      negative ^= text_[pos_++] == '-';
    return negative;
  }

  void expect(char c) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != c) fail(pos_, std::string("expected '") + c + "', found " + describe(pos_));
    ++pos_;
  }

  void skip_space() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r' || text_[pos_] == '\n'))
      ++pos_;
  }

  std::string describe(size_t at) const {
    if (at >= text_.size()) return "the end of the expression";
    const unsigned char c = static_cast<unsigned char>(text_[at]);
    if (std::isprint(c)) return std::string("'") + text_[at] + "'";
    static const char* hex = "0123456789abcdef";
    return std::string("byte 0x") + hex[c >> 4] + hex[c & 15];
  }

  static std::string number_text(const GiNaC::numeric& n) {
    std::ostringstream os;
    os << n;
    return os.str();
  }

  [[noreturn]] void fail(size_t at, const std::string& problem) const {
    throw SpecError(where_, "cannot parse expression '" + excerpt(text_) + "': " + problem + " (at character " +
                                std::to_string(at + 1) + ")");
  }

  const std::string& text_;
  const Scope& scope_;
  const Location& where_;
  size_t pos_ = 0;
  int depth_ = 0;
};

}  // namespace

std::string exact_decimals(const std::string& text) {
  std::string out;
  size_t i = 0;
  const size_t n = text.size();
  auto digit = [&](size_t k) { return k < n && std::isdigit(static_cast<unsigned char>(text[k])); };
  while (i < n) {
    const char c = text[i];
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {  // identifier: copy whole
      while (i < n && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '_')) out += text[i++];
      continue;
    }
    if (digit(i) || (c == '.' && digit(i + 1))) {
      const Literal lit = read_literal(text, i);
      if (!lit.decimal) {
        out += lit.digits;
        continue;
      }
      std::string num = lit.digits, den = "1";
      if (lit.shift >= 0) num += std::string(static_cast<size_t>(lit.shift), '0');
      else den += std::string(static_cast<size_t>(-lit.shift), '0');
      out += "(" + num + "/" + den + ")";
      continue;
    }
    out += c;
    ++i;
  }
  return out;
}

GiNaC::ex parse_expression(const std::string& text, const Scope& scope, const Location& where) {
  ensure_functions_registered();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw SpecError(where, "empty expression");
  if (text.size() > kMaxExpressionChars)
    throw SpecError(where, "expression of " + std::to_string(text.size()) + " characters is too long (at most " +
                               std::to_string(kMaxExpressionChars) + ")");
  GiNaC::ex e;
  try {
    e = ExpressionReader(text, scope, where).read();
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& err) {  // GiNaC's own evaluation: a pole, a domain error
    throw SpecError(where, "cannot evaluate expression '" + excerpt(text) + "': " + err.what());
  }
  // Reject what the expression language does not have: complex numbers (sqrt(-1) evaluates to I).
  for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
    if (GiNaC::is_a<GiNaC::numeric>(*it) && !GiNaC::ex_to<GiNaC::numeric>(*it).is_real())
      throw SpecError(where, "expression '" + excerpt(text) + "' is not real");
  return e;
}

}  // namespace lawgen

#include "symbolic/parse.hpp"

#include <cctype>
#include <map>
#include <sstream>
#include <stdexcept>

#include "symbolic/functions.hpp"
#include "symbolic/names.hpp"

namespace lawgen {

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
      if (expression_functions().count(name)) fail(at, "'" + name + "' is a function: write " + name + "(...)");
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
    const auto known = expression_functions().find(name);
    if (known == expression_functions().end())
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

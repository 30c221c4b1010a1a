#include "symbolic/parse.hpp"

#include <cctype>
#include <set>
#include <sstream>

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

const std::set<std::string>& reserved_names() {
  static const std::set<std::string> names{
      // C and C++ keywords and names the emitted code uses.
      "alignas", "alignof", "and", "asm", "auto", "bool", "break", "case", "catch", "char",
      "class", "const", "constexpr", "continue", "decltype", "default", "delete", "do", "double",
      "else", "enum", "explicit", "export", "extern", "false", "float", "for", "friend", "goto",
      "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "nullptr",
      "operator", "or", "private", "protected", "public", "register", "return", "short",
      "signed", "sizeof", "static", "struct", "switch", "template", "this", "throw", "true", "try",
      "typedef", "typename", "union", "unsigned", "using", "virtual", "void", "volatile", "while",
      "xor", "Scalar", "std", "state", "input", "params", "ctrl", "ctrl_dot", "state_dot", "monitor",
      "out",
      // Functions and constants of the expression language.
      "sin", "cos", "tan", "exp", "log", "sqrt", "abs", "sign", "sat", "atan", "atan2", "tanh",
      "sinh", "cosh", "asin", "acos", "pow", "sign_nz", "Pi", "Euler", "Catalan", "I", "D"};
  return names;
}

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
  if (reserved_names().count(name)) return fail("'" + name + "' is reserved (keyword or function name)");
  return true;
}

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
      std::string mant_int, mant_frac;
      while (digit(i)) mant_int += text[i++];
      bool decimal = false;
      if (i < n && text[i] == '.') {
        decimal = true;
        ++i;
        while (digit(i)) mant_frac += text[i++];
      }
      long exp10 = 0;
      if (i < n && (text[i] == 'e' || text[i] == 'E') &&
          (digit(i + 1) || ((text[i + 1] == '+' || text[i + 1] == '-') && digit(i + 2)))) {
        decimal = true;
        ++i;
        int sgn = 1;
        if (text[i] == '+' || text[i] == '-') sgn = text[i++] == '-' ? -1 : 1;
        std::string e;
        while (digit(i)) e += text[i++];
        exp10 = sgn * std::stol(e);
      }
      if (!decimal) {
        out += mant_int;
        continue;
      }
      // value = (int.frac) * 10^exp10 = digits * 10^(exp10 - len(frac))
      std::string digits = mant_int + mant_frac;
      digits.erase(0, std::min(digits.find_first_not_of('0'), digits.size() - 1));  // "025" -> "25"
      if (digits.empty()) digits = "0";
      long shift = exp10 - static_cast<long>(mant_frac.size());
      std::string num = digits, den = "1";
      if (shift >= 0) num += std::string(static_cast<size_t>(shift), '0');
      else den += std::string(static_cast<size_t>(-shift), '0');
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
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw SpecError(where, "empty expression");
  GiNaC::parser reader(scope.table());
  reader.strict = true;
  try {
    GiNaC::ex e = reader(exact_decimals(text));
    // Reject what the expression language does not have: complex numbers and formal derivatives.
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it) {
      if (GiNaC::is_a<GiNaC::numeric>(*it) && !GiNaC::ex_to<GiNaC::numeric>(*it).is_real())
        throw SpecError(where, "expression '" + text + "' is not real");
      if (GiNaC::is_a<GiNaC::fderivative>(*it))
        throw SpecError(where, "expression '" + text + "' uses a formal derivative D[]");
    }
    return e;
  } catch (const SpecError&) {
    throw;
  } catch (const std::exception& err) {
    std::string msg = err.what();
    const std::string marker = "find_or_insert_symbol: symbol \"";
    auto pos = msg.find(marker);
    if (pos != std::string::npos) {
      auto end = msg.find('"', pos + marker.size());
      throw SpecError(where, "undeclared symbol '" + msg.substr(pos + marker.size(), end - pos - marker.size()) +
                                 "' in expression '" + text + "'");
    }
    // GiNaC's messages end with a source-location line of its own; keep the first line.
    msg = msg.substr(0, msg.find('\n'));
    const std::string prefix = "GiNaC: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    throw SpecError(where, "cannot parse expression '" + text + "': " + msg);
  }
}

}  // namespace lawgen

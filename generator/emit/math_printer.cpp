#include "emit/math_printer.hpp"

#include "emit/escape.hpp"
#include "symbolic/traverse.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace lawgen::emit {

using GiNaC::numeric;

namespace {

enum Prec { kSum = 1, kProduct = 2, kPower = 3, kAtom = 4 };

struct Text {
  std::string s;
  int prec;
};

std::string num_text(const numeric& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

class MathPrinter {
 public:
  MathPrinter(const ExprGraph& g, const std::vector<std::string>& spelling, MathStyle style)
      : g_(g), spelling_(spelling), latex_(style == MathStyle::Latex) {}

  Text print(int id) {
    const Node& n = g_.node(id);
    switch (n.kind) {
      case NodeKind::Number: return number(n.value);
      case NodeKind::Symbol: return {spelling_.at(static_cast<size_t>(n.symbol)), kAtom};
      case NodeKind::Add: return add(n);
      case NodeKind::Mul: {
        Text t = product(n, GiNaC::abs(n.value));
        if (n.value.is_negative()) return {"-" + paren(t, kProduct).s, kSum};
        return t;
      }
      case NodeKind::Pow: return power(n.args[0], n.value);
      case NodeKind::Call: return call(n);
    }
    throw std::logic_error("print_math: unknown node kind");
  }

 private:
  Text paren(const Text& t, int need) const {
    if (t.prec >= need) return t;
    return {latex_ ? "\\left(" + t.s + "\\right)" : "(" + t.s + ")", kAtom};
  }

  Text number(const numeric& v) const {
    if (v.is_integer()) return {num_text(v), v.is_negative() ? kSum : kAtom};
    if (latex_) {
      const std::string f = "\\frac{" + num_text(GiNaC::abs(v.numer())) + "}{" + num_text(v.denom()) + "}";
      return {v.is_negative() ? "-" + f : f, v.is_negative() ? kSum : kAtom};
    }
    return {num_text(v), kProduct};
  }

  Text add(const Node& n) {
    std::string s;
    bool first = true;
    auto append = [&](bool negative, const Text& t) {
      if (first) s = negative ? "-" + paren(t, kProduct).s : t.s;
      else s += (negative ? " - " : " + ") + paren(t, kProduct).s;
      first = false;
    };
    for (int a : n.args) {
      const Node& t = g_.node(a);
      if (t.kind == NodeKind::Mul && t.value.is_negative()) append(true, product(t, -t.value));
      else append(false, print(a));
    }
    if (!n.value.is_zero()) append(n.value.is_negative(), number(GiNaC::abs(n.value)));
    return {s, kSum};
  }

  Text product(const Node& n, const numeric& coeff) {
    std::vector<Text> num, den;
    for (int a : n.args) {
      const Node& f = g_.node(a);
      if (f.kind == NodeKind::Pow && f.value.is_negative()) den.push_back(power(f.args[0], -f.value));
      else num.push_back(print(a));
    }
    const numeric cn = coeff.numer(), cd = coeff.denom();
    if (latex_) {
      auto join = [&](const numeric& c, const std::vector<Text>& fs) {
        std::string s = c == 1 && !fs.empty() ? "" : num_text(c);  // \frac{x^2}{2}, not \frac{1 x^2}{2}
        // A lone factor of a \frac needs no parentheses; several are a product.
        const bool lone = s.empty() && fs.size() == 1;
        for (const Text& f : fs)
          s += (s.empty() ? "" : (s.back() >= '0' && s.back() <= '9' && f.s[0] >= '0' && f.s[0] <= '9' ? " \\cdot " : " ")) +
               (lone ? f.s : paren(f, kPower).s);
        return s;
      };
      if (den.empty() && cd == 1) return {join(cn, num), kProduct};
      return {"\\frac{" + join(cn, num) + "}{" + join(cd, den) + "}", kAtom};
    }
    std::string s = cn == 1 && !num.empty() ? "" : num_text(cn);
    for (const Text& f : num) s += (s.empty() ? "" : "*") + paren(f, kPower).s;
    std::vector<Text> d = den;
    if (cd != 1) d.insert(d.begin(), Text{num_text(cd), kAtom});
    if (!d.empty()) {
      std::string ds;
      for (const Text& f : d) ds += (ds.empty() ? "" : "*") + paren(f, kPower).s;
      s += "/" + (d.size() > 1 ? "(" + ds + ")" : ds);
    }
    return {s, kProduct};
  }

  Text power(int base, const numeric& e) {
    if (e == 1) return print(base);
    const Text b = print(base);
    if (latex_) {
      if (e == numeric(1, 2)) return {"\\sqrt{" + b.s + "}", kAtom};
      if (e.is_negative()) {
        const Text pos = power(base, -e);
        return {"\\frac{1}{" + pos.s + "}", kAtom};
      }
      const std::string ex = e.is_integer() ? num_text(e) : "\\frac{" + num_text(e.numer()) + "}{" + num_text(e.denom()) + "}";
      // A function call keeps its parentheses: sin(theta)^2 is \sin\left(\theta\right)^{2}.
      return {paren(b, kAtom).s + "^{" + ex + "}", kPower};
    }
    const std::string ex = e.is_integer() && e.is_positive() ? num_text(e) : "(" + num_text(e) + ")";
    return {paren(b, kAtom).s + "^" + ex, kPower};
  }

  Text call(const Node& n) {
    std::vector<std::string> args;
    for (int a : n.args) args.push_back(print(a).s);
    std::string joined;
    for (size_t i = 0; i < args.size(); ++i) joined += (i ? ", " : "") + args[i];
    if (!latex_) return {n.function + "(" + joined + ")", kAtom};
    static const std::map<std::string, std::string> names{
        {"sin", "\\sin"},   {"cos", "\\cos"},   {"tan", "\\tan"},   {"exp", "\\exp"},
        {"log", "\\log"},   {"atan", "\\arctan"}, {"atan2", "\\operatorname{atan2}"},
        {"tanh", "\\tanh"}, {"sinh", "\\sinh"}, {"cosh", "\\cosh"}, {"asin", "\\arcsin"},
        {"acos", "\\arccos"}, {"sign", "\\operatorname{sign}"}, {"sat", "\\operatorname{sat}"},
        {"sign_nz", "\\operatorname{sign}_{\\neq 0}"},
        {"pow", "\\operatorname{pow}"}};
    if (n.function == "abs") return {"\\left|" + joined + "\\right|", kAtom};
    return {names.at(n.function) + "\\left(" + joined + "\\right)", kAtom};
  }

  const ExprGraph& g_;
  const std::vector<std::string>& spelling_;
  bool latex_;
};

std::string print_with_order(const GiNaC::ex& e, const SymbolOrder& order, MathStyle style, long max_nodes) {
  std::vector<GiNaC::ex> syms;
  std::vector<std::string> names, spelling;
  auto known = [&](const GiNaC::ex& s) {
    return std::any_of(syms.begin(), syms.end(), [&](const GiNaC::ex& t) { return t.is_equal(s); });
  };
  auto spell = [&](const GiNaC::ex& s) {
    const std::string name = GiNaC::ex_to<GiNaC::symbol>(s).get_name();
    if (style == MathStyle::Text) return name;
    // A spelling comes from the spec: confined, so that it cannot unbalance the expression around it.
    for (const auto& [sym, tex] : order.latex)
      if (sym.is_equal(s)) return latex_math(tex);
    std::ostringstream os;
    os << GiNaC::latex << s;
    return os.str();
  };
  const std::map<std::string, GiNaC::ex> present = symbols_in(e);
  auto is_present = [&](const GiNaC::ex& s) {
    auto it = present.find(GiNaC::ex_to<GiNaC::symbol>(s).get_name());
    return it != present.end() && it->second.is_equal(s);
  };
  for (const auto& s : order.order)
    if (is_present(s) && !known(s)) {
      syms.push_back(s);
      names.push_back(GiNaC::ex_to<GiNaC::symbol>(s).get_name());
    }
  for (const auto& [name, s] : present)
    if (!known(s)) {
      syms.push_back(s);
      names.push_back(name);
    }
  for (const auto& s : syms) spelling.push_back(spell(s));
  ExprGraph g(syms, names);
  return print_math(g, g.add(e), spelling, style, max_nodes);
}

}  // namespace

std::string print_math(const ExprGraph& g, int id, const std::vector<std::string>& spelling, MathStyle style,
                       long max_nodes) {
  if (g.node(id).size > max_nodes) {
    const std::string what = "an expression of " + std::to_string(g.node(id).size) + " terms, too long to print";
    return style == MathStyle::Latex ? "\\text{(" + what + ")}" : "(" + what + ")";
  }
  return MathPrinter(g, spelling, style).print(id).s;
}

std::string to_text(const GiNaC::ex& e, const SymbolOrder& order, long max_nodes) {
  return print_with_order(e, order, MathStyle::Text, max_nodes);
}
std::string to_latex(const GiNaC::ex& e, const SymbolOrder& order, long max_nodes) {
  return print_with_order(e, order, MathStyle::Latex, max_nodes);
}

}  // namespace lawgen::emit

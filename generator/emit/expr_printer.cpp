#include "emit/expr_printer.hpp"

#include <sstream>
#include <stdexcept>

#include "model/plant.hpp"

namespace lawgen::emit {

using GiNaC::numeric;

namespace {

enum Prec { kSum = 1, kProduct = 2, kUnary = 3, kAtom = 4 };

struct Text {
  std::string s;
  int prec;
};

std::string to_string(const numeric& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

bool power_of_two(const numeric& q) {
  numeric x = q;
  while (x > 1 && GiNaC::irem(x, 2).is_zero()) x = x / 2;
  return x == 1;
}

class Printer {
 public:
  Printer(const ExprGraph& g, const Schedule& s, const Dialect& d)
      : g_(g), s_(s), d_(d), used_(g.num_symbols(), false) {}

  PrintedBody run(const std::vector<int>& roots) {
    PrintedBody body;
    for (int t : s_.temporaries) {
      defining_ = t;
      body.temporaries.push_back("const " + d_.scalar() + " " + temp_name(t) + " = " + print(t).s + ";");
    }
    defining_ = -1;
    for (int r : roots) body.outputs.push_back(print(r).s);
    body.std_functions = functions_;
    body.symbol_used = used_;
    body.ops = ops_;
    return body;
  }

 private:
  // A libm function as the target spells it; the names used are reported (C++ brings them in
  // with `using std::name;`).
  std::string call(const std::string& libm_name) {
    functions_.insert(libm_name);
    return d_.function(libm_name);
  }

  std::string temp_name(int id) const { return "_tmp" + std::to_string(s_.temp_number.at(id)); }

  Text paren(const Text& t, int need) const { return t.prec >= need ? t : Text{"(" + t.s + ")", kAtom}; }

  Text print(int id) {
    if (id != defining_ && s_.temp_number.count(id)) return {temp_name(id), kAtom};
    const Node& n = g_.node(id);
    switch (n.kind) {
      case NodeKind::Number: return {d_.literal(n.value), kAtom};
      case NodeKind::Symbol:
        used_[static_cast<size_t>(n.symbol)] = true;
        return {g_.symbol_name(n.symbol), kAtom};
      case NodeKind::Add: return print_add(n);
      case NodeKind::Mul: {
        Text t = print_product(n, GiNaC::abs(n.value));
        if (n.value.is_negative()) {
          ++ops_;
          return {"-" + paren(t, kProduct).s, kUnary};
        }
        return t;
      }
      case NodeKind::Pow: return print_power(n.args[0], n.value);
      case NodeKind::Call: return print_call(n);
    }
    throw std::logic_error("print: unknown node kind");
  }

  Text print_add(const Node& n) {
    std::string s;
    bool first = true;
    auto append = [&](bool negative, const Text& t) {
      if (first) {
        if (negative) {
          s = "-" + paren(t, kProduct).s;  // -a*b is (-a)*b: the same value, negation is exact
          ++ops_;
        } else {
          s = t.s;
        }
        first = false;
        return;
      }
      s += negative ? " - " : " + ";
      s += paren(t, kProduct).s;
      ++ops_;
    };
    for (int a : n.args) {
      const Node& t = g_.node(a);
      if (t.kind == NodeKind::Mul && t.value.is_negative() && !s_.temp_number.count(a))
        append(true, print_product(t, -t.value));
      else
        append(false, print(a));
    }
    if (!n.value.is_zero()) append(n.value.is_negative(), {d_.literal(GiNaC::abs(n.value)), kAtom});
    return {s, kSum};
  }

  // coefficient * product of n.args, the coefficient positive.
  Text print_product(const Node& n, const numeric& coeff) {
    // A lone factor keeps its own precedence: -x prints as -x, not -(x).
    if (coeff == 1 && n.args.size() == 1) {
      const Node& f = g_.node(n.args[0]);
      if (s_.temp_number.count(n.args[0]) || !(f.kind == NodeKind::Pow && f.value.is_negative()))
        return print(n.args[0]);
    }
    std::vector<std::string> num, den;
    for (int a : n.args) {
      const Node& f = g_.node(a);
      const bool in_temp = s_.temp_number.count(a) > 0;
      if (!in_temp && f.kind == NodeKind::Pow && f.value.is_negative()) {
        den.push_back(paren(print_power(f.args[0], -f.value), kProduct).s);
      } else {
        num.push_back(paren(print(a), kProduct).s);
      }
    }
    if (coeff != 1 || num.empty()) num.insert(num.begin(), d_.literal(coeff));
    std::string s;
    for (size_t i = 0; i < num.size(); ++i) s += (i ? "*" : "") + num[i];
    ops_ += static_cast<long>(num.size()) - 1;
    if (!den.empty()) {
      std::string d;
      for (size_t i = 0; i < den.size(); ++i) d += (i ? "*" : "") + den[i];
      ops_ += static_cast<long>(den.size());  // the division and the products below it
      // A lone denominator must be one token too: y/(x*x), never y/x*x.
      const bool single_token = den.size() == 1 && d.find_first_of("*/+- ") == std::string::npos;
      s += "/" + (single_token ? d : "(" + d + ")");
    }
    return {s, kProduct};
  }

  Text print_power(int base, const numeric& e) {
    if (e.is_integer()) {
      const numeric a = GiNaC::abs(e);
      Text b = paren(print(base), kAtom);
      Text pos;
      if (a <= 4) {
        std::string s = b.s;
        for (int i = 1; i < a.to_int(); ++i) s += "*" + b.s;
        ops_ += a.to_long() - 1;
        pos = {s, a == 1 ? b.prec : kProduct};
      } else {
        ++ops_;
        pos = {call("pow") + "(" + b.s + ", " + d_.literal(a) + ")", kAtom};
      }
      if (e.is_positive()) return pos;
      ++ops_;
      return {d_.literal(1) + "/" + paren(pos, kAtom).s, kProduct};
    }
    const Text b = print(base);
    if (GiNaC::abs(e) == numeric(1, 2)) {
      ++ops_;
      Text r{call("sqrt") + "(" + b.s + ")", kAtom};
      if (e.is_positive()) return r;
      ++ops_;
      return {d_.literal(1) + "/" + r.s, kProduct};
    }
    ++ops_;
    return {call("pow") + "(" + b.s + ", " + d_.literal(e) + ")", kAtom};
  }

  Text print_call(const Node& n) {
    std::vector<std::string> args;
    for (int a : n.args) args.push_back(print(a).s);
    if (n.function == "sign") {
      // The comparisons are subtracted as ints and converted once: GCC compiles Scalar(bool) to
      // a jump at -O0, and at -O2 an FP subtraction of such a value too (under its default
      // -ftrapping-math it may not speculate the subtraction); setcc, sub, cvtsi2sd it does not.
      ops_ += 3;  // two comparisons and a subtraction
      const std::string& a = args[0];
      const std::string zero = d_.literal(0);
      return {d_.from_int("(" + a + " > " + zero + ") - (" + a + " < " + zero + ")"), kAtom};
    }
    if (n.function == "sign_nz") {
      // A bit operation, no comparison; sign_nz(-0) = -1, still never 0.
      ++ops_;
      return {call("copysign") + "(" + d_.literal(1) + ", " + args[0] + ")", kAtom};
    }
    if (n.function == "sat") {
      ops_ += 2;
      return {call("fmin") + "(" + d_.literal(1) + ", " + call("fmax") + "(" + d_.literal(-1) + ", " + args[0] + "))",
              kAtom};
    }
    ++ops_;
    std::string s = call(n.function == "abs" ? "fabs" : n.function) + "(";
    for (size_t i = 0; i < args.size(); ++i) s += (i ? ", " : "") + args[i];
    return {s + ")", kAtom};
  }

  const ExprGraph& g_;
  const Schedule& s_;
  const Dialect& d_;
  std::vector<bool> used_;
  std::set<std::string> functions_;
  long ops_ = 0;
  int defining_ = -1;
};

}  // namespace

std::string double_literal(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

Literal literal_of(const numeric& v) {
  if (v.is_integer()) return {Literal::kInteger, to_string(v), ""};
  const numeric p = v.numer(), q = v.denom();
  const numeric limit("9007199254740992");  // 2^53: beyond it a double literal is inexact
  std::ostringstream os;
  os.precision(17);
  os << GiNaC::ex_to<numeric>(v.evalf()).to_double();
  std::string decimal = os.str();
  if (GiNaC::abs(p) < limit && q < limit) {
    if (power_of_two(q) && q <= 1024) {
      // Exact decimal: p/q with q = 2^k has at most k fractional digits.
      if (decimal.find('.') == std::string::npos && decimal.find('e') == std::string::npos) decimal += ".0";
      return {Literal::kExact, decimal, ""};
    }
    return {Literal::kQuotient, to_string(p) + ".0", to_string(q) + ".0"};
  }
  return {Literal::kRounded, decimal, ""};
}

PrintedBody print_body(const ExprGraph& g, const Schedule& s, const std::vector<int>& roots, const Dialect& d) {
  return Printer(g, s, d).run(roots);
}

}  // namespace lawgen::emit

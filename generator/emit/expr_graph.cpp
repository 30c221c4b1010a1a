#include "emit/expr_graph.hpp"

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "util/fnv1a.hpp"

namespace lawgen::emit {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

std::string rational_text(const numeric& v) {
  std::ostringstream os;
  os << v;  // GiNaC prints rationals exactly as p/q; this text is only hashed
  return os.str();
}

int kind_rank(NodeKind k) {
  switch (k) {
    case NodeKind::Number: return 0;
    case NodeKind::Symbol: return 1;
    case NodeKind::Pow: return 2;
    case NodeKind::Mul: return 3;
    case NodeKind::Call: return 4;
    case NodeKind::Add: return 5;
  }
  return 6;
}

const std::set<std::string>& functions() {
  static const std::set<std::string> names{"sin",  "cos",  "tan",  "exp",  "log",  "abs", "sign", "sat",
                                           "atan", "atan2", "tanh", "sinh", "cosh", "asin", "acos", "pow", "sign_nz"};
  return names;
}

}  // namespace

bool is_supported_function(const std::string& name) { return functions().count(name) > 0; }

ExprGraph::ExprGraph(std::vector<ex> symbols, std::vector<std::string> names, const GiNaC::exmap& constants)
    : symbols_(std::move(symbols)), names_(std::move(names)), constants_(constants) {
  if (symbols_.size() != names_.size()) throw std::invalid_argument("ExprGraph: symbols and names differ in size");
  for (size_t i = 0; i < symbols_.size(); ++i) {
    if (!GiNaC::is_a<GiNaC::symbol>(symbols_[i])) throw std::invalid_argument("ExprGraph: input is not a symbol");
    if (!symbol_index_.emplace(symbols_[i], static_cast<int>(i)).second)
      throw std::invalid_argument("ExprGraph: symbol '" + names_[i] + "' given twice");
  }
  for (const auto& [symbol, value] : constants_)
    if (!symbol_index_.count(symbol) || !GiNaC::is_a<numeric>(value) || !GiNaC::ex_to<numeric>(value).is_rational())
      throw std::invalid_argument("ExprGraph: a constant must be an input with a rational value");
}

bool ExprGraph::before(NodeKind parent, int a, int b) const {
  const Node& x = node(a);
  const Node& y = node(b);
  // The order is blind to the signs of terms (abs_hash), so that a sum and its negative order
  // their terms alike and sign_normal() is well defined.
  // Sums read in state order (x1 + x2 + ...); products put plain factors before calls and sums
  // (u1*sin(theta), c*(x + y)).
  if (parent == NodeKind::Mul && kind_rank(x.kind) != kind_rank(y.kind)) return kind_rank(x.kind) < kind_rank(y.kind);
  if (x.first_symbol != y.first_symbol) return x.first_symbol < y.first_symbol;
  if (kind_rank(x.kind) != kind_rank(y.kind)) return kind_rank(x.kind) < kind_rank(y.kind);
  if (x.size != y.size) return x.size < y.size;
  if (x.abs_hash != y.abs_hash) return x.abs_hash < y.abs_hash;
  return x.hash < y.hash;
}

int ExprGraph::intern(Node n) {
  if (n.kind == NodeKind::Add || n.kind == NodeKind::Mul)
    std::sort(n.args.begin(), n.args.end(), [this, &n](int a, int b) { return before(n.kind, a, b); });

  Fnv1a f;
  f.u64(static_cast<std::uint64_t>(n.kind));
  f.field(rational_text(n.value));
  f.field(n.symbol >= 0 ? names_[static_cast<size_t>(n.symbol)] : std::string());
  f.field(n.function);
  n.size = 1;
  if (n.kind == NodeKind::Symbol) n.first_symbol = n.symbol;
  for (int a : n.args) {
    const Node& c = node(a);
    f.u64(c.hash);
    n.first_symbol = std::min(n.first_symbol, c.first_symbol);
    n.size = std::min<long>(n.size + c.size, 1L << 40);
  }
  n.hash = f.value();
  if (n.kind == NodeKind::Mul && n.value.is_negative()) {
    Fnv1a fa;
    fa.u64(static_cast<std::uint64_t>(n.kind));
    fa.field(rational_text(-n.value));
    fa.field(std::string());
    fa.field(n.function);
    for (int a : n.args) fa.u64(node(a).hash);
    n.abs_hash = fa.value();
  } else {
    n.abs_hash = n.hash;
  }

  auto it = by_hash_.find(n.hash);
  if (it != by_hash_.end()) {
    const Node& o = node(it->second);
    if (o.kind != n.kind || o.value != n.value || o.symbol != n.symbol || o.function != n.function ||
        o.args != n.args)
      throw std::logic_error("ExprGraph: 64-bit hash collision between distinct expressions");
    return it->second;
  }
  nodes_.push_back(std::move(n));
  const int id = static_cast<int>(nodes_.size() - 1);
  by_hash_.emplace(nodes_.back().hash, id);
  return id;
}

int ExprGraph::number(const numeric& v) {
  Node n;
  n.kind = NodeKind::Number;
  n.value = v;
  return intern(std::move(n));
}

int ExprGraph::add(const ex& e) { return convert(e); }

int ExprGraph::negate(int id) {
  Node n = node(id);
  switch (n.kind) {
    case NodeKind::Number: return number(-n.value);
    case NodeKind::Mul:
      n.value = -n.value;
      if (n.args.size() == 1 && n.value == 1) return n.args[0];
      return intern(std::move(n));
    case NodeKind::Add: {
      Node m;
      m.kind = NodeKind::Add;
      m.value = -n.value;
      for (int a : n.args) m.args.push_back(negate(a));
      return intern(std::move(m));
    }
    default: {
      Node m;
      m.kind = NodeKind::Mul;
      m.value = -1;
      m.args = {id};
      return intern(std::move(m));
    }
  }
}

std::pair<int, bool> ExprGraph::sign_normal(int id) {
  const Node& n = node(id);
  if (n.kind == NodeKind::Mul) {
    // A product's sign is its coefficient's; normalize the sums inside it first (they may carry
    // the sign GiNaC left there), then take the coefficient positive.
    if (n.value.is_negative()) return {negate(id), true};
    return {id, false};
  }
  if (n.kind != NodeKind::Add || n.args.empty()) return {id, false};
  const Node& first = node(n.args.front());
  if (first.kind == NodeKind::Mul && first.value.is_negative()) return {negate(id), true};
  return {id, false};
}

int ExprGraph::convert(const ex& e) {
  auto hit = memo_.find(e);
  if (hit != memo_.end()) return hit->second;

  int id = -1;
  if (GiNaC::is_a<numeric>(e)) {
    const numeric& v = GiNaC::ex_to<numeric>(e);
    if (!v.is_rational())
      throw std::invalid_argument("ExprGraph: non-rational constant " + rational_text(v) +
                                  " (lawgen keeps constants exact)");
    id = number(v);
  } else if (auto folded = constants_.find(e); folded != constants_.end()) {
    id = number(GiNaC::ex_to<numeric>(folded->second));
  } else if (GiNaC::is_a<GiNaC::symbol>(e)) {
    auto it = symbol_index_.find(e);
    if (it == symbol_index_.end())
      throw std::invalid_argument("ExprGraph: symbol '" + GiNaC::ex_to<GiNaC::symbol>(e).get_name() +
                                  "' is not an input of this function");
    Node n;
    n.kind = NodeKind::Symbol;
    n.symbol = it->second;
    id = intern(std::move(n));
  } else if (GiNaC::is_a<GiNaC::add>(e)) {
    Node n;
    n.kind = NodeKind::Add;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex t = e.op(i);
      if (GiNaC::is_a<numeric>(t)) n.value += GiNaC::ex_to<numeric>(t);
      else if (const int a = convert(t); node(a).kind == NodeKind::Number) n.value += node(a).value;  // folded
      else n.args.push_back(a);
    }
    if (!n.value.is_rational()) throw std::invalid_argument("ExprGraph: non-rational constant term");
    if (n.args.empty()) id = number(n.value);
    else if (n.args.size() == 1 && n.value.is_zero()) id = n.args[0];
    else id = intern(std::move(n));
  } else if (GiNaC::is_a<GiNaC::mul>(e)) {
    Node n;
    n.kind = NodeKind::Mul;
    n.value = 1;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex t = e.op(i);
      if (GiNaC::is_a<numeric>(t)) n.value *= GiNaC::ex_to<numeric>(t);
      else if (const int a = convert(t); node(a).kind == NodeKind::Number) n.value *= node(a).value;  // folded
      else n.args.push_back(a);
    }
    if (!n.value.is_rational()) throw std::invalid_argument("ExprGraph: non-rational coefficient");
    for (int& a : n.args) {
      const auto [normal, negated] = sign_normal(a);
      a = normal;
      if (negated) n.value = -n.value;
    }
    if (n.args.empty() || n.value.is_zero()) id = number(n.value);
    else if (n.args.size() == 1 && n.value == 1) id = n.args[0];
    else id = intern(std::move(n));
  } else if (GiNaC::is_a<GiNaC::power>(e)) {
    const ex expo = e.op(1);
    if (GiNaC::is_a<numeric>(expo) && GiNaC::ex_to<numeric>(expo).is_rational()) {
      Node n;
      n.kind = NodeKind::Pow;
      n.value = GiNaC::ex_to<numeric>(expo);
      n.args.push_back(convert(e.op(0)));
      const Node& base = node(n.args[0]);
      if (base.kind == NodeKind::Number && n.value.is_integer() && !(base.value.is_zero() && n.value.is_negative())) {
        const numeric folded = GiNaC::pow(base.value, n.value);  // a folded base: rational to an integer power
        memo_.emplace(e, number(folded));
        return memo_.at(e);
      }
      bool negated = false;
      if (n.value.is_integer()) std::tie(n.args[0], negated) = sign_normal(n.args[0]);
      id = intern(std::move(n));
      // (-b)^n = -(b^n) for odd n; for even n the sign is simply gone.
      if (negated && GiNaC::ex_to<numeric>(expo).is_odd()) id = negate(id);
    } else {
      Node n;
      n.kind = NodeKind::Call;
      n.function = "pow";
      n.args = {convert(e.op(0)), convert(expo)};
      id = intern(std::move(n));
    }
  } else if (GiNaC::is_a<GiNaC::function>(e)) {
    const std::string name = GiNaC::ex_to<GiNaC::function>(e).get_name();
    if (!is_supported_function(name))
      throw std::invalid_argument("ExprGraph: function '" + name + "' cannot be emitted");
    Node n;
    n.kind = NodeKind::Call;
    n.function = name;
    for (size_t i = 0; i < e.nops(); ++i) n.args.push_back(convert(e.op(i)));
    // Odd functions take the sign out of a sum argument, even ones drop it.
    static const std::set<std::string> odd{"sin", "tan", "atan", "tanh", "sinh", "asin", "sign", "sat"};
    static const std::set<std::string> even{"cos", "cosh", "abs"};
    bool negated = false;
    if (n.args.size() == 1 && (odd.count(name) || even.count(name))) std::tie(n.args[0], negated) = sign_normal(n.args[0]);
    id = intern(std::move(n));
    if (negated && odd.count(name)) id = negate(id);
  } else if (GiNaC::is_a<GiNaC::fderivative>(e)) {
    throw std::invalid_argument("ExprGraph: formal derivative of a non-differentiable function (sat?)");
  } else {
    throw std::invalid_argument("ExprGraph: cannot emit an expression of class " +
                                std::string(GiNaC::ex_to<GiNaC::basic>(e).class_name()));
  }
  memo_.emplace(e, id);
  return id;
}

}  // namespace lawgen::emit

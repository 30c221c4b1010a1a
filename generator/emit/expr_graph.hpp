// A canonical, hash-consed expression graph: the form in which lawgen prints expressions.
//
// GiNaC's own printed term order is not stable from run to run (its hashes mix in addresses), so
// nothing is printed from GiNaC directly. ExprGraph converts an expression into nodes whose
// children are sorted by a key computed only from the expression's structure and symbol names,
// and stores each distinct subexpression once. Two consequences:
//   - printing is canonical: the same expression prints byte-identically in every run;
//   - identical subexpressions are one node, which is half of common-subexpression elimination
//     (emit/cse.hpp does the other half: choosing which shared nodes become temporaries).
#pragma once

#include <ginac/ginac.h>

#include <climits>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

namespace lawgen::emit {

enum class NodeKind {
  Number,  // rational constant `value`
  Symbol,  // input `symbol`
  Add,     // sum of `args` plus the constant `value`
  Mul,     // `value` (rational coefficient, != 0) times the product of `args`
  Pow,     // args[0] ^ `value` (rational exponent)
  Call,    // `function`(args...)
};

struct Node {
  NodeKind kind = NodeKind::Number;
  GiNaC::numeric value = 0;
  int symbol = -1;
  std::string function;
  std::vector<int> args;
  std::uint64_t hash = 0;
  std::uint64_t abs_hash = 0;  // as hash, but blind to the sign of a Mul's coefficient
  int first_symbol = INT_MAX;  // smallest symbol index below this node: the ordering key
  long size = 1;               // nodes of the expanded tree, saturating
};

class ExprGraph {
 public:
  // `symbols` are the inputs expressions may use, in the order that sorts terms (states first).
  // `constants` are inputs with a value fixed at generation (folded parameters): each becomes a
  // number, and every sum, product or integer power of numbers is computed here, exactly, so
  // that c1*c2 + 1 costs nothing at run time. Folding after conversion keeps the structure:
  // substituting numbers into the GiNaC expression instead would let GiNaC distribute them over
  // sums, (c1*c2 + 1)*(x - eps*sin(theta)) -> 5/4*x - 5/4*eps*sin(theta), and lose the sharing.
  explicit ExprGraph(std::vector<GiNaC::ex> symbols, std::vector<std::string> names,
                     const GiNaC::exmap& constants = {});

  // Converts an expression; throws std::invalid_argument on a symbol that is not an input, a
  // floating-point constant, a formal derivative or an unsupported function.
  int add(const GiNaC::ex& e);

  const Node& node(int id) const { return nodes_.at(static_cast<size_t>(id)); }
  size_t size() const { return nodes_.size(); }
  const std::string& symbol_name(int index) const { return names_.at(static_cast<size_t>(index)); }
  size_t num_symbols() const { return names_.size(); }

  // Whether a node is printed as a bare token (symbol or number).
  bool is_leaf(int id) const {
    const NodeKind k = node(id).kind;
    return k == NodeKind::Number || k == NodeKind::Symbol;
  }

 private:
  int convert(const GiNaC::ex& e);
  int number(const GiNaC::numeric& v);
  int intern(Node n);
  int negate(int id);
  // A sum and its negative are one expression up to sign; GiNaC keeps the sign inside or outside
  // a product depending on its run-dependent term order. Returns the sum with its first term (in
  // the sign-blind canonical order) positive, or the product with a positive coefficient, and
  // whether it had to be negated. Products are built with their sums already normalized.
  std::pair<int, bool> sign_normal(int id);
  bool before(NodeKind parent, int a, int b) const;  // canonical order of siblings

  std::vector<GiNaC::ex> symbols_;
  std::vector<std::string> names_;
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> symbol_index_;
  GiNaC::exmap constants_;
  std::unordered_map<GiNaC::ex, int, std::hash<GiNaC::ex>, GiNaC::ex_is_equal> memo_;
  std::unordered_map<std::uint64_t, int> by_hash_;
  std::vector<Node> nodes_;
};

// Functions the printers know, by the names the graph uses.
bool is_supported_function(const std::string& name);

}  // namespace lawgen::emit

// Canonical printing of whole expressions (no temporaries) for humans: LaTeX for the derivation
// report, plain text for the doc blocks of generated code and for messages. Term order is the
// ExprGraph's canonical order, so reports are as reproducible as code.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "emit/expr_graph.hpp"

namespace lawgen::emit {

enum class MathStyle { Text, Latex };

// Prints node `id` of `g`; `spelling[i]` is how symbol i is written. Expressions whose tree has
// more than `max_nodes` nodes print as a short placeholder that says how big they are.
std::string print_math(const ExprGraph& g, int id, const std::vector<std::string>& spelling, MathStyle style,
                       long max_nodes = 4000);

// Convenience: one expression over the symbols it contains. Symbols are ordered by `order`
// (earlier first; symbols not listed follow by name) and spelt by `latex` (name -> LaTeX) in
// LaTeX style, by their names in text style.
struct SymbolOrder {
  std::vector<GiNaC::ex> order;
  std::vector<std::pair<GiNaC::ex, std::string>> latex;
};
std::string to_text(const GiNaC::ex& e, const SymbolOrder& order = {}, long max_nodes = 4000);
std::string to_latex(const GiNaC::ex& e, const SymbolOrder& order = {}, long max_nodes = 4000);

}  // namespace lawgen::emit

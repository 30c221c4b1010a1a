// Graph-aware walks over GiNaC expressions. GiNaC's iterators and has() walk an expression as a
// tree, which is exponential for the shared graphs recursive designs produce; these visit every
// distinct subexpression once.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <map>
#include <string>

namespace lawgen {

// The name of a symbol (`s` must be one).
inline std::string symbol_name(const GiNaC::ex& s) { return GiNaC::ex_to<GiNaC::symbol>(s).get_name(); }

// Calls `visit` once on every distinct subexpression of `e` (children before parents).
void for_each_node(const GiNaC::ex& e, const std::function<void(const GiNaC::ex&)>& visit);

// The symbols `e` contains, keyed (and so ordered) by name.
std::map<std::string, GiNaC::ex> symbols_in(const GiNaC::ex& e);

bool contains_symbol(const GiNaC::ex& e, const GiNaC::ex& symbol);

// Number of distinct subexpressions: the size of the shared graph.
size_t graph_size(const GiNaC::ex& e);

}  // namespace lawgen

namespace lawgen {

// Substitution that visits every distinct subexpression once (GiNaC's subs() walks the tree).
// `rules` maps symbols, or whole subexpressions matched structurally (sign_nz(x) -> 0), to
// expressions; the result shares structure with `e` where nothing changed.
GiNaC::ex substitute(const GiNaC::ex& e, const GiNaC::exmap& rules);

// Rebuilds `e` (an add, mul, power or function) with new operands, re-evaluating it.
GiNaC::ex rebuild(const GiNaC::ex& e, const GiNaC::exvector& ops);

}  // namespace lawgen

namespace lawgen {

// An upper bound on the number of terms expand() would produce (sums add, products multiply,
// integer powers raise; functions count as one term), saturating at `cap`. Cheap on shared graphs:
// it decides whether expanding is affordable before trying.
double expanded_terms_bound(const GiNaC::ex& e, double cap = 1e12);

}  // namespace lawgen

// Comparing a recipe's derivation with the thesis: the thesis' notation (its symbols, what they
// mean in the derivation, how derived coordinates are written in its terms), the verdict on each
// [[claim]], and the law exactly as the thesis prints it ([thesis_law]), on the design model and
// on the true plant. See laws/recipe.hpp for the file layout and check/claims.hpp for verdicts.
#pragma once

#include <ginac/ginac.h>

#include <vector>

#include "check/claims.hpp"
#include "laws/derivation.hpp"
#include "spec/project.hpp"
#include "spec/toml_table.hpp"

namespace lawgen {

struct Thesis {
  std::string section, title, summary;
  std::string cite;  // the publication a [source] comparison names ("Spong 1995, eq. (2)"); empty for the thesis
  Scope* scope = nullptr;
  std::vector<GiNaC::ex> symbols;  // declared thesis symbols, in order
  ThesisNotation notation;
  GiNaC::exmap printed;  // [thesis_law.define]: thesis symbols -> the thesis' own printed choices
};

// [thesis], or [source] (`published`: a named publication, its claims' key `published`):
// declares its symbols in a new scope under the recipe's; binds them to ledger entries.
Thesis read_thesis(Project& project, TomlTable& t, Scope& recipe_scope, const Derivation& d, bool published);
// Printing order: the design model's states, then the thesis' symbols, with their LaTeX.
void finish_order(Thesis& th, const Derivation& d);

// One [[claim]]; stability claims take their verdict from `checks`. Keys by kind (eq, what, says
// for all; verdict words in check/claims.hpp):
//   expression  quantity, thesis, free, fixed; optional predecessor = { eq, choice, choice_eq,
//               thesis }: the line also against the thesis' printed choice (new slip, inherited,
//               or agreeing only with the corrected choice)
//   equation    lhs_expr, thesis, free
//   realizable, negative, converges, stable  step (or quantity), law, model
//   label       label, candidates = { name = quantity }, thesis, free, by (symbols the line's
//               step is recognized by when it equals no candidate exactly)
//   definition  defines, thesis, free: the variable the right side is, among the design's states
//   structure   first_eq, first, second_eq, second (lists of lines), relation = distinct | same, also
//   notation    readings = { place = reading }
//   text        check = unstable_everywhere (variable, acceleration, qualified, over = { param =
//               [values] }) or constant (expression)
ClaimOutcome check_claim(TomlTable& c, const Thesis& th, const Derivation& d, const std::vector<LawCheck>& checks);

// [thesis_law.define]: the thesis' own choices (its alpha_k, say), into th.printed.
void read_printed_choices(TomlTable& tl, Thesis& th);
// The printed law on the design model ([thesis_law.design_model]).
Law printed_on_design(const Derivation& d, const Thesis& th, TomlTable& t, const Law& base);
// The printed law on the true plant ([thesis_law.plant]); `printed_design` supplies the design
// model's inputs when the plant law refers to them.
Law printed_on_plant(const Derivation& d, const Thesis& th, TomlTable& t, const Law& base, const Plant& plant,
                     const Law* printed_design);

}  // namespace lawgen

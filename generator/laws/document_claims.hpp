// Claims about the thesis as a document rather than about an expression: a result's label, a
// variable's definition, the structure of displayed equations, notation, and sentences of the
// text checked against a computation. Each sets the outcome's verdict (mislabelled, misdefined,
// structure slip, inconsistent notation, does not follow) and note; the recipe keys are in
// thesis_comparison.hpp.
#pragma once

#include "laws/thesis_comparison.hpp"

#include <set>
#include <string>

namespace lawgen {

// A claim's `free` symbols (those it may leave unexplained), none when the key is absent.
std::set<std::string> free_set(TomlTable& c);

void check_label(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o);
void check_definition(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o);
void check_structure(TomlTable& c, const Thesis& th, ClaimOutcome& o);
void check_notation(TomlTable& c, ClaimOutcome& o);
void check_text(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o);

}  // namespace lawgen

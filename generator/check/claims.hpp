// Comparing what the thesis prints with what lawgen derives, one displayed equation at a time.
//
// A claim is an expression in the thesis' own symbols (x1, z1, alpha2, ...). A ThesisNotation
// says what those symbols mean in the derivation: definitions (z2 = x3 - alpha2), symbols bound
// to derived quantities (alpha2 = the derived alpha_2), and how derived coordinates are written in
// the thesis' (x3 = z2 + alpha2), for showing differences the way the thesis would. A claim may
// leave some bound symbols free (an equation written before alpha2 is chosen treats it as free).
//
// Verdicts: agrees; differs (both forms and the simplest form of the difference, thesis minus
// derived, in the thesis' coordinates); not realizable (decided by rank, laws/realize.hpp); does
// not follow (a stability or text claim the derived V', dynamics or zero dynamics do not support);
// mislabelled (a line equals a different derived quantity than the one its label names);
// misdefined (a definition names a different variable of the recursion than the one it defines);
// structure slip (two displayed equations are the same where the text says they differ, or differ
// where it says they are the same); inconsistent notation (one quantity written two ways).
#pragma once

#include <ginac/ginac.h>

#include <set>
#include <string>
#include <vector>

#include "emit/math_printer.hpp"

namespace lawgen {

enum class Verdict { Agrees, Differs, NotRealizable, DoesNotFollow, Mislabelled, Misdefined, StructureSlip, InconsistentNotation };

std::string verdict_name(Verdict v);  // "agrees", "differs", "not realizable", "does not follow", ...

struct ThesisNotation {
  GiNaC::exmap meaning;  // thesis symbol -> expression (in thesis and derived symbols)
  GiNaC::exmap bound;    // thesis symbol -> derived quantity (used unless the claim frees it)
  GiNaC::exmap display;  // derived symbol -> expression in thesis symbols
  GiNaC::exmap fixed;    // parameters at the values the thesis uses (its unit gains), both sides
  emit::SymbolOrder order;  // printing order and LaTeX spellings

  // `e` in derived symbols only, with `free` thesis symbols left as symbols.
  GiNaC::ex resolve(const GiNaC::ex& e, const std::set<std::string>& free) const;
  // `e` with the thesis' own choices (its printed alpha_k, say) in place of the derived ones.
  GiNaC::ex resolve_with(const GiNaC::ex& e, const GiNaC::exmap& choices) const;
  // `e` (derived symbols) written in thesis symbols.
  GiNaC::ex in_thesis_terms(const GiNaC::ex& e, const std::set<std::string>& free) const;
};

struct ClaimOutcome {
  std::string eq;    // "3.54"
  std::string what;  // one line
  Verdict verdict = Verdict::Agrees;
  std::string thesis_tex, derived_tex, difference_tex;
  std::string thesis_text, derived_text, difference_text;
  std::string note;  // why, in words (ranks, witnesses, origin of a slip)
  std::string kind;  // expression, equation, realizable, negative, converges, stable, label, definition,
                    // structure, notation, text
  bool final_law = false;  // the claim is about the design's final control law
  std::string law, model;  // for stability claims: which law on which model
};

// The thesis' expression against the derived one (in derived symbols, possibly with free
// thesis symbols). `lhs_tex` prefixes the displayed equations ("\dot{V}_3 = ").
ClaimOutcome compare_claim(const std::string& eq, const std::string& what, const std::string& lhs_tex,
                           const GiNaC::ex& thesis, const GiNaC::ex& derived, const ThesisNotation& notation,
                           const std::set<std::string>& free);

}  // namespace lawgen

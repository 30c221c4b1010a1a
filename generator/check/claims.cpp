#include "check/claims.hpp"

#include "check/identity.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

std::string verdict_name(Verdict v) {
  switch (v) {
    case Verdict::Agrees: return "agrees";
    case Verdict::Differs: return "differs";
    case Verdict::NotRealizable: return "not realizable";
    case Verdict::DoesNotFollow: return "does not follow";
    case Verdict::Mislabelled: return "mislabelled";
    case Verdict::Misdefined: return "misdefined";
    case Verdict::StructureSlip: return "structure slip";
    case Verdict::InconsistentNotation: return "inconsistent notation";
  }
  return "";
}

namespace {

// Substitutes `rules` until nothing changes (definitions may refer to each other); at most
// `rounds` times, which bounds the depth of a chain of definitions.
ex fixed_point(const ex& e, const GiNaC::exmap& rules, int rounds = 64) {
  ex cur = e;
  for (int i = 0; i < rounds; ++i) {
    const ex next = substitute(cur, rules);
    if (next.is_equal(cur)) return cur;
    cur = next;
  }
  return cur;
}

}  // namespace

ex ThesisNotation::resolve(const ex& e, const std::set<std::string>& free) const {
  GiNaC::exmap rules;
  for (const auto& [sym, value] : meaning)
    if (!free.count(symbol_name(sym))) rules[sym] = value;
  for (const auto& [sym, value] : bound)
    if (!free.count(symbol_name(sym))) rules[sym] = value;
  return substitute(fixed_point(e, rules), fixed);
}

ex ThesisNotation::resolve_with(const ex& e, const GiNaC::exmap& choices) const {
  GiNaC::exmap rules = meaning;
  for (const auto& [sym, value] : choices) rules[sym] = value;
  return fixed_point(e, rules);
}

ex ThesisNotation::in_thesis_terms(const ex& e, const std::set<std::string>& free) const {
  // display maps derived coordinates to thesis expressions that may contain bound symbols, whose
  // derived values are again in derived coordinates: alternate until only thesis symbols remain.
  GiNaC::exmap rules = display;
  for (const auto& [sym, value] : bound)
    if (!free.count(symbol_name(sym))) rules[sym] = value;
  return substitute(fixed_point(e, rules), fixed);
}

ClaimOutcome compare_claim(const std::string& eq, const std::string& what, const std::string& lhs_tex,
                           const ex& thesis, const ex& derived, const ThesisNotation& n,
                           const std::set<std::string>& free) {
  ClaimOutcome o;
  o.eq = eq;
  o.what = what;
  o.thesis_tex = lhs_tex + emit::to_latex(thesis, n.order);
  o.thesis_text = emit::to_text(thesis, n.order);
  const ex resolved = n.resolve(thesis, free);
  const ex derived_here = substitute(derived, n.fixed);
  const IdentityResult same = check_identity(resolved, derived_here);
  if (same.holds) {
    o.verdict = Verdict::Agrees;
    o.derived_tex = o.thesis_tex;
    o.derived_text = o.thesis_text;
    o.note = same.how();
    return o;
  }
  o.verdict = Verdict::Differs;
  // Thesis minus derived, in the thesis' coordinates, and the derived expression written as the
  // thesis' expression corrected by that difference. Gains the thesis writes as symbols stay
  // symbols here (its k), gains it writes as numbers take the recipe's values (its unit c_i).
  ThesisNotation shown = n;
  for (const auto& [name, sym] : symbols_in(thesis)) shown.fixed.erase(sym);
  const ex diff_thesis =
      canonical_simplify(shown.in_thesis_terms(shown.resolve(thesis, free) - substitute(derived, shown.fixed), free));
  const ex corrected = canonical_simplify(substitute(thesis, shown.fixed) - diff_thesis);
  o.difference_tex = emit::to_latex(diff_thesis, n.order);
  o.difference_text = emit::to_text(diff_thesis, n.order);
  o.derived_tex = lhs_tex + emit::to_latex(corrected, n.order);
  o.derived_text = emit::to_text(corrected, n.order);
  o.note = "thesis - derived = " + o.difference_text;
  return o;
}

}  // namespace lawgen

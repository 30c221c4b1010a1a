#include "laws/document_claims.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>

#include "check/definiteness.hpp"
#include "check/identity.hpp"
#include "emit/math_printer.hpp"
#include "spec/parameters.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

ex derived_quantity(const Derivation& d, TomlTable& c, const std::string& key, const std::string& q) {
  try {
    return d.quantity(q);
  } catch (const std::out_of_range& e) {
    throw SpecError(c.where(key), e.what());
  }
}

std::vector<ex> parsed_list(TomlTable& c, const std::string& key, const Thesis& th) {
  std::vector<ex> out;
  for (const auto& s : c.strings(key)) out.push_back(parse_expression(s, *th.scope, c.where(key)));
  return out;
}

std::string joined_tex(const std::vector<ex>& lines, const ThesisNotation& n) {
  std::string s;
  for (const auto& e : lines) s += (s.empty() ? "" : ",\\quad ") + emit::to_latex(e, n.order);
  return s;
}

std::string joined_text(const std::vector<ex>& lines, const ThesisNotation& n) {
  std::string s;
  for (const auto& e : lines) s += (s.empty() ? "" : "; ") + emit::to_text(e, n.order);
  return s;
}

}  // namespace

// label: which of the candidate quantities the printed line is. It is the candidate it equals;
// failing that, the one it matches in its dependence on `by` (the control or virtual input not
// yet chosen: a line with a coefficient slip still belongs to the step whose input it contains).
void check_label(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o) {
  const std::string label = c.string("label");
  const SourcedText t = c.text("thesis");
  const std::set<std::string> free = free_set(c);
  const ex printed = th.notation.resolve(parse_expression(t.text, *th.scope, t.where), free);
  std::vector<ex> by;
  for (const auto& n : c.has("by") ? c.strings("by") : std::vector<std::string>(free.begin(), free.end())) {
    if (!th.scope->contains(n)) throw SpecError(c.where("by"), "'" + n + "' is not a declared symbol");
    by.push_back(th.scope->lookup(n));
  }
  TomlTable cand = c.table("candidates");
  if (!cand.has(label)) throw SpecError(c.where("label"), "label '" + label + "' is not one of the candidates");
  std::string exact, matching, matching_diff;
  for (const auto& name : cand.keys_in_file_order()) {
    const ex diff = canonical_simplify(printed - substitute(derived_quantity(d, cand, name, cand.string(name)), th.notation.fixed));
    if (diff.is_zero()) {
      if (exact.empty()) exact = name;
      continue;
    }
    bool independent = !by.empty();  // with nothing to recognize the step by, only an exact match counts
    for (const auto& b : by) independent = independent && !diff.has(b);
    if (independent && matching.empty()) {
      matching = name;
      matching_diff = emit::to_text(canonical_simplify(th.notation.in_thesis_terms(diff, free)), th.notation.order);
    }
  }
  cand.finish();
  const std::string is = exact.empty() ? matching : exact;
  if (is.empty()) {
    o.verdict = Verdict::Differs;
    o.note = "the line equals none of the candidates";
    return;
  }
  o.verdict = is == label ? Verdict::Agrees : Verdict::Mislabelled;
  o.note = (is == label ? "is " + is : "mislabelled: is " + is + ", labelled " + label) +
           (exact.empty() ? " (same dependence on the control not yet chosen; the line - " + is + " = " + matching_diff + ")" : "");
}

// definition: `defines` = `thesis` read with the thesis' definitions (z_k = x_{k+1} - alpha_k):
// the variable the right side actually is, among the recursion's variables (the design's states).
void check_definition(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o) {
  const SourcedText l = c.text("defines");
  const ex defined = parse_expression(l.text, *th.scope, l.where);
  const SourcedText t = c.text("thesis");
  const std::set<std::string> free = free_set(c);
  const ex is = canonical_simplify(th.notation.resolve(parse_expression(t.text, *th.scope, t.where), free));
  const std::string named = emit::to_text(defined, th.notation.order);
  o.thesis_tex = emit::to_latex(defined, th.notation.order) + " = " + o.thesis_tex;
  if (check_identity(is, defined).holds) {
    o.verdict = Verdict::Agrees;
    o.note = "is " + named;
    return;
  }
  for (const auto& s : d.ws.states)
    if (is.is_equal(s)) {
      o.verdict = Verdict::Misdefined;
      o.note = "misdefined: the right side is " + emit::to_text(s, th.notation.order) + ", defined as " + named;
      o.derived_tex = emit::to_latex(s, th.notation.order) + " = " + emit::to_latex(parse_expression(t.text, *th.scope, t.where), th.notation.order);
      return;
    }
  o.verdict = Verdict::Misdefined;
  o.note = "misdefined: the right side is " + emit::to_text(is, th.notation.order) + ", none of the recursion's variables";
}

// structure: two displayed equations (line by line) against what the text says of them, that
// they are distinct (3.8 and 3.9 as parts of 3.7) or the same (a theorem's statement and proof).
void check_structure(TomlTable& c, const Thesis& th, ClaimOutcome& o) {
  const std::string first_eq = c.string("first_eq"), second_eq = c.string("second_eq");
  const std::vector<ex> first = parsed_list(c, "first", th), second = parsed_list(c, "second", th);
  const std::string relation = c.string("relation");
  if (relation != "distinct" && relation != "same")
    throw SpecError(c.where("relation"), "relation must be 'distinct' or 'same', not '" + relation + "'");
  std::vector<std::string> differing;
  for (size_t i = 0; i < std::max(first.size(), second.size()); ++i)
    if (i >= first.size() || i >= second.size())
      differing.push_back("line " + std::to_string(i + 1) + " is in one only");
    else if (!check_identity(first[i], second[i]).holds)
      differing.push_back("line " + std::to_string(i + 1) + ": (" + first_eq + ") - (" + second_eq + ") = " +
                          emit::to_text(canonical_simplify(first[i] - second[i]), th.notation.order));
  const bool same = differing.empty();
  o.thesis_tex = joined_tex(first, th.notation);
  o.thesis_text = joined_text(first, th.notation);
  o.derived_tex = joined_tex(second, th.notation);
  o.derived_text = joined_text(second, th.notation);
  o.verdict = (relation == "same") == same ? Verdict::Agrees : Verdict::StructureSlip;
  o.note = same ? "(" + second_eq + ") repeats (" + first_eq + ") line for line"
                : "(" + first_eq + ") and (" + second_eq + ") differ: " + [&] {
                    std::string s;
                    for (const auto& p : differing) s += (s.empty() ? "" : "; ") + p;
                    return s;
                  }();
  if (c.has("also")) o.note += "; " + c.string("also");
  else c.accept("also");
}

// notation: one quantity as each place writes it ({ place = "reading" }); the readings agree or not.
void check_notation(TomlTable& c, ClaimOutcome& o) {
  TomlTable r = c.table("readings");
  std::set<std::string> distinct;
  std::string shown;
  for (const auto& place : r.keys_in_file_order()) {
    std::string reading = r.string(place);
    shown += (shown.empty() ? "" : "; ") + place + ": " + reading;
    reading.erase(std::remove_if(reading.begin(), reading.end(), ::isspace), reading.end());
    distinct.insert(reading);
  }
  r.finish();
  if (distinct.empty()) throw SpecError(c.where("readings"), "no readings");
  o.verdict = distinct.size() == 1 ? Verdict::Agrees : Verdict::InconsistentNotation;
  o.thesis_text = shown;
  o.note = (distinct.size() == 1 ? "one reading: " : "inconsistent notation: ") + shown;
}

// text: a sentence of the thesis checked against a computation. `check` says which:
//   unstable_everywhere: the zero dynamics var'' = `acceleration` linearize at var = 0 to
//     var'' = a var; the text restricts non-minimum phase (a > 0, a root +sqrt(a)) to part of the
//     range (`qualified`), which follows only if some point of `over` is not unstable.
//   constant: `expression` must depend on parameters only (the proof treats it as constant).
void check_text(TomlTable& c, const Thesis& th, const Derivation& d, ClaimOutcome& o) {
  const std::string check = c.string("check");
  const SourcedText t = c.text(check == "constant" ? "expression" : "acceleration");
  const ex e = th.notation.resolve(parse_expression(t.text, *th.scope, t.where), {});
  if (check == "constant") {
    c.accept("qualified");
    std::vector<std::string> varying;
    for (const auto& [name, s] : symbols_in(e))
      if (!d.param_values.count(s)) varying.push_back(name);
    o.verdict = varying.empty() ? Verdict::Agrees : Verdict::DoesNotFollow;
    o.derived_tex = emit::to_latex(e, th.notation.order, 120);
    std::string v;
    for (const auto& n : varying) v += (v.empty() ? "" : ", ") + n;
    o.note = varying.empty() ? "depends on parameters only" : "not constant: depends on " + v;
    return;
  }
  if (check != "unstable_everywhere")
    throw SpecError(c.where("check"), "unknown text check '" + check + "' (known: unstable_everywhere, constant)");
  const std::string qualified = c.string("qualified");
  const SourcedText vt = c.text("variable");
  const ex var = parse_expression(vt.text, *th.scope, vt.where);
  const ex a = canonical_simplify(substitute(GiNaC::diff(e, GiNaC::ex_to<GiNaC::symbol>(var)), {{var, 0}}));
  // Every combination of the `over` values, the other parameters at their defaults.
  TomlTable over = c.table("over");
  std::vector<GiNaC::exmap> points{d.param_values};
  std::string axes;
  for (const auto& name : over.keys_in_file_order()) {
    if (!th.scope->contains(name) || !d.param_values.count(th.scope->lookup(name)))
      throw SpecError(over.where(name), "'" + name + "' is not a parameter");
    std::vector<GiNaC::exmap> next;
    for (const auto& p : points)
      for (double v : over.numbers(name)) {
        GiNaC::exmap q = p;
        q[th.scope->lookup(name)] = exact_value(v);
        next.push_back(q);
      }
    points = next;
    axes += (axes.empty() ? "" : " x ") + name;
  }
  over.finish();
  std::vector<std::string> stable_at;
  for (const auto& p : points) {
    const ex ap = GiNaC::evalf(substitute(a, p));
    if (!GiNaC::is_a<GiNaC::numeric>(ap)) throw SpecError(vt.where, "the linearization depends on more than parameters");
    if (!(GiNaC::ex_to<GiNaC::numeric>(ap) > 0)) stable_at.push_back(emit::to_text(substitute(a, p), th.notation.order));
  }
  o.derived_tex = emit::to_latex(var, th.notation.order) + "'' = " + emit::to_latex(a, th.notation.order) + "\\," +
                  emit::to_latex(var, th.notation.order);
  o.verdict = stable_at.empty() ? Verdict::DoesNotFollow : Verdict::Agrees;
  o.note = "zero dynamics linearize to " + emit::to_text(var, th.notation.order) + "'' = (" +
           emit::to_text(a, th.notation.order) + ")*" + emit::to_text(var, th.notation.order) + ": " +
           (stable_at.empty() ? "a root +sqrt(" + emit::to_text(a, th.notation.order) + ") > 0 at all " +
                                    std::to_string(points.size()) + " points of " + axes +
                                    ", so non-minimum phase throughout; the qualification '" + qualified + "' does not follow"
                              : "not unstable at " + std::to_string(stable_at.size()) + " of " +
                                    std::to_string(points.size()) + " points, consistent with '" + qualified + "'");
}

}  // namespace lawgen

#include "laws/thesis_comparison.hpp"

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

std::set<std::string> free_set(TomlTable& c) {
  std::set<std::string> f;
  if (c.has("free"))
    for (const auto& s : c.strings("free")) f.insert(s);
  else
    c.accept("free");
  return f;
}

namespace {

// Fails unless `e` is a function of `allowed` symbols and parameters only.
void require_only(const ex& e, const std::vector<ex>& allowed, const GiNaC::exmap& params, const Location& where,
                  const std::string& what) {
  for (const auto& [name, s] : symbols_in(e)) {
    bool ok = params.count(s) > 0;
    for (const auto& a : allowed) ok = ok || a.is_equal(s);
    if (!ok) throw SpecError(where, what + " still depends on '" + name + "' (give its meaning)");
  }
}

// The line against the thesis' own printed predecessor (`predecessor.thesis`, eq.
// `predecessor.eq`), with the thesis' printed choices ([thesis_law.define]; `choice`, printed in
// `choice_eq`, names the one that matters, if any): a line that differs from the derivation is a
// new slip or inherited; a line that agrees only with the corrected choice shows that the thesis
// computed with the corrected one, so the printed choice is a typo.
std::string against_printed(TomlTable& p, const Thesis& th, const ex& line, bool agrees_corrected) {
  const std::string from = p.string("eq");
  const std::string choice = p.optional_string("choice").value_or("");
  const std::string choice_eq = choice.empty() ? from : p.string("choice_eq");
  const SourcedText t = p.text("thesis");
  // Only the named choice takes its printed value: the others stay symbols, as in the printed line.
  GiNaC::exmap printed_choice;
  if (!choice.empty()) {
    if (!th.scope->contains(choice) || !th.printed.count(th.scope->lookup(choice)))
      throw SpecError(p.where("choice"), "'" + choice + "' has no printed value in [thesis_law.define]");
    printed_choice[th.scope->lookup(choice)] = th.printed.at(th.scope->lookup(choice));
  }
  const ex with_printed = canonical_simplify(substitute(parse_expression(t.text, *th.scope, t.where), printed_choice));
  const bool agrees_printed =
      check_identity(th.notation.resolve_with(line, th.printed), th.notation.resolve_with(with_printed, th.printed)).holds;
  const std::string printed = choice.empty() ? "the printed (" + from + ")" : "the printed " + choice + " of (" + choice_eq + ") in (" + from + ")";
  const std::string would = "with " + printed + " it would be " + emit::to_text(with_printed, th.notation.order);
  if (agrees_corrected && agrees_printed) return "agrees with the printed predecessors too";
  if (agrees_corrected && !choice.empty())
    return "agrees only with the corrected " + choice + ": " + would + ", so the thesis computed with the corrected " +
           choice + " and (" + choice_eq + ")'s printed " + choice + " is a typo";
  if (agrees_corrected) return "agrees only with the corrected predecessors: " + would;
  if (agrees_printed) return "inherited from (" + choice_eq + "): it agrees with " + printed;
  return "new slip: " + would + " (thesis - that = " +
         emit::to_text(canonical_simplify(th.notation.in_thesis_terms(
                           th.notation.resolve_with(line, th.printed) - th.notation.resolve_with(with_printed, th.printed), {})),
                       th.notation.order) +
         ")";
}

ClaimOutcome evaluate_claim(TomlTable& c, const Thesis& th, const Derivation& d, const std::vector<LawCheck>& checks) {
  const std::string eq = c.string("eq");
  const std::string what = c.string("what");
  const std::string kind = c.optional_string("kind").value_or("expression");
  const std::string lhs = c.optional_string("lhs").value_or("");
  const std::string lhs_tex = lhs.empty() ? "" : lhs + " = ";
  ClaimOutcome o;
  o.eq = eq;
  o.what = what;
  // What the source prints: `published` in a [source] comparison, `thesis` in the thesis'.
  const std::string printed = th.cite.empty() ? "thesis" : "published";
  auto thesis_text = [&](ClaimOutcome& out) {
    if (c.has(printed)) {
      const SourcedText t = c.text(printed);
      const ex e = parse_expression(t.text, *th.scope, t.where);
      out.thesis_tex = lhs_tex + emit::to_latex(e, th.notation.order);
      out.thesis_text = emit::to_text(e, th.notation.order);
    } else {
      c.accept(printed);
    }
    if (c.has("says")) out.thesis_tex = c.string("says");
    else c.accept("says");
  };
  auto step_of = [&]() { return c.string("step"); };

  if (kind == "expression" || kind == "equation") {
    const SourcedText t = c.text(printed);
    const ex thesis = parse_expression(t.text, *th.scope, t.where);
    const std::set<std::string> free = free_set(c);
    ex derived;
    if (kind == "expression") {
      const std::string q = c.string("quantity");
      try {
        derived = d.quantity(q);
      } catch (const std::out_of_range& e) {
        throw SpecError(c.where("quantity"), e.what());
      }
    } else {
      // thesis: lhs_expr = thesis. The derived right side is the left side in thesis terms.
      const SourcedText l = c.text("lhs_expr");
      const ex left = parse_expression(l.text, *th.scope, l.where);
      derived = th.notation.resolve(left, free);
    }
    c.accept("says");
    // fixed = false compares with the gains symbolic (a slip k for k1 vanishes at k = k1 = 1).
    ThesisNotation notation = th.notation;
    if (!c.boolean("fixed", true)) notation.fixed.clear();
    ClaimOutcome out = compare_claim(eq, what, lhs_tex, thesis, derived, notation, free);
    const std::string thesis_minus = "thesis - derived";
    if (!th.cite.empty() && out.note.rfind(thesis_minus, 0) == 0) out.note.replace(0, 6, "published");
    out.note = "checked against the corrected predecessors: " + out.note;
    if (auto pred = c.optional_table("predecessor")) {
      out.note += "; " + against_printed(*pred, th, thesis, out.verdict == Verdict::Agrees);
      pred->finish();
    }
    return out;
  }
  thesis_text(o);
  if (kind == "realizable") {
    const std::string s = step_of();
    auto it = d.realizations.find(s);
    if (it == d.realizations.end()) throw SpecError(c.where("step"), "no realize step named '" + s + "'");
    o.verdict = it->second.realizable ? Verdict::Agrees : Verdict::NotRealizable;
    o.note = it->second.explanation;
    o.derived_tex = it->second.realizable ? o.thesis_tex : "\\text{no input choice achieves this}";
  } else if (kind == "negative" && c.has("quantity")) {
    // V' of the thesis' own premises (a formal expression in free symbols): negative or not?
    const std::string q = c.string("quantity");
    ex v;
    try {
      v = d.quantity(q);
    } catch (const std::out_of_range& e) {
      throw SpecError(c.where("quantity"), e.what());
    }
    std::vector<ex> vars;
    for (const auto& [name, sym] : symbols_in(v))
      if (!d.param_values.count(sym)) vars.push_back(sym);
    const NegativityResult neg = check_negative(v, vars, d.param_values);
    o.verdict = neg.holds() ? Verdict::Agrees : Verdict::DoesNotFollow;
    o.note = neg.detail;
    o.derived_tex = lhs_tex + emit::to_latex(simplify_sign_products(canonical_simplify(v)), th.notation.order, 120);
    c.accept("step");
  } else if (kind == "negative") {
    const std::string s = step_of();
    auto it = d.negativity.find(s);
    if (it == d.negativity.end()) throw SpecError(c.where("step"), "no lyapunov step named '" + s + "'");
    o.verdict = it->second.holds() ? Verdict::Agrees : Verdict::DoesNotFollow;
    o.note = it->second.detail;
    o.derived_tex = "\\dot V = " + emit::to_latex(d.quantity(s + ".V_dot"), th.notation.order, 120);
  } else if (kind == "converges") {
    const std::string s = step_of();
    auto it = d.zero_dynamics.find(s);
    if (it == d.zero_dynamics.end()) throw SpecError(c.where("step"), "no zero_dynamics step named '" + s + "'");
    o.verdict = it->second.hurwitz ? Verdict::Agrees : Verdict::DoesNotFollow;
    o.note = "zero dynamics: " + it->second.summary();
  } else if (kind == "stable") {
    const std::string which = c.string("law"), model = c.string("model");
    const LawCheck* found = nullptr;
    for (const auto& lc : checks)
      if (lc.law == which && lc.model == model) found = &lc;
    if (!found) throw SpecError(c.where("law"), "no " + which + " law on model '" + model + "'");
    o.verdict = found->holds ? Verdict::Agrees : Verdict::DoesNotFollow;
    o.note = found->detail;
  } else if (kind == "label") {
    check_label(c, th, d, o);
  } else if (kind == "definition") {
    check_definition(c, th, d, o);
  } else if (kind == "structure") {
    check_structure(c, th, o);
  } else if (kind == "notation") {
    check_notation(c, o);
  } else if (kind == "text") {
    check_text(c, th, d, o);
  } else {
    throw SpecError(c.where("kind"), "unknown claim kind '" + kind +
                                         "' (known: expression, equation, realizable, negative, converges, stable, label, "
                                         "definition, structure, notation, text)");
  }
  return o;
}

}  // namespace

// --- the thesis' notation and claims -----------------------------------------------------------


Thesis read_thesis(Project& project, TomlTable& t, Scope& recipe_scope, const Derivation& d, bool published) {
  Thesis th;
  // A [source] names its publication (cite); the thesis' sections are numbered instead.
  th.cite = published ? t.string("cite") : "";
  th.section = th.cite.empty() ? t.string("section") : t.optional_string("section").value_or("");
  th.title = t.string("title");
  th.summary = t.optional_string("summary").value_or("");
  project.scopes.emplace_back(&recipe_scope);
  th.scope = &project.scopes.back();
  std::map<std::string, std::string> latex;
  if (auto l = t.optional_table("latex")) {
    for (const auto& k : l->keys_in_file_order()) latex[k] = l->string(k);
    l->finish();
  }
  if (t.has("symbols"))
    for (const auto& n : t.strings("symbols"))
      th.symbols.push_back(declare_symbol(*th.scope, n, t.where("symbols"), latex.count(n) ? latex.at(n) : ""));
  else
    t.accept("symbols");
  auto read_map = [&](const std::string& key, GiNaC::exmap& into, bool quantities) {
    auto table = t.optional_table(key);
    if (!table) return;
    for (const auto& k : table->keys_in_file_order()) {
      const ex sym = th.scope->contains(k) ? th.scope->lookup(k) : ex();
      if (!GiNaC::is_a<GiNaC::symbol>(sym)) throw SpecError(table->where(k), "'" + k + "' is not a declared symbol");
      if (quantities) {
        const std::string q = table->string(k);
        try {
          into[sym] = d.quantity(q);
        } catch (const std::out_of_range& e) {
          throw SpecError(table->where(k), e.what());
        }
      } else {
        const SourcedText text = table->text(k);
        into[sym] = parse_expression(text.text, *th.scope, text.where);
      }
    }
    table->finish();
  };
  read_map("meaning", th.notation.meaning, false);
  read_map("bind", th.notation.bound, true);
  read_map("display", th.notation.display, false);
  t.finish();
  for (const auto& s : d.ws.states) th.notation.order.order.push_back(s);
  // The thesis' displayed equations are for its own gains: the recipe's parameter defaults.
  for (const auto& p : d.params) th.notation.fixed[p.symbol] = exact_value(p.value);
  return th;
}

void finish_order(Thesis& th, const Derivation& d) {
  // Print thesis symbols in their declared order, after the design's states, with their LaTeX.
  auto& o = th.notation.order;
  std::set<std::string> seen;
  std::vector<ex> order;
  auto push = [&](const ex& s) {
    if (seen.insert(symbol_name(s)).second) order.push_back(s);
  };
  for (const auto& s : d.at_snapshot.states) push(s);
  for (const auto& s : o.order) push(s);
  for (const auto& s : th.symbols) push(s);
  o.order = order;
  for (const auto& s : o.order) o.latex.push_back({s, th.scope->latex_of(symbol_name(s))});
}


ClaimOutcome check_claim(TomlTable& c, const Thesis& th, const Derivation& d, const std::vector<LawCheck>& checks) {
  const bool final_law = c.boolean("final", false);
  ClaimOutcome o = evaluate_claim(c, th, d, checks);
  o.kind = c.optional_string("kind").value_or("expression");
  o.final_law = final_law;
  if (o.kind == "stable") {
    o.law = c.string("law");
    o.model = c.string("model");
  }
  return o;
}


// --- the law as the thesis prints it -----------------------------------------------------------

void read_printed_choices(TomlTable& tl, Thesis& th) {
  auto def = tl.optional_table("define");
  if (!def) return;
  for (const auto& k : def->keys_in_file_order()) {
    if (!th.scope->contains(k) || !GiNaC::is_a<GiNaC::symbol>(th.scope->lookup(k)))
      throw SpecError(def->where(k), "'" + k + "' is not a declared thesis symbol");
    const SourcedText text = def->text(k);
    th.printed[th.scope->lookup(k)] = parse_expression(text.text, *th.scope, text.where);
  }
  def->finish();
}


Law printed_on_design(const Derivation& d, const Thesis& th, TomlTable& t, const Law& base) {
  Law law = base;
  law.plant = d.design_model;
  for (const auto& u : d.design_inputs) {
    const SourcedText text = t.text(symbol_name(u));
    const ex e = th.notation.resolve_with(parse_expression(text.text, *th.scope, text.where), th.printed);
    const ex out = substitute(e, d.to_design);
    require_only(out, d.design_model->state_ex(), d.param_values, text.where, "the printed law");
    law.output.push_back(out);
  }
  t.finish();
  for (const auto& m : d.monitors) law.monitors.push_back({m.name, substitute(m.value, d.to_design)});
  attach_design_maps(d, law);
  return law;
}

Law printed_on_plant(const Derivation& d, const Thesis& th, TomlTable& t, const Law& base, const Plant& plant,
                     const Law* printed_design) {
  Law law = base;
  law.plant = &plant;
  GiNaC::exmap rules = th.printed;
  if (printed_design)
    for (size_t i = 0; i < d.design_inputs.size(); ++i)
      rules[d.design_inputs[i]] = substitute(printed_design->output[i], [&] {
        GiNaC::exmap back;  // design-model symbols -> the working states they came from
        for (const auto& [w, m] : d.to_design) back[m] = w;
        return back;
      }());
  if (auto st = t.optional_table("states")) {
    for (const auto& k : st->keys_in_file_order()) {
      const SourcedText text = st->text(k);
      rules[th.scope->lookup(k)] = parse_expression(text.text, *th.scope, text.where);
    }
    st->finish();
  }
  std::vector<ex> allowed = plant.state_ex();
  if (t.has("ctrl_states")) {
    for (const auto& n : t.strings("ctrl_states")) {
      const ex s = th.scope->contains(n) ? th.scope->lookup(n) : ex(declare_symbol(*th.scope, n, t.where("ctrl_states")));
      law.ctrl_state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(s));
      law.ctrl_init.push_back(0);
      allowed.push_back(s);
    }
  } else {
    t.accept("ctrl_states");
  }
  // One printed expression per name of `names`, from table `key`, resolved to plant terms.
  auto read = [&](const std::string& key, const std::vector<GiNaC::realsymbol>& names, const std::string& what,
                  std::vector<ex>& into) {
    TomlTable table = t.table(key);
    for (const auto& n : names) {
      const SourcedText text = table.text(n.get_name());
      const ex e = th.notation.resolve_with(parse_expression(text.text, *th.scope, text.where), rules);
      require_only(e, allowed, d.param_values, text.where, what);
      into.push_back(e);
    }
    table.finish();
  };
  read("inputs", plant.input, "the printed law", law.output);
  if (!law.ctrl_state.empty()) read("ctrl_rhs", law.ctrl_state, "the printed controller dynamics", law.ctrl_rhs);
  else t.accept("ctrl_rhs");
  t.finish();
  return law;
}

}  // namespace lawgen

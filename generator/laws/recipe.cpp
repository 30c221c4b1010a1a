#include "laws/recipe.hpp"

#include <set>

#include "check/definiteness.hpp"
#include "check/hurwitz.hpp"
#include "check/identity.hpp"
#include "emit/math_printer.hpp"
#include "laws/recipe_steps.hpp"
#include "model/integrator_chain.hpp"
#include "spec/parameters.hpp"
#include "spec/toml_table.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

std::string name_of(const ex& s) { return GiNaC::ex_to<GiNaC::symbol>(s).get_name(); }

// --- the model a recipe starts from ------------------------------------------------------------

const Plant& start_model(Project& project, TomlTable& t) {
  if (t.has("plant")) {
    const std::string name = t.string("plant");
    const Plant* p = project.find_plant(name);
    if (!p) throw SpecError(t.where("plant"), "no plant named '" + name + "'");
    t.finish();
    return *p;
  }
  const std::string kind = t.string("kind");
  if (kind != "integrator_chain")
    throw SpecError(t.where("kind"), "unknown model kind '" + kind + "' (known: integrator_chain; or plant = \"...\")");
  const std::string name = t.string("name");
  const long order = t.integer("order");
  if (order < 1 || order > 64) throw SpecError(t.where("order"), "order must be between 1 and 64");
  const std::string prefix = t.optional_string("state_prefix").value_or("x");
  const std::string input = t.optional_string("input").value_or("u");
  t.finish();
  if (Plant* existing = project.find_plant(name)) {
    if (existing->state.size() != static_cast<size_t>(order) || existing->input.size() != 1 ||
        existing->input[0].get_name() != input || existing->state[0].get_name() != prefix + "1")
      throw SpecError(t.where("name"), "model '" + name + "' is already defined differently");
    return *existing;
  }
  project.scopes.emplace_back(&project.root());
  Scope& scope = project.scopes.back();
  Plant p;
  try {
    p = make_integrator_chain(name, static_cast<int>(order), prefix, input, scope);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("name"), e.what());
  }
  p.source = "built-in model";
  project.plants.push_back(std::move(p));
  project.plant_scopes[name] = &scope;
  return project.plants.back();
}

// --- laws from the derivation ------------------------------------------------------------------

// The closed-loop field of `law` on its plant: plant states then controller states.
void closed_loop(const Law& law, std::vector<ex>& states, std::vector<ex>& field) {
  states = law.plant->state_ex();
  field = law.plant->field_with(law.output);
  for (size_t i = 0; i < law.ctrl_state.size(); ++i) {
    states.push_back(law.ctrl_state[i]);
    field.push_back(law.ctrl_rhs[i]);
  }
}

// Linearization of the closed loop at the origin: is the origin an equilibrium, and is it
// Hurwitz? The switching term of sign() has derivative 0 and is left out (it is recorded); sat()
// is linear near 0; laws with |s|^(1/2) are not differentiable there and are not linearized.
LawCheck linear_check(const Law& law, const std::string& which, const GiNaC::exmap& values) {
  LawCheck c;
  c.law = which;
  c.model = law.plant->name;
  c.what = "closed-loop linearization at the origin";
  std::vector<ex> states, field;
  closed_loop(law, states, field);
  // The plant at its origin, the controller at its initial state (the hover thrust of a dynamic
  // extension is g, not 0).
  GiNaC::exmap origin;
  for (const auto& s : states) origin[s] = 0;
  for (size_t i = 0; i < law.ctrl_state.size(); ++i) origin[law.ctrl_state[i]] = exact_value(law.ctrl_init[i]);
  const ex w = GiNaC::wild(0);
  bool switching = false, smooth = true;
  for (auto& f : field) {
    for_each_node(f, [&](const ex& x) {
      if (!GiNaC::is_a<GiNaC::function>(x)) return;
      const std::string n = GiNaC::ex_to<GiNaC::function>(x).get_name();
      switching = switching || n == "sign";
      smooth = smooth && n != "abs";
    });
    f = substitute(f, values).subs(sat(w) == w);
  }
  if (!smooth) {
    c.holds = false;
    c.decided = false;
    c.detail = "not differentiable at the origin (|s|^(1/2) terms); not linearized";
    return c;
  }
  std::string offset;
  for (size_t i = 0; i < states.size(); ++i) {
    const ex v = canonical_simplify(substitute(field[i], origin));
    if (!v.is_zero()) offset += (offset.empty() ? "" : ", ") + name_of(states[i]) + "' = " + emit::to_text(v);
  }
  if (!offset.empty()) {
    c.holds = false;
    c.detail = "the origin is not an equilibrium of the closed loop: " + offset + " there";
    return c;
  }
  try {
    const HurwitzResult h = routh_hurwitz(jacobian_at(field, states, origin));
    c.holds = h.hurwitz;
    c.detail = h.summary() + (switching ? " (switching terms sign(.) excluded)" : "");
  } catch (const std::invalid_argument& e) {
    c.holds = false;
    c.decided = false;
    c.detail = std::string("not decided: ") + e.what();
  }
  return c;
}

void add_law(Project& project, Law law) {
  for (const auto& other : project.laws)
    if (other.plant == law.plant && other.name == law.name)
      throw SpecError(Location{law.source, "law.name", 0, 0}, "a law named '" + law.qualified_name() + "' exists already");
  project.laws.push_back(std::move(law));
}

Law derived_on_start(const Derivation& d, const Law& base, const Plant& start) {
  Law law = base;
  law.plant = &start;
  const WorkingSystem& w = d.ws;
  for (const auto& u : w.plant_inputs) law.output.push_back(w.in_plant_terms(u));
  for (const auto& c : w.ctrl_states) {
    ex rhs;
    if (auto it = w.ctrl_dynamics.find(c); it != w.ctrl_dynamics.end()) {
      rhs = it->second;
    } else {
      int found = -1;
      for (size_t i = 0; i < w.states.size(); ++i)
        if (w.in_plant_terms(w.states[i]).is_equal(c)) found = static_cast<int>(i);
      if (found < 0) throw DerivationError("controller state '" + name_of(c) + "' is not a coordinate of the design");
      rhs = w.rhs[static_cast<size_t>(found)];
    }
    law.ctrl_state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(c));
    law.ctrl_rhs.push_back(w.in_plant_terms(rhs));
    const ex init = d.ctrl_init.count(name_of(c)) ? d.ctrl_init.at(name_of(c)) : ex(0);
    law.ctrl_init_expr.push_back(init);
    law.ctrl_init.push_back(GiNaC::ex_to<GiNaC::numeric>(substitute(init, d.param_values).evalf()).to_double());
  }
  for (const auto& m : d.monitors) law.monitors.push_back({m.name, w.in_plant_terms(m.value)});
  return law;
}

// The maps between the true plant's state and the design model's, when both are pure
// coordinate changes (no controller states involved).
void attach_design_maps(const Derivation& d, Law& law) {
  const WorkingSystem& w = d.at_snapshot;
  if (w.plant_state.empty()) return;  // a normal form without a known inverse
  std::vector<ex> from, to;
  for (const auto& s : w.states) from.push_back(w.in_plant_terms(s));
  for (const auto& x : w.plant_state) to.push_back(substitute(x, d.to_design));
  for (const auto& c : w.ctrl_states)
    for (const auto& e : from)
      if (contains_symbol(e, c)) return;
  law.true_plant = w.plant;
  law.design_from_plant = from;
  law.plant_from_design = to;
}

// The law on the design model: the inputs the design model had when it was declared, as chosen
// since, in the model's own symbols.
Law derived_on_design(const Derivation& d, const Law& base) {
  Law law = base;
  law.plant = d.design_model;
  const WorkingSystem& w = d.ws;
  for (const auto& u : d.design_inputs) {
    auto it = w.realized.find(u);
    if (it == w.realized.end()) throw DerivationError("the design model's input '" + name_of(u) + "' is never chosen");
    law.output.push_back(substitute(it->second, d.to_design));
  }
  for (const auto& c : w.ctrl_states) {
    if (d.to_design.count(c)) continue;  // a state of the design model itself
    const int i = w.index_of(c);
    law.ctrl_state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(c));
    law.ctrl_rhs.push_back(substitute(w.rhs[static_cast<size_t>(i)], d.to_design));
    law.ctrl_init.push_back(0);
  }
  for (const auto& m : d.monitors) law.monitors.push_back({m.name, substitute(m.value, d.to_design)});
  attach_design_maps(d, law);
  return law;
}

// --- the thesis' notation and claims -----------------------------------------------------------

struct Thesis {
  std::string section, title, summary;
  Scope* scope = nullptr;
  std::vector<ex> symbols;  // declared thesis symbols, in order
  ThesisNotation notation;
  GiNaC::exmap printed;  // [thesis_law.define]: thesis symbols -> the thesis' own printed choices
};

Thesis read_thesis(Project& project, TomlTable& t, Scope& recipe_scope, const Derivation& d) {
  Thesis th;
  th.section = t.string("section");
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
    if (seen.insert(name_of(s)).second) order.push_back(s);
  };
  for (const auto& s : d.at_snapshot.states) push(s);
  for (const auto& s : o.order) push(s);
  for (const auto& s : th.symbols) push(s);
  o.order = order;
  for (const auto& s : o.order) o.latex.push_back({s, th.scope->latex_of(name_of(s))});
}

std::set<std::string> free_set(TomlTable& c) {
  std::set<std::string> f;
  if (c.has("free"))
    for (const auto& s : c.strings("free")) f.insert(s);
  else
    c.accept("free");
  return f;
}

ClaimOutcome evaluate_claim(TomlTable& c, const Thesis& th, const Derivation& d, const std::vector<LawCheck>& checks);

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

ClaimOutcome evaluate_claim(TomlTable& c, const Thesis& th, const Derivation& d, const std::vector<LawCheck>& checks) {
  const std::string eq = c.string("eq");
  const std::string what = c.string("what");
  const std::string kind = c.optional_string("kind").value_or("expression");
  const std::string lhs = c.optional_string("lhs").value_or("");
  const std::string lhs_tex = lhs.empty() ? "" : lhs + " = ";
  ClaimOutcome o;
  o.eq = eq;
  o.what = what;
  auto thesis_text = [&](ClaimOutcome& out) {
    if (c.has("thesis")) {
      const SourcedText t = c.text("thesis");
      const ex e = parse_expression(t.text, *th.scope, t.where);
      out.thesis_tex = lhs_tex + emit::to_latex(e, th.notation.order);
      out.thesis_text = emit::to_text(e, th.notation.order);
    } else {
      c.accept("thesis");
    }
    if (c.has("says")) out.thesis_tex = c.string("says");
    else c.accept("says");
  };
  auto step_of = [&]() { return c.string("step"); };

  if (kind == "expression" || kind == "equation") {
    const SourcedText t = c.text("thesis");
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
    if (!c.boolean("fixed", true)) {
      ThesisNotation symbolic = th.notation;
      symbolic.fixed.clear();
      return compare_claim(eq, what, lhs_tex, thesis, derived, symbolic, free);
    }
    return compare_claim(eq, what, lhs_tex, thesis, derived, th.notation, free);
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
  } else {
    throw SpecError(c.where("kind"), "unknown claim kind '" + kind +
                                         "' (known: expression, equation, realizable, negative, converges, stable)");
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

// Fails unless `e` is a function of `allowed` symbols and parameters only.
void require_only(const ex& e, const std::vector<ex>& allowed, const GiNaC::exmap& params, const Location& where,
                  const std::string& what) {
  for (const auto& [name, s] : symbols_in(e)) {
    bool ok = params.count(s) > 0;
    for (const auto& a : allowed) ok = ok || a.is_equal(s);
    if (!ok) throw SpecError(where, what + " still depends on '" + name + "' (give its meaning)");
  }
}

Law printed_on_design(const Derivation& d, const Thesis& th, TomlTable& t, const Law& base) {
  Law law = base;
  law.plant = d.design_model;
  for (const auto& u : d.design_inputs) {
    const SourcedText text = t.text(name_of(u));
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

std::vector<std::string> definition_lines(const Derivation& d, const std::string& how) {
  std::vector<std::string> out{how};
  for (const auto& s : d.steps) out.push_back("  step " + s.name + " (" + s.kind + "): " + s.title);
  for (const auto& a : d.ws.assumptions) out.push_back("  ASSUMES (not realizable on the plant): " + a);
  return out;
}

}  // namespace

void load_recipe(Project& project, const std::string& path, const std::string& label, Overrides& overrides) {
  toml::table doc = TomlTable::parse_file(path);
  TomlTable root(doc, path, "");

  TomlTable head = root.table("law");
  Law base;
  base.name = head.string("name");
  {
    std::string why;
    if (!is_valid_symbol_name(base.name, &why)) throw SpecError(head.where("name"), "not a valid law name: " + why);
  }
  base.title = head.optional_string("title").value_or(base.name);
  base.source = label;
  const bool emits = head.boolean("emit", true);  // false: a comparison only (the thesis' model)
  // Designs outside the thesis may share a group in the report's summary ("flat").
  const std::string report_group = head.optional_string("report").value_or("");
  const std::string report_title = head.optional_string("report_title").value_or("");
  head.finish();

  TomlTable model = root.table("model");
  const Plant& start = start_model(project, model);
  project.scopes.emplace_back(project.plant_scopes.at(start.name));
  Scope& scope = project.scopes.back();

  Derivation d;
  d.ws = working_system_of(start);
  for (const auto& p : start.params) d.param_values[p.symbol] = exact_value(p.value);
  if (auto params = root.optional_table("parameters")) {
    d.params = read_parameters(*params, scope, overrides);
    params->finish();
  }
  for (const auto& p : d.params) {
    if (start.find_param(p.name)) throw SpecError(p.where, "'" + p.name + "' is a parameter of the plant already");
    d.param_values[p.symbol] = exact_value(p.value);
  }

  StepContext ctx{project, d, scope, overrides};
  // [ctrl_init]: initial values of controller states, expressions of the parameters' defaults
  // (the extended thrust starts at the hover value g, away from its singular value 0).
  std::vector<std::pair<std::string, SourcedText>> ctrl_init;
  if (auto ci = root.optional_table("ctrl_init")) {
    for (const auto& k : ci->keys_in_file_order()) ctrl_init.push_back({k, ci->text(k)});
    ci->finish();
  }
  if (auto latex = root.optional_table("latex")) {
    for (const auto& k : latex->keys_in_file_order()) ctx.latex[k] = latex->string(k);
    latex->finish();
  }
  for (auto& step : root.tables("step")) run_step(ctx, step);
  for (const auto& inc : ctx.included) {
    register_source(project, inc);
    base.also_from.push_back(source_label(project.spec_path, inc));
  }
  for (const auto& [name, text] : ctrl_init) {
    const ex e = parse_expression(text.text, scope, text.where);
    const ex v = substitute(e, d.param_values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw SpecError(text.where, "must depend on parameters only");
    bool found = false;
    for (const auto& c : d.ws.ctrl_states) found = found || name_of(c) == name;
    if (!found) throw SpecError(text.where, "'" + name + "' is not a controller state of this design");
    d.ctrl_init[name] = e;
  }
  if (emits && !d.ws.inputs.empty()) {
    std::string names;
    for (const auto& u : d.ws.inputs) names += (names.empty() ? "" : ", ") + name_of(u);
    throw SpecError(root.where("step"), "the derivation leaves inputs free: " + names);
  }
  base.params = d.params;

  const bool compare = root.has("thesis_law");
  DesignRecord record;
  record.source = label;
  record.assumptions = d.ws.assumptions;

  std::vector<Law> laws;
  std::vector<std::string> which;
  if (emits) {
    Law l = derived_on_start(d, base, start);
    l.name = base.name + (compare ? "_derived" : "");
    l.title = base.title + (compare ? " — as derived by lawgen" : "");
    l.definition = definition_lines(d, "Derived by lawgen from " + label + " on " + start.name + ":");
    laws.push_back(std::move(l));
    which.push_back("derived");
  }
  if (emits && d.design_model) {
    Law l = derived_on_design(d, base);
    l.name = base.name + (compare ? "_derived" : "");
    l.title = base.title + (compare ? " — as derived by lawgen" : "") + ", on the design model";
    l.definition = definition_lines(d, "Derived by lawgen from " + label + " on the design model " + d.design_model->name + ":");
    laws.push_back(std::move(l));
    which.push_back("derived");
  }

  std::optional<Thesis> thesis;
  if (auto t = root.optional_table("thesis")) {
    thesis = read_thesis(project, *t, scope, d);
    finish_order(*thesis, d);
    record.section = thesis->section;
    record.title = thesis->title;
    record.summary = thesis->summary;
  } else {
    record.title = base.title;
    record.section = report_group;
    record.group_title = report_title;
  }

  if (compare) {
    if (!thesis) throw SpecError(root.where("thesis_law"), "[thesis_law] needs a [thesis] section");
    TomlTable tl = root.table("thesis_law");
    const std::string title = tl.optional_string("title").value_or(base.title + " — as printed in the thesis");
    read_printed_choices(tl, *thesis);
    std::optional<Law> on_design;
    if (auto dm = tl.optional_table("design_model")) {
      if (!d.design_model) throw SpecError(tl.where("design_model"), "the recipe declares no design model");
      on_design = printed_on_design(d, *thesis, *dm, base);
      on_design->name = base.name + "_printed";
      on_design->title = title + ", on the design model";
      on_design->definition = {"The law as the thesis prints it (" + label + "), on the design model " +
                               d.design_model->name + "."};
    }
    if (auto pl = tl.optional_table("plant")) {
      Law l = printed_on_plant(d, *thesis, *pl, base, start, on_design ? &*on_design : nullptr);
      l.name = base.name + "_printed";
      l.title = title;
      l.definition = {"The law as the thesis prints it (" + label + "), on " + start.name + "."};
      laws.push_back(std::move(l));
      which.push_back("thesis");
    }
    if (on_design) {
      laws.push_back(std::move(*on_design));
      which.push_back("thesis");
    }
    tl.finish();
  }

  for (size_t i = 0; i < laws.size(); ++i) {
    GiNaC::exmap values = d.param_values;
    record.law_checks.push_back(linear_check(laws[i], which[i], values));
    record.laws.push_back(laws[i].qualified_name());
  }

  if (thesis) {
    if (root.has("claim"))
      for (auto& c : root.tables("claim")) {
        record.claims.push_back(check_claim(c, *thesis, d, record.law_checks));
        c.finish();
      }
    else
      root.accept("claim");
  } else if (root.has("claim")) {
    throw SpecError(root.where("claim"), "claims need a [thesis] section");
  }
  root.finish();

  record.steps = d.steps;
  for (auto& l : laws) add_law(project, std::move(l));
  project.designs.push_back(std::move(record));
}

}  // namespace lawgen

// Step kinds that choose inputs: realize, surface, sliding_mode, backstepping, and the design model
// snapshot they may be taken on.
#include "laws/step_support.hpp"

#include <algorithm>
#include <stdexcept>

#include "check/identity.hpp"
#include "laws/backstepping.hpp"
#include "laws/reaching_law.hpp"
#include "laws/realize.hpp"
#include "laws/sliding_surface.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::steps {

using GiNaC::ex;

// --- realize -----------------------------------------------------------------------------------

// "x2'" (a state's derivative) or "s1'" (a surface's), or a plain expression.
ex equation_lhs(StepContext& c, const std::string& text, const Location& where) {
  std::string s = text;
  while (!s.empty() && s.back() == ' ') s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(0, 1);
  if (!s.empty() && s.back() == '\'') {
    const std::string name = s.substr(0, s.size() - 1);
    auto q = c.d.ledger.find(name + ".s_dot");
    if (q != c.d.ledger.end()) return substitute(q->second, c.d.ws.realized);
    const ex sym = symbol_named(c, name, where);
    const int i = c.d.ws.index_of(sym);
    if (i >= 0) return c.d.ws.rhs[static_cast<size_t>(i)];
    throw SpecError(where, "'" + name + "' is neither a state nor a surface");
  }
  return step_expression(c, {s, where});
}

void realize_step(StepContext& c, TomlTable& t, StepRecord& r) {
  std::vector<ex> virt;
  if (t.has("virtual")) virt = symbols_list(c, t, "virtual", true);
  else t.accept("virtual");
  // An unknown may be new: the thesis' omega in Theorem 1 is a symbol the dynamics never see.
  const std::vector<ex> unknowns = symbols_list(c, t, "unknowns", true);
  const std::string on_failure = t.optional_string("on_failure").value_or("report");
  if (on_failure != "report" && on_failure != "assume")
    throw SpecError(t.where("on_failure"), "must be \"report\" or \"assume\"");
  std::vector<RequestedEquation> eqs;
  std::vector<int> states;  // state index of each lhs, -1 for surfaces
  const Location ew = t.where("equations");
  for (const auto& text : t.strings("equations")) {
    const auto eq = text.find('=');
    if (eq == std::string::npos) throw SpecError(ew, "'" + text + "' is not an equation");
    const std::string lhs = text.substr(0, eq);
    RequestedEquation re;
    re.lhs = equation_lhs(c, lhs, ew);
    re.target = step_expression(c, {text.substr(eq + 1), ew});
    re.label = text;
    std::string n = lhs;
    n.erase(std::remove(n.begin(), n.end(), ' '), n.end());
    int idx = -1;
    if (!n.empty() && n.back() == '\'' && c.scope.contains(n.substr(0, n.size() - 1)))
      idx = c.d.ws.index_of(c.scope.lookup(n.substr(0, n.size() - 1)));
    states.push_back(idx);
    eqs.push_back(re);
  }
  Realization res;
  try {
    res = realize(eqs, unknowns);
  } catch (const std::invalid_argument& e) {
    throw SpecError(ew, e.what());
  }
  c.d.realizations[r.name] = res;
  for (size_t j = 0; j < res.solution.size(); ++j) {
    c.d.record(r.name + ".solution." + symbol_name(unknowns[j]), res.solution[j]);
    r.math.push_back(tex_name(c, unknowns[j]) + " = " + tex(c, res.solution[j]) +
                     (res.realizable ? "" : "\\quad\\text{(least squares)}"));
  }
  for (size_t i = 0; i < res.residual.size(); ++i) c.d.record(r.name + ".residual." + std::to_string(i), res.residual[i]);
  r.notes.push_back(res.explanation + ".");
  if (!res.realizable && !res.residual.empty()) {
    std::string rs;
    for (size_t i = 0; i < res.residual.size(); ++i)
      if (!res.residual[i].is_zero()) rs += (rs.empty() ? "" : "; ") + eqs[i].label + " misses by " + emit::to_text(res.residual[i]);
    if (!rs.empty()) r.notes.push_back("With the least-squares choice: " + rs + ".");
  }
  auto record_plant_inputs = [&] {
    for (size_t i = 0; i < c.d.ws.plant_inputs.size(); ++i)
      c.d.record(r.name + ".input." + c.d.ws.plant->input[i].get_name(), c.d.ws.plant_inputs[i]);
  };
  if (res.realizable && res.unique) {
    GiNaC::exmap sol;
    for (size_t j = 0; j < unknowns.size(); ++j) sol[unknowns[j]] = res.solution[j];
    for (size_t i = 0; i < eqs.size(); ++i) c.d.record(r.name + ".achieved." + std::to_string(i), substitute(eqs[i].lhs, sol));
    c.d.ws.substitute_inputs(sol);
    for (const auto& v : virt) c.d.ws.inputs.push_back(v);
    record_rhs(c, r.name, r);
    record_plant_inputs();
  } else if (!res.realizable && on_failure == "assume") {
    if (res.solution.empty()) throw SpecError(t.where(), "cannot assume: no least-squares solution (rank-deficient inputs)");
    GiNaC::exmap sol;
    for (size_t j = 0; j < unknowns.size(); ++j) sol[unknowns[j]] = res.solution[j];
    c.d.ws.substitute_inputs(sol);
    std::string assumed;
    for (size_t i = 0; i < eqs.size(); ++i) {
      if (states[i] < 0) throw SpecError(ew, "only state equations can be assumed");
      c.d.ws.rhs[static_cast<size_t>(states[i])] = eqs[i].target;
      assumed += (assumed.empty() ? "" : ", ") + eqs[i].label;
    }
    for (const auto& v : virt) c.d.ws.inputs.push_back(v);
    c.d.ws.assumptions.push_back(assumed + " (step '" + r.name + "')");
    r.notes.push_back("The design continues on a model that assumes " + assumed +
                      ": from here on it is a design model, not the aircraft.");
    record_rhs(c, r.name, r);
    record_plant_inputs();
  }
}

// --- sliding surfaces --------------------------------------------------------------------------

// The surface's characteristic polynomial from exactly one of lambda, poles and coefficients
// (laws/sliding_surface.hpp), as its coefficients on the chain of `n` states.
std::vector<ex> surface_coefficients(StepContext& c, TomlTable& t, size_t n) {
  std::vector<std::string> given;
  for (const char* key : {"lambda", "poles", "coefficients"})
    if (t.has(key)) given.push_back(key);
  if (given.size() != 1) {
    const Location w = given.empty() ? t.where("lambda") : t.where(given[1]);
    throw SpecError(w, given.empty() ? "the surface needs one of lambda, poles or coefficients"
                                     : "give one of lambda, poles and coefficients, not both " + given[0] + " and " + given[1]);
  }
  for (const char* key : {"lambda", "poles", "coefficients"}) t.accept(key);
  if (given[0] == "lambda") return hurwitz_surface_coefficients(n, constant_expression(c, t.expression("lambda"), "lambda"));
  const std::string what = given[0] == "poles" ? "pole" : "coefficient";
  std::vector<ex> entries = constant_list(c, t, given[0], what);
  if (entries.size() + 1 != n)
    throw SpecError(t.where(given[0]), "needs " + std::to_string(n - 1) + " " + what + (n == 2 ? "" : "s") + " on a chain of " +
                                           std::to_string(n) + " states, got " + std::to_string(entries.size()));
  if (given[0] == "poles") return coefficients_of_poles(entries);
  entries.push_back(1);
  return entries;
}

SlidingSurface surface_of(StepContext& c, TomlTable& t) {
  std::vector<ex> chain;
  for (const auto& n : t.strings("chain")) chain.push_back(state_named(c, n, t.where("chain")));
  if (chain.empty()) throw SpecError(t.where("chain"), "a sliding surface needs at least one state");
  const std::vector<ex> coefficients = surface_coefficients(c, t, chain.size());
  try {
    return sliding_surface(c.d.ws, chain, coefficients);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("chain"), e.what());
  }
}

void surface(StepContext& c, TomlTable& t, StepRecord& r) {
  const SlidingSurface s = surface_of(c, t);
  c.d.record(r.name + ".s", s.s);
  c.d.record(r.name + ".s_dot", s.s_dot);
  c.d.monitors.push_back({r.name, s.s});
  export_name(c, r.name, s.s, t.where());
  r.math.push_back(r.name + " = " + tex(c, s.s));
  r.math.push_back(dot(r.name) + " = " + tex(c, s.s_dot));
  const std::string order = std::to_string(s.chain.size() - 1);
  const std::string checked = " on an integrator chain whose links were checked by differentiation; on " + r.name + " = 0 ";
  r.notes.push_back(t.has("lambda") ? "Hurwitz surface (lambda + d/dt)^" + order + checked + "every root of the chain is at -lambda."
                    : t.has("poles") ? "Surface of order " + order + " by its poles" + checked + "the chain's roots are the poles, negated."
                                     : "Surface of order " + order + " by its coefficients" + checked +
                                           "the chain's roots are those of its characteristic polynomial.");
}

ReachingKind reaching_kind(TomlTable& t) {
  const std::string k = t.string("reaching");
  if (k == "sign") return ReachingKind::SignLinear;
  if (k == "boundary_layer") return ReachingKind::BoundaryLayer;
  if (k == "super_twisting") return ReachingKind::SuperTwisting;
  throw SpecError(t.where("reaching"), "unknown reaching law '" + k + "' (known: sign, boundary_layer, super_twisting)");
}

// `gains` in make_reaching_law's order: positional (["k", "q"]) or named ({ k = "k", q = "q" }).
std::vector<ex> reaching_gains(StepContext& c, TomlTable& t, ReachingKind kind) {
  if (!t.table_node_is_table("gains")) return constant_list(c, t, "gains", "gain");
  const std::vector<std::string> names = reaching_gain_names(kind);
  const std::string law = "the " + reaching_kind_name(kind) + " reaching law (its gains: " + reaching_gain_list(kind) + ")";
  TomlTable named = t.table("gains");
  for (const auto& key : named.keys_in_file_order())
    if (std::find(names.begin(), names.end(), key) == names.end())
      throw SpecError(named.where(key), "unknown gain '" + key + "' of " + law);
  std::vector<ex> gains;
  for (const auto& n : names) {
    if (!named.has(n)) throw SpecError(named.where(n), "missing gain '" + n + "' of " + law);
    gains.push_back(constant_expression(c, named.expression(n), "gain"));
  }
  return gains;
}

void sliding_mode(StepContext& c, TomlTable& t, StepRecord& r) {
  const SlidingSurface s = surface_of(c, t);
  const ex input = symbol_named(c, t.string("input"), t.where("input"));
  const ReachingKind kind = reaching_kind(t);
  const std::vector<ex> gains = reaching_gains(c, t, kind);
  ex twisting;
  if (kind == ReachingKind::SuperTwisting) twisting = declare_or_reuse(c, t.string("twisting_state"), t.where("twisting_state"));
  else t.accept("twisting_state");
  ReachingLaw law;
  try {
    law = make_reaching_law(kind, s.s, gains, c.d.param_values, twisting);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("gains"), e.what());
  }
  if (!law.condition_holds)
    throw SpecError(t.where("gains"), "the reaching condition fails at the gains' values: " + law.condition);
  Realization res;
  try {
    res = realize({{s.s_dot, law.target, r.name + "' = target"}}, {input});
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("input"), e.what());
  }
  if (!res.realizable || !res.unique)
    throw SpecError(t.where("input"), "the input '" + symbol_name(input) + "' cannot impose the reaching law: " + res.explanation);
  c.d.realizations[r.name] = res;
  c.d.record(r.name + ".s", s.s);
  c.d.record(r.name + ".s_dot", s.s_dot);
  c.d.record(r.name + ".target", law.target);
  c.d.record(r.name + ".solution", res.solution[0]);
  // The reaching condition s s' in the surface variable itself (how the thesis writes V', and
  // what an adaptive step's V' sums), with the symbol `surface_symbol` (or one named after the
  // step) standing for s.
  const bool named = t.has("surface_symbol");
  const ex sigma = named ? declare_or_reuse(c, t.string("surface_symbol"), t.where("surface_symbol"))
                         : ex(GiNaC::realsymbol(r.name));
  if (!named) t.accept("surface_symbol");
  const ReachingLaw in_sigma = make_reaching_law(kind, sigma, gains, c.d.param_values, twisting);
  const ex reaching_in_s = simplify_sign_products((sigma * in_sigma.target).expand());
  c.d.record(r.name + ".surface_symbol", sigma);
  c.d.record(r.name + ".reaching_in_s", reaching_in_s);
  c.d.record(r.name + ".target_in_s", in_sigma.target);
  c.d.record(r.name + ".reaching", named ? reaching_in_s : simplify_sign_products((s.s * law.target).expand()));
  c.d.monitors.push_back({r.name, s.s});
  export_name(c, r.name, s.s, t.where());
  c.d.ws.substitute_inputs({{input, res.solution[0]}});
  for (size_t k = 0; k < law.ctrl_states.size(); ++k) {
    c.d.ws.states.push_back(law.ctrl_states[k]);
    c.d.ws.rhs.push_back(law.ctrl_rhs[k]);
    c.d.ws.to_plant[law.ctrl_states[k]] = law.ctrl_states[k];
    c.d.ws.ctrl_states.push_back(law.ctrl_states[k]);
  }
  r.math.push_back(r.name + " = " + tex(c, s.s));
  r.math.push_back(dot(r.name) + " = " + tex(c, s.s_dot));
  r.math.push_back(tex_name(c, input) + " = " + tex(c, res.solution[0]));
  r.math.push_back(dot(r.name) + " = " + tex(c, law.target));
  r.notes.push_back("Reaching law: " + reaching_kind_name(kind) + "; condition checked at the default gains: " + law.condition + ".");
}

// --- backstepping ------------------------------------------------------------------------------

void backstepping(StepContext& c, TomlTable& t, StepRecord& r) {
  std::vector<ex> chain_states;
  for (const auto& n : t.strings("chain")) chain_states.push_back(state_named(c, n, t.where("chain")));
  const ex input = symbol_named(c, t.string("input"), t.where("input"));
  std::vector<ex> rhs;
  for (const auto& s : chain_states) rhs.push_back(c.d.ws.rhs[static_cast<size_t>(c.d.ws.index_of(s))]);
  StrictFeedbackChain chain;
  try {
    chain = as_strict_feedback(chain_states, rhs, input);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("chain"), e.what());
  }
  const std::vector<ex> gains = constant_list(c, t, "gains", "gain");
  if (gains.size() != chain.order())
    throw SpecError(t.where("gains"), "needs " + std::to_string(chain.order()) + " gains, got " + std::to_string(gains.size()));
  const BacksteppingDesign d = backstep(chain, gains);
  const BacksteppingCheck check = verify_backstepping(d);
  if (!check.error_dynamics.holds || !check.lyapunov_rate.holds)
    throw DerivationError("backstepping identities fail: " + check.error_dynamics.witness + " " + check.lyapunov_rate.witness);

  // The quantities the thesis displays along the recursion (thesis: x1 = e1, z_k = e_{k+1}).
  const size_t n = chain.order();
  LieDerivative along(chain.states, chain.field());
  GiNaC::exmap e_of;
  for (size_t i = 0; i < n; ++i) e_of[d.error_symbols[i]] = d.error[i];
  std::vector<ex> closed(n), open(n);
  for (size_t i = 0; i < n; ++i) {
    closed[i] = substitute(d.error_dynamics[i], e_of);
    open[i] = chain.field()[i] - (i == 0 ? ex(0) : along(d.virtual_control[i - 1]));
  }
  ex vsum = 0;
  for (size_t i = 0; i < n; ++i) {
    const std::string k = std::to_string(i + 1);
    c.d.record(r.name + ".alpha" + k, d.virtual_control[i]);
    c.d.record(r.name + ".e" + k, d.error[i]);
    c.d.record(r.name + ".e" + k + "_dot_open", open[i]);
    c.d.record(r.name + ".e" + k + "_dot", closed[i]);
    c.d.record(r.name + ".V" + k + "_dot_open", vsum + d.error[i] * open[i]);
    vsum += d.error[i] * closed[i];
    c.d.record(r.name + ".V" + k + "_dot", vsum);
    c.d.monitors.push_back({monitor_name(c, r.name, "e" + k), d.error[i]});
  }
  c.d.record(r.name + ".u", d.control());
  c.d.record(r.name + ".V", d.lyapunov);
  c.d.monitors.push_back({monitor_name(c, r.name, "V"), d.lyapunov});
  c.d.ws.substitute_inputs({{input, d.control()}});

  r.math.push_back("e_1 = " + tex(c, chain.states[0]) + ",\\quad \\alpha_1 = " + tex(c, d.virtual_control[0]));
  for (size_t i = 1; i < n; ++i)
    r.math.push_back("e_{" + std::to_string(i + 1) + "} = " + tex_name(c, chain.states[i]) + " - \\alpha_{" +
                     std::to_string(i) + "},\\quad \\alpha_{" + std::to_string(i + 1) + "} = " +
                     tex(c, d.virtual_control[i].expand()));
  r.math.push_back("\\dot{e} = A_e e,\\quad V = \\tfrac12 \\sum_i e_i^2,\\quad \\dot V = -\\sum_i c_i e_i^2");
  r.notes.push_back("The last virtual control is the law for " + symbol_name(input) +
                    ". Closed-loop error dynamics: " + check.error_dynamics.how() + "; V' identity: " +
                    check.lyapunov_rate.how() + ".");
}

// --- design model ------------------------------------------------------------------------------

void design_model(StepContext& c, TomlTable& t, StepRecord& r) {
  const std::string name = t.string("model");
  const std::string title = t.optional_string("model_title").value_or(r.title);
  if (c.d.design_model) throw SpecError(t.where("model"), "a recipe has one design model");
  WorkingSystem& w = c.d.ws;
  Plant* existing = c.project.find_plant(name);
  if (!existing) {
    Plant p;
    p.name = name;
    p.title = title;
    p.source = "design model";
    c.project.scopes.emplace_back(&c.project.root());
    Scope& scope = c.project.scopes.back();
    GiNaC::exmap rename;
    for (const auto& s : w.states) {
      p.state.push_back(scope.declare(symbol_name(s), c.scope.latex_of(symbol_name(s))));
      rename[s] = p.state.back();
    }
    for (const auto& u : w.inputs) {
      p.input.push_back(scope.declare(symbol_name(u), c.scope.latex_of(symbol_name(u))));
      rename[u] = p.input.back();
    }
    for (const auto& e : w.rhs) p.rhs.push_back(substitute(e, rename));
    for (const auto& s : p.state) p.state_latex.push_back(scope.latex_of(s.get_name()));
    for (const auto& s : p.input) p.input_latex.push_back(scope.latex_of(s.get_name()));
    for (const auto& [sym, v] : symbols_in(GiNaC::lst(p.rhs.begin(), p.rhs.end())))
      for (const auto& prm : c.d.ws.plant->params)
        if (GiNaC::ex(prm.symbol).is_equal(v)) p.params.push_back(prm);
    if (!p.params.empty()) throw SpecError(t.where("model"), "a design model with plant parameters is not supported yet");
    c.project.plants.push_back(std::move(p));
    c.project.plant_scopes[name] = &scope;
    existing = &c.project.plants.back();
  }
  // Same states, inputs and (renamed) equations, or it is a different model under the same name.
  if (existing->state.size() != w.states.size() || existing->input.size() != w.inputs.size())
    throw SpecError(t.where("model"), "design model '" + name + "' exists with other dimensions");
  c.d.to_design.clear();
  for (size_t i = 0; i < w.states.size(); ++i) {
    if (existing->state[i].get_name() != symbol_name(w.states[i]))
      throw SpecError(t.where("model"), "design model '" + name + "' names its states differently");
    c.d.to_design[w.states[i]] = existing->state[i];
  }
  for (size_t i = 0; i < w.inputs.size(); ++i) c.d.to_design[w.inputs[i]] = existing->input[i];
  for (size_t i = 0; i < w.rhs.size(); ++i)
    if (!check_identity(substitute(w.rhs[i], c.d.to_design), existing->rhs[i]).holds)
      throw SpecError(t.where("model"), "design model '" + name + "' exists with other equations");
  c.d.design_model = existing;
  c.d.design_inputs = w.inputs;
  c.d.at_snapshot = w;
  record_rhs(c, r.name, r);
  r.notes.push_back("Design model '" + name + "': " + existing->title + "." +
                    (w.exact() ? " It is the aircraft itself in these coordinates."
                               : " It differs from the aircraft: it assumes " + w.assumptions.front() + "."));
}

}  // namespace lawgen::steps

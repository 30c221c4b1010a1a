#include "laws/recipe_steps.hpp"

#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>

#include "check/definiteness.hpp"
#include "check/identity.hpp"
#include "check/zero_dynamics.hpp"
#include "emit/math_printer.hpp"
#include "laws/backstepping.hpp"
#include "laws/reaching_law.hpp"
#include "laws/sliding_surface.hpp"
#include "model/integrator_chain.hpp"
#include "model/lagrange.hpp"
#include "spec/parameters.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"
#include "transforms/coordinate_change.hpp"
#include "transforms/input_transform.hpp"
#include "transforms/normal_form.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

std::string name_of(const ex& s) { return GiNaC::ex_to<GiNaC::symbol>(s).get_name(); }

emit::SymbolOrder order_of(const StepContext& c) {
  emit::SymbolOrder o;
  auto add = [&](const ex& s) {
    o.order.push_back(s);
    o.latex.push_back({s, c.scope.latex_of(name_of(s))});
  };
  for (const auto& s : c.d.ws.states) add(s);
  for (const auto& s : c.d.ws.inputs) add(s);
  for (const auto& [name, s] : symbols_in(GiNaC::lst(c.d.ws.rhs.begin(), c.d.ws.rhs.end())))
    if (GiNaC::is_a<GiNaC::symbol>(s)) add(s);
  return o;
}

std::string tex(const StepContext& c, const ex& e) { return emit::to_latex(e, order_of(c)); }
std::string tex_name(const StepContext& c, const ex& s) { return c.scope.latex_of(name_of(s)); }
std::string dot(const std::string& t) { return "\\dot{" + t + "}"; }

ex symbol_named(StepContext& c, const std::string& name, const Location& where) {
  if (!c.scope.contains(name)) throw SpecError(where, "unknown name '" + name + "'");
  const ex e = c.scope.lookup(name);
  if (!GiNaC::is_a<GiNaC::symbol>(e)) throw SpecError(where, "'" + name + "' is not a symbol");
  return e;
}

ex declare_or_reuse(StepContext& c, const std::string& name, const Location& where) {
  if (c.scope.contains(name)) return symbol_named(c, name, where);
  auto it = c.latex.find(name);
  return declare_symbol(c.scope, name, where, it == c.latex.end() ? "" : it->second);
}

std::vector<ex> symbols_list(StepContext& c, TomlTable& t, const std::string& key, bool declare) {
  std::vector<ex> out;
  for (const auto& n : t.strings(key)) out.push_back(declare ? declare_or_reuse(c, n, t.where(key)) : symbol_named(c, n, t.where(key)));
  return out;
}

ex state_named(StepContext& c, const std::string& name, const Location& where) {
  const ex s = symbol_named(c, name, where);
  if (c.d.ws.index_of(s) < 0) throw SpecError(where, "'" + name + "' is not a state of the working system here");
  return s;
}

std::vector<ex> gain_list(StepContext& c, TomlTable& t, const std::string& key) {
  std::vector<ex> out;
  size_t i = 0;
  for (const auto& g : t.strings(key)) {
    Location w = t.where(key);
    w.key += "[" + std::to_string(i++) + "]";
    out.push_back(step_expression(c, {g, w}));
  }
  return out;
}

void record_rhs(StepContext& c, const std::string& step, StepRecord& r) {
  for (size_t i = 0; i < c.d.ws.states.size(); ++i) {
    c.d.record(step + ".rhs." + name_of(c.d.ws.states[i]), c.d.ws.rhs[i]);
    r.math.push_back(dot(tex_name(c, c.d.ws.states[i])) + " = " + tex(c, c.d.ws.rhs[i]));
  }
}

void require_closed_loop(StepContext& c, TomlTable& t) {
  if (!c.d.ws.inputs.empty()) {
    std::string names;
    for (const auto& u : c.d.ws.inputs) names += (names.empty() ? "" : ", ") + name_of(u);
    throw SpecError(t.where(), "needs every input chosen first (still free: " + names + ")");
  }
}

// --- coordinates -------------------------------------------------------------------------------

void coordinates(StepContext& c, TomlTable& t, StepRecord& r) {
  if (c.d.design_model) throw SpecError(t.where("kind"), "coordinates cannot change after the design model");
  CoordinateChange ch;
  TomlTable def = t.table("define");
  TomlTable inv = t.table("inverse");
  const std::vector<std::string> names = t.strings("states");
  // The inverse is read before the new symbols exist where they reuse current names.
  for (const auto& n : names) ch.new_states.push_back(declare_or_reuse(c, n, t.where("states")));
  for (const auto& n : names) ch.definition.push_back(step_expression(c, def.text(n)));
  for (const auto& s : c.d.ws.states) ch.inverse[s] = step_expression(c, inv.text(name_of(s)));
  def.finish();
  inv.finish();
  CoordinateChangeResult res;
  try {
    res = change_coordinates(c.d.ws, ch);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where(), e.what());
  }
  const std::string step = r.name;
  for (size_t k = 0; k < names.size(); ++k) {
    c.d.record(step + ".define." + names[k], ch.definition[k]);
    c.d.record(step + ".origin." + names[k], res.origin_image[k]);
    r.math.push_back(tex_name(c, ch.new_states[k]) + " = " + emit::to_latex(ch.definition[k]));
  }
  record_rhs(c, step, r);
  r.notes.push_back("The inverse was verified both ways (" + res.forward_inverse.how() +
                    "); the dynamics above are derived by differentiating the definitions along the "
                    "current vector field.");
  std::string moved;
  for (size_t k = 0; k < names.size(); ++k)
    if (!res.origin_image[k].is_zero()) moved += (moved.empty() ? "" : ", ") + names[k] + " = " + emit::to_text(res.origin_image[k]);
  if (!moved.empty()) r.notes.push_back("The origin is not mapped to the origin: " + moved + ".");
}

// --- inputs ------------------------------------------------------------------------------------

void inputs(StepContext& c, TomlTable& t, StepRecord& r) {
  InputChange ch;
  if (t.has("new")) ch.new_inputs = symbols_list(c, t, "new", true);
  else t.accept("new");
  TomlTable def = t.table("define");
  std::vector<ex> replaced;  // in file order: an exmap iterates in GiNaC's run-dependent order
  for (const auto& k : def.keys_in_file_order()) {
    replaced.push_back(symbol_named(c, k, def.where(k)));
    ch.definition[replaced.back()] = step_expression(c, def.text(k));
  }
  def.finish();
  InputChangeResult res;
  try {
    res = change_inputs(c.d.ws, ch);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where(), e.what());
  }
  for (const auto& u : replaced) r.math.push_back(tex_name(c, u) + " = " + tex(c, ch.definition.at(u)));
  record_rhs(c, r.name, r);
  r.notes.push_back("The Jacobian of the replaced inputs in the new ones has rank " + std::to_string(res.rank) + " (" +
                    std::to_string(ch.definition.size()) + " input(s) replaced by " +
                    std::to_string(ch.new_inputs.size()) + ")." +
                    (res.determinant.is_zero() ? "" : " Its determinant is " + emit::to_text(res.determinant) + "."));
}

// --- extend ------------------------------------------------------------------------------------

void extend(StepContext& c, TomlTable& t, StepRecord& r) {
  DynamicExtension e;
  e.input = symbol_named(c, t.string("input"), t.where("input"));
  if (t.has("derivatives")) e.derivatives = symbols_list(c, t, "derivatives", true);
  else t.accept("derivatives");
  e.new_input = declare_or_reuse(c, t.string("new_input"), t.where("new_input"));
  try {
    extend_dynamically(c.d.ws, e);
  } catch (const std::invalid_argument& x) {
    throw SpecError(t.where(), x.what());
  }
  record_rhs(c, r.name, r);
  r.notes.push_back("Dynamic extension: " + name_of(e.input) + " becomes a state of the controller, " +
                    std::to_string(e.derivatives.size() + 1) + " integrator(s) in front of the new input " +
                    name_of(e.new_input) + ".");
}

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
    c.d.record(r.name + ".solution." + name_of(unknowns[j]), res.solution[j]);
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

SlidingSurface surface_of(StepContext& c, TomlTable& t) {
  std::vector<ex> chain;
  for (const auto& n : t.strings("chain")) chain.push_back(state_named(c, n, t.where("chain")));
  const ex lambda = step_expression(c, t.text("lambda"));
  try {
    return hurwitz_surface(c.d.ws, chain, lambda);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("chain"), e.what());
  }
}

void export_name(StepContext& c, const std::string& name, const ex& value, const Location& where) {
  if (c.scope.contains(name)) throw SpecError(where, "'" + name + "' is declared twice");
  c.scope.define(name, value);
}

void surface(StepContext& c, TomlTable& t, StepRecord& r) {
  const SlidingSurface s = surface_of(c, t);
  c.d.record(r.name + ".s", s.s);
  c.d.record(r.name + ".s_dot", s.s_dot);
  c.d.monitors.push_back({r.name, s.s});
  export_name(c, r.name, s.s, t.where());
  r.math.push_back(r.name + " = " + tex(c, s.s));
  r.math.push_back(dot(r.name) + " = " + tex(c, s.s_dot));
  r.notes.push_back("Hurwitz surface (lambda + d/dt)^" + std::to_string(s.chain.size() - 1) +
                    " on an integrator chain whose links were checked by differentiation; on " + r.name +
                    " = 0 every root of the chain is at -lambda.");
}

ReachingKind reaching_kind(TomlTable& t) {
  const std::string k = t.string("reaching");
  if (k == "sign") return ReachingKind::SignLinear;
  if (k == "boundary_layer") return ReachingKind::BoundaryLayer;
  if (k == "super_twisting") return ReachingKind::SuperTwisting;
  throw SpecError(t.where("reaching"), "unknown reaching law '" + k + "' (known: sign, boundary_layer, super_twisting)");
}

void sliding_mode(StepContext& c, TomlTable& t, StepRecord& r) {
  const SlidingSurface s = surface_of(c, t);
  const ex input = symbol_named(c, t.string("input"), t.where("input"));
  const ReachingKind kind = reaching_kind(t);
  const std::vector<ex> gains = gain_list(c, t, "gains");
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
    throw SpecError(t.where("input"), "the input '" + name_of(input) + "' cannot impose the reaching law: " + res.explanation);
  c.d.realizations[r.name] = res;
  c.d.record(r.name + ".s", s.s);
  c.d.record(r.name + ".s_dot", s.s_dot);
  c.d.record(r.name + ".target", law.target);
  c.d.record(r.name + ".solution", res.solution[0]);
  // The reaching condition in the surface variable itself (how the thesis writes V'), with the
  // symbol `surface_symbol` standing for s.
  if (t.has("surface_symbol")) {
    const ex sigma = declare_or_reuse(c, t.string("surface_symbol"), t.where("surface_symbol"));
    const ReachingLaw in_sigma = make_reaching_law(kind, sigma, gains, c.d.param_values, twisting);
    c.d.record(r.name + ".reaching", simplify_sign_products((sigma * in_sigma.target).expand()));
    c.d.record(r.name + ".target_in_s", in_sigma.target);
  } else {
    t.accept("surface_symbol");
    c.d.record(r.name + ".reaching", simplify_sign_products((s.s * law.target).expand()));
  }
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

// A monitor's name, prefixed with its step's when an earlier step took the plain one (two
// backstepping steps on two chains each have an e1).
std::string monitor_name(const StepContext& c, const std::string& step, const std::string& name) {
  for (const auto& m : c.d.monitors)
    if (m.name == name) return step + "_" + name;
  return name;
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
  const std::vector<ex> gains = gain_list(c, t, "gains");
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
  r.notes.push_back("The last virtual control is the law for " + name_of(input) +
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
      p.state.push_back(scope.declare(name_of(s), c.scope.latex_of(name_of(s))));
      rename[s] = p.state.back();
    }
    for (const auto& u : w.inputs) {
      p.input.push_back(scope.declare(name_of(u), c.scope.latex_of(name_of(u))));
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
    if (existing->state[i].get_name() != name_of(w.states[i]))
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

// --- define, controller_state, lyapunov, zero_dynamics -----------------------------------------

void define(StepContext& c, TomlTable& t, StepRecord& r) {
  if (t.has("symbols")) symbols_list(c, t, "symbols", true);  // free symbols the definitions use
  else t.accept("symbols");
  TomlTable def = t.table("define");
  for (const auto& k : def.keys_in_file_order()) {
    const ex v = step_expression(c, def.text(k));
    export_name(c, k, v, def.where(k));
    c.d.record(r.name + "." + k, v);
    r.math.push_back(c.scope.latex_of(k) + " = " + tex(c, v));
  }
  def.finish();
}

void controller_state(StepContext& c, TomlTable& t, StepRecord& r) {
  const std::vector<ex> states = symbols_list(c, t, "states", true);
  TomlTable rhs = t.table("rhs");
  std::vector<ex> values;
  for (const auto& s : states) values.push_back(step_expression(c, rhs.text(name_of(s))));
  rhs.finish();
  for (size_t i = 0; i < states.size(); ++i) {
    c.d.ws.states.push_back(states[i]);
    c.d.ws.rhs.push_back(values[i]);
    c.d.ws.to_plant[states[i]] = states[i];
    c.d.ws.ctrl_states.push_back(states[i]);
    c.d.record(r.name + ".rhs." + name_of(states[i]), values[i]);
    r.math.push_back(dot(tex_name(c, states[i])) + " = " + tex(c, values[i]));
  }
}

void lyapunov(StepContext& c, TomlTable& t, StepRecord& r) {
  require_closed_loop(c, t);
  const ex V = step_expression(c, t.text("V"));
  // Kept as differentiated: expanding first would hide the structure (sign(s)*s) the proof needs.
  const ex vdot = c.d.ws.derivative(V);
  c.d.record(r.name + ".V", V);
  c.d.record(r.name + ".V_dot", vdot);
  const NegativityResult neg = check_negative(vdot, c.d.ws.states, c.d.param_values);
  r.math.push_back("V = " + tex(c, V));
  r.math.push_back("\\dot V = " + tex(c, vdot));
  r.notes.push_back("Along the closed loop as derived: " + neg.detail + ".");
  c.d.negativity[r.name] = neg;
}

void zero_dynamics_step(StepContext& c, TomlTable& t, StepRecord& r) {
  require_closed_loop(c, t);
  std::vector<ex> held;
  for (const auto& n : t.strings("held")) held.push_back(state_named(c, n, t.where("held")));
  const ZeroDynamics z = zero_dynamics(c.d.ws.states, c.d.ws.rhs, held, c.d.param_values);
  for (size_t i = 0; i < z.states.size(); ++i) {
    c.d.record(r.name + ".rhs." + name_of(z.states[i]), z.rhs[i]);
    r.math.push_back(dot(tex_name(c, z.states[i])) + " = " + tex(c, z.rhs[i]));
  }
  c.d.zero_dynamics[r.name] = z.stability;
  r.notes.push_back("Linearized at the origin with the parameters' defaults: " + z.stability.summary() + ".");
}

// --- linearize ---------------------------------------------------------------------------------

// Replaces x by x + delta*sign_nz(x) inside every denominator that contains x: the law stays
// finite at x = 0 (|x + delta*sign_nz(x)| >= delta) and is unchanged where |x| >> delta.
ex regularize(const ex& e, const ex& x, const ex& delta) {
  const ex shifted = x + delta * sign_nz(x);
  std::function<ex(const ex&)> walk = [&](const ex& y) -> ex {
    if (y.nops() == 0) return y;
    if (GiNaC::is_a<GiNaC::power>(y) && GiNaC::is_a<GiNaC::numeric>(y.op(1)) &&
        GiNaC::ex_to<GiNaC::numeric>(y.op(1)).is_negative() && contains_symbol(y.op(0), x))
      return GiNaC::pow(substitute(y.op(0), {{x, shifted}}), y.op(1));
    GiNaC::exvector ops;
    for (size_t i = 0; i < y.nops(); ++i) ops.push_back(walk(y.op(i)));
    return rebuild(y, ops);
  };
  return walk(e);
}

void linearize(StepContext& c, TomlTable& t, StepRecord& r) {
  WorkingSystem& w = c.d.ws;
  std::vector<ex> outputs;
  const Location ow = t.where("outputs");
  size_t i = 0;
  for (const auto& o : t.strings("outputs")) {
    Location where = ow;
    where.key += "[" + std::to_string(i++) + "]";
    outputs.push_back(step_expression(c, {o, where}));
  }
  const std::vector<ex> new_inputs = symbols_list(c, t, "new", true);
  if (new_inputs.size() != outputs.size()) throw SpecError(t.where("new"), "needs one new input per output");
  const std::vector<std::vector<std::string>> chain_names = t.string_lists("chains");
  if (chain_names.size() != outputs.size()) throw SpecError(t.where("chains"), "needs one chain of state names per output");

  OutputStructure st;
  try {
    st = output_structure(w, outputs);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where(), e.what());
  }
  int total = 0;
  std::string degrees;
  for (size_t k = 0; k < outputs.size(); ++k) {
    degrees += (k ? ", " : "") + std::to_string(st.relative_degree[k]);
    if (st.relative_degree[k] < 1)
      throw SpecError(ow, "output " + std::to_string(k + 1) + " has no relative degree: no input ever reaches it");
    total += st.relative_degree[k];
    c.d.record(r.name + ".r." + std::to_string(k + 1), st.relative_degree[k]);
    for (size_t j = 0; j < w.inputs.size(); ++j)
      c.d.record(r.name + ".A." + std::to_string(k + 1) + "." + std::to_string(j + 1),
                 st.decoupling(static_cast<unsigned>(k), static_cast<unsigned>(j)));
  }
  if (!st.nonsingular) {
    std::string zero_cols;
    for (size_t j = 0; j < w.inputs.size(); ++j) {
      bool zero = true;
      for (size_t k = 0; k < outputs.size(); ++k) zero = zero && st.decoupling(static_cast<unsigned>(k), static_cast<unsigned>(j)).is_zero();
      if (zero) zero_cols += (zero_cols.empty() ? "" : ", ") + name_of(w.inputs[j]);
    }
    throw SpecError(t.where("outputs"), "the decoupling matrix of these outputs is singular (relative degrees " + degrees +
                                            (zero_cols.empty() ? "" : "; no output sees " + zero_cols + " at its relative degree") +
                                            "): extend an input dynamically first (kind = \"extend\")");
  }
  if (total != static_cast<int>(w.states.size()))
    throw SpecError(t.where("outputs"), "the relative degrees " + degrees + " add up to " + std::to_string(total) + ", not to the " +
                                            std::to_string(w.states.size()) +
                                            " states: zero dynamics would remain, which this step does not handle");
  c.d.record(r.name + ".det", st.determinant);

  // u from y_k^(r_k) = v_k, decided by rank like every other choice of inputs.
  std::vector<RequestedEquation> eqs;
  for (size_t k = 0; k < outputs.size(); ++k)
    eqs.push_back({w.derivative(st.lie[k][static_cast<size_t>(st.relative_degree[k]) - 1]), new_inputs[k],
                   "y" + std::to_string(k + 1) + "^(" + std::to_string(st.relative_degree[k]) + ") = " + name_of(new_inputs[k])});
  const std::vector<ex> old_inputs = w.inputs;
  Realization res = realize(eqs, old_inputs);
  if (!res.realizable || !res.unique) throw SpecError(t.where(), "cannot linearize: " + res.explanation);
  {
    // The chain form holds by construction (L_G L_f^k h = 0 below r); check the top of each
    // chain: with u chosen, y_k^(r_k) is v_k.
    GiNaC::exmap exact;
    for (size_t j = 0; j < old_inputs.size(); ++j) exact[old_inputs[j]] = res.solution[j];
    for (size_t k = 0; k < eqs.size(); ++k)
      if (!check_identity(substitute(eqs[k].lhs, exact), new_inputs[k]).holds)
        throw DerivationError("linearize: y^(r) != v after choosing the inputs");
  }
  if (t.has("regularize")) {
    const ex x = symbol_named(c, t.string("regularize"), t.where("regularize"));
    const ex delta = step_expression(c, t.text("delta"));
    for (auto& s : res.solution) s = regularize(s, x, delta);
    r.notes.push_back("Singular where det A = " + emit::to_text(st.determinant) + " = 0; every denominator in " + name_of(x) +
                      " is shifted to " + name_of(x) + " + " + emit::to_text(delta) + "*sign_nz(" + name_of(x) +
                      "), finite everywhere and exact where |" + name_of(x) + "| >> " + emit::to_text(delta) + ".");
  } else {
    t.accept("regularize");
    t.accept("delta");
  }
  c.d.realizations[r.name] = res;

  // The new coordinates: each output and its derivatives up to r_k - 1, a chain ending in v_k.
  GiNaC::exmap sol;
  for (size_t j = 0; j < old_inputs.size(); ++j) sol[old_inputs[j]] = res.solution[j];
  WorkingSystem next = w;
  next.states.clear();
  next.rhs.clear();
  for (size_t k = 0; k < outputs.size(); ++k) {
    if (chain_names[k].size() != static_cast<size_t>(st.relative_degree[k]))
      throw SpecError(t.where("chains"), "chain " + std::to_string(k + 1) + " needs " + std::to_string(st.relative_degree[k]) +
                                             " names (the output's relative degree)");
    for (int m = 0; m < st.relative_degree[k]; ++m) {
      const ex z = declare_or_reuse(c, chain_names[k][static_cast<size_t>(m)], t.where("chains"));
      next.states.push_back(z);
      next.to_plant[z] = w.in_plant_terms(st.lie[k][static_cast<size_t>(m)]);
      c.d.record(r.name + ".define." + name_of(z), st.lie[k][static_cast<size_t>(m)]);
      r.math.push_back(tex_name(c, z) + " = " + tex(c, st.lie[k][static_cast<size_t>(m)]));
    }
    for (int m = 0; m + 1 < st.relative_degree[k]; ++m) next.rhs.push_back(next.states[next.states.size() - static_cast<size_t>(st.relative_degree[k]) + static_cast<size_t>(m) + 1]);
    next.rhs.push_back(new_inputs[k]);
  }
  // Controller states leave the coordinates; keep their dynamics.
  for (const auto& cs : w.ctrl_states) {
    const int idx = w.index_of(cs);
    if (idx >= 0) next.ctrl_dynamics[cs] = substitute(w.rhs[static_cast<size_t>(idx)], sol);
  }
  next.inputs = new_inputs;
  next.plant_state.clear();  // the inverse of the normal form is not needed and not derived
  for (auto& u : next.plant_inputs) u = substitute(u, sol);
  for (auto& [u, v] : next.realized) v = substitute(v, sol);
  for (const auto& [u, v] : sol) next.realized[u] = v;
  w = next;
  r.math.push_back("\\det A(x) = " + tex(c, st.determinant));
  r.notes.push_back("Relative degrees " + degrees + " (sum " + std::to_string(total) + " = the state dimension: no zero dynamics); " +
                    "the inputs " + res.explanation.substr(0, res.explanation.find(':')) + " give y_k^(r_k) = v_k.");
}

// --- lagrangian --------------------------------------------------------------------------------

// Records the plant's Euler–Lagrange derivation in the ledger, for claims about a hand derivation
// of the model: .L, .dL_dv.<v>, .dL_dq.<q>, .force.<q>, .bias.<q>, .mass.<i>.<j>, .accel.<q>.
void lagrangian(StepContext& c, TomlTable& t, StepRecord& r) {
  const Plant& p = *c.d.ws.plant;
  if (!p.lagrange) throw SpecError(t.where("kind"), "plant '" + p.name + "' was not derived from a Lagrangian");
  const LagrangeDerivation& l = *p.lagrange;
  c.d.record(r.name + ".L", l.lagrangian);
  r.math.push_back("\\mathcal{L} = " + emit::to_latex(l.lagrangian));
  for (size_t i = 0; i < l.q.size(); ++i) {
    const std::string q = l.q[i].get_name(), v = l.v[i].get_name();
    c.d.record(r.name + ".dL_dv." + v, l.dL_dv[i]);
    c.d.record(r.name + ".dL_dq." + q, l.dL_dq[i]);
    c.d.record(r.name + ".force." + q, l.forces[i]);
    c.d.record(r.name + ".bias." + q, l.bias[i]);
    c.d.record(r.name + ".accel." + q, l.acceleration[i]);
    for (size_t j = 0; j < l.q.size(); ++j)
      c.d.record(r.name + ".mass." + std::to_string(i) + "." + std::to_string(j),
                 l.mass(static_cast<unsigned>(i), static_cast<unsigned>(j)));
    r.math.push_back("\\ddot{" + c.scope.latex_of(q) + "} = " + emit::to_latex(l.acceleration[i]));
  }
  r.notes.push_back("Euler-Lagrange equations M(q) q'' + h(q, q') = Q of the spec's energies and forces.");
}

}  // namespace

ex step_expression(StepContext& c, const SourcedText& text) {
  return substitute(parse_expression(text.text, c.scope, text.where), c.d.ws.realized);
}

void run_step(StepContext& c, TomlTable& t) {
  if (t.has("kind") && t.table_node_is_string("kind") && t.string("kind") == "include") {
    // The steps of another file, in place: the thesis repeats its reduction of §3.2 in §3.3.
    const std::string file = t.string("file");
    const std::string path = (std::filesystem::path(t.file()).parent_path() / file).string();
    if (!std::filesystem::is_regular_file(path)) throw SpecError(t.where("file"), "included file '" + path + "' does not exist");
    t.finish();
    c.included.push_back(path);
    toml::table doc = TomlTable::parse_file(path);
    TomlTable root(doc, path, "");
    for (auto& step : root.tables("step")) run_step(c, step);
    root.finish();
    return;
  }
  StepRecord r;
  r.kind = t.string("kind");
  r.name = t.string("name");
  r.title = t.optional_string("title").value_or(r.name);
  static const std::map<std::string, std::function<void(StepContext&, TomlTable&, StepRecord&)>> kinds{
      {"coordinates", coordinates},   {"inputs", inputs},
      {"extend", extend},             {"realize", realize_step},
      {"surface", surface},           {"sliding_mode", sliding_mode},
      {"backstepping", backstepping}, {"design_model", design_model},
      {"define", define},             {"controller_state", controller_state},
      {"lyapunov", lyapunov},         {"zero_dynamics", zero_dynamics_step},
      {"lagrangian", lagrangian},     {"linearize", linearize}};
  auto it = kinds.find(r.kind);
  if (it == kinds.end()) {
    std::string known;
    for (const auto& [k, f] : kinds) known += (known.empty() ? "" : ", ") + k;
    throw SpecError(t.where("kind"), "unknown step kind '" + r.kind + "' (known: " + known + ")");
  }
  for (const auto& s : c.d.steps)
    if (s.name == r.name) throw SpecError(t.where("name"), "a step named '" + r.name + "' exists already");
  it->second(c, t, r);
  t.finish();
  c.d.steps.push_back(std::move(r));
}

}  // namespace lawgen

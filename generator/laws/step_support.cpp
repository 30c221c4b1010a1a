#include "laws/step_support.hpp"

#include "check/identity.hpp"
#include "check/structure.hpp"
#include "laws/realize.hpp"
#include "spec/parameters.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::steps {

using GiNaC::ex;

bool same_symbols(const std::vector<ex>& a, const std::vector<ex>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (!a[i].is_equal(b[i])) return false;
  return true;
}

emit::SymbolOrder order_of(const StepContext& c) {
  emit::SymbolOrder o;
  auto add = [&](const ex& s) {
    o.order.push_back(s);
    o.latex.push_back({s, c.scope.latex_of(symbol_name(s))});
  };
  for (const auto& s : c.d.ws.states) add(s);
  for (const auto& s : c.d.ws.inputs) add(s);
  for (const auto& [name, s] : symbols_in(GiNaC::lst(c.d.ws.rhs.begin(), c.d.ws.rhs.end())))
    if (GiNaC::is_a<GiNaC::symbol>(s)) add(s);
  return o;
}

std::string tex(const StepContext& c, const ex& e) { return emit::to_latex(e, order_of(c)); }
std::string tex_name(const StepContext& c, const ex& s) { return c.scope.latex_of(symbol_name(s)); }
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

ex constant_expression(StepContext& c, const SourcedText& text, const std::string& what) {
  const ex value = step_expression(c, text);
  // A gain or a pole is a constant of the law: a state or input in it breaks the designs' identities.
  for (const auto& [name, sym] : symbols_in(value))
    if (!c.d.param_values.count(sym))
      throw SpecError(text.where, what + " '" + text.text + "' must depend on parameters only ('" + name + "' is not a parameter)");
  return value;
}

double value_at_defaults(const StepContext& c, const ex& e, const Location& where, const std::string& what) {
  const ex v = substitute(e, c.d.param_values).evalf();
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw SpecError(where, what + " is not a real number at the parameters' defaults");
  return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

std::vector<ex> constant_list(StepContext& c, TomlTable& t, const std::string& key, const std::string& what) {
  std::vector<ex> out;
  for (const auto& g : t.expressions(key)) out.push_back(constant_expression(c, g, what));
  return out;
}

void record_rhs(StepContext& c, const std::string& step, StepRecord& r) {
  for (size_t i = 0; i < c.d.ws.states.size(); ++i) {
    c.d.record(step + ".rhs." + symbol_name(c.d.ws.states[i]), c.d.ws.rhs[i]);
    r.math.push_back(dot(tex_name(c, c.d.ws.states[i])) + " = " + tex(c, c.d.ws.rhs[i]));
  }
}

void require_closed_loop(StepContext& c, TomlTable& t) {
  if (!c.d.ws.inputs.empty()) {
    std::string names;
    for (const auto& u : c.d.ws.inputs) names += (names.empty() ? "" : ", ") + symbol_name(u);
    throw SpecError(t.where(), "needs every input chosen first (still free: " + names + ")");
  }
}

void export_name(StepContext& c, const std::string& name, const ex& value, const Location& where) {
  if (c.scope.contains(name)) throw SpecError(where, "'" + name + "' is declared twice");
  c.scope.define(name, value);
}

// A monitor's name, prefixed with its step's when an earlier step took the plain one (two
// backstepping steps on two chains each have an e1).
std::string monitor_name(const StepContext& c, const std::string& step, const std::string& name) {
  for (const auto& m : c.d.monitors)
    if (m.name == name) return step + "_" + name;
  return name;
}

// --- the plant at its declared equilibrium (structure, lqr) ----------------------------------

// The inputs' values at the equilibrium: declared ones, the others solved from f(x0, u) = 0.
GiNaC::exmap equilibrium_point(const StepContext& c, const Plant& p) {
  GiNaC::exmap point = p.equilibrium;
  std::vector<ex> free;
  for (const auto& u : c.d.ws.inputs) {
    auto it = p.trim.find(u);
    if (it != p.trim.end()) point[u] = it->second;
    else free.push_back(u);
  }
  std::vector<RequestedEquation> eqs;
  for (size_t i = 0; i < c.d.ws.states.size(); ++i)
    eqs.push_back({substitute(substitute(c.d.ws.rhs[i], point), p.trim), 0, symbol_name(c.d.ws.states[i]) + "' = 0"});
  if (!free.empty()) {
    const Realization r = realize(eqs, free);
    if (!r.realizable)
      throw SpecError(p.equilibrium_where, "not an equilibrium of '" + p.name + "' for any input: " + r.explanation);
    if (!r.unique)
      throw SpecError(p.equilibrium_where, "the inputs holding this equilibrium are not unique: declare their values there (" +
                                               r.explanation + ")");
    for (size_t j = 0; j < free.size(); ++j) point[free[j]] = r.solution[j].normal();
  }
  for (size_t i = 0; i < eqs.size(); ++i)
    if (!check_identity(substitute(eqs[i].lhs, point), 0).holds)
      throw SpecError(p.equilibrium_where, "not an equilibrium of '" + p.name + "' with the declared inputs: " +
                                               symbol_name(c.d.ws.states[i]) + "' = " +
                                               emit::to_text(printable(substitute(eqs[i].lhs, point).normal())) + " there");
  return point;
}

std::string equilibrium_text(const StepContext& c, const GiNaC::exmap& point) {
  std::string s;
  for (const auto& x : c.d.ws.states) s += (s.empty() ? "" : ", ") + symbol_name(x) + " = " + emit::to_text(printable(point.at(x)));
  for (const auto& u : c.d.ws.inputs) s += ", " + symbol_name(u) + " = " + emit::to_text(printable(point.at(u)));
  return s;
}

void require_plant_at_equilibrium(const StepContext& c, const TomlTable& t, const std::string& what) {
  const Plant& p = *c.d.ws.plant;
  if (p.equilibrium.empty())
    throw SpecError(t.where("kind"), "plant '" + p.name + "' declares no equilibrium ([plant] equilibrium = { ... })");
  if (!same_symbols(c.d.ws.states, p.state_ex()) || !same_symbols(c.d.ws.inputs, p.input_ex()))
    throw SpecError(t.where("kind"), what + " the plant itself: put it before any step that transforms it");
}

}  // namespace lawgen::steps

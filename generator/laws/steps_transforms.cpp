// Step kinds that transform the working system: coordinates, inputs, extend, linearize, pfl.
#include "laws/step_support.hpp"

#include <functional>
#include <stdexcept>

#include "check/identity.hpp"
#include "check/structure.hpp"
#include "laws/realize.hpp"
#include "model/lagrange.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/traverse.hpp"
#include "transforms/coordinate_change.hpp"
#include "transforms/input_transform.hpp"
#include "transforms/normal_form.hpp"
#include "transforms/partial_linearization.hpp"

namespace lawgen::steps {

using GiNaC::ex;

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
  for (const auto& s : c.d.ws.states) ch.inverse[s] = step_expression(c, inv.text(symbol_name(s)));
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
  r.notes.push_back("Dynamic extension: " + symbol_name(e.input) + " becomes a state of the controller, " +
                    std::to_string(e.derivatives.size() + 1) + " integrator(s) in front of the new input " +
                    symbol_name(e.new_input) + ".");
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
      if (zero) zero_cols += (zero_cols.empty() ? "" : ", ") + symbol_name(w.inputs[j]);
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
                   "y" + std::to_string(k + 1) + "^(" + std::to_string(st.relative_degree[k]) + ") = " + symbol_name(new_inputs[k])});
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
    c.d.unshift[sign_nz(x)] = 0;
    r.notes.push_back("Singular where det A = " + emit::to_text(st.determinant) + " = 0; every denominator in " + symbol_name(x) +
                      " is shifted to " + symbol_name(x) + " + " + emit::to_text(delta) + "*sign_nz(" + symbol_name(x) +
                      "), finite everywhere and exact where |" + symbol_name(x) + "| >> " + emit::to_text(delta) + ".");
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
      c.d.record(r.name + ".define." + symbol_name(z), st.lie[k][static_cast<size_t>(m)]);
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

// --- pfl ---------------------------------------------------------------------------------------

void pfl(StepContext& c, TomlTable& t, StepRecord& r) {
  WorkingSystem& w = c.d.ws;
  const Plant& p = *w.plant;
  PartialLinearization request;
  for (const auto& n : t.strings("coordinates")) request.coordinates.push_back(state_named(c, n, t.where("coordinates")));
  request.new_inputs = symbols_list(c, t, "new", true);
  const std::vector<ex> old_inputs = w.inputs;
  PartialLinearizationResult res;
  try {
    res = partially_linearize(w, request);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("coordinates"), e.what());
  }
  // Collocated: a generalized force acts on every chosen coordinate (the spec's [lagrangian.forces]).
  size_t actuated = 0;
  if (p.lagrange)
    for (const auto& q : request.coordinates)
      for (size_t i = 0; i < p.lagrange->q.size(); ++i)
        if (GiNaC::ex(p.lagrange->q[i]).is_equal(q) && !p.lagrange->forces[i].is_zero()) ++actuated;
  const std::string kind = !p.lagrange ? "" : actuated == request.coordinates.size() ? "collocated" : actuated == 0 ? "non-collocated" : "mixed";
  for (const auto& q : request.coordinates) c.d.linearized_coordinates.push_back(q);
  for (const auto& u : old_inputs) {
    const ex value = res.inputs.at(u);
    c.d.record(r.name + ".u." + symbol_name(u), value);
    r.math.push_back(tex_name(c, u) + " = " + tex(c, value));
  }
  c.d.record(r.name + ".det", res.determinant);
  r.math.push_back("\\det B(x) = " + tex(c, res.determinant));
  record_rhs(c, r.name, r);
  std::string coords, made;
  for (size_t i = 0; i < request.coordinates.size(); ++i) {
    coords += (coords.empty() ? "" : ", ") + symbol_name(request.coordinates[i]);
    made += (made.empty() ? "" : ", ") + symbol_name(request.coordinates[i]) + "'' = " + symbol_name(request.new_inputs[i]);
  }
  r.notes.push_back((kind.empty() ? std::string("Partial") : "Partial (" + kind + ")") + " feedback linearization: " + made +
                    " (" + res.how + " after the change), wherever det B = " +
                    emit::to_text(printable(res.determinant)) + " is not 0; the other coordinates keep their dynamics, "
                    "driven by the new inputs.");
  c.d.findings.push_back((kind.empty() ? std::string("partial") : kind) + " partial feedback linearization of " + coords +
                         " (det B = " + emit::to_text(printable(res.determinant)) + ")");
}

}  // namespace lawgen::steps

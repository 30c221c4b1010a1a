// Step kinds that define or analyse: define, controller_state, lyapunov, zero_dynamics, lagrangian.
#include "laws/step_support.hpp"

#include "check/definiteness.hpp"
#include "check/identity.hpp"
#include "check/zero_dynamics.hpp"
#include "model/lagrange.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::steps {

using GiNaC::ex;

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
  for (const auto& s : states) values.push_back(step_expression(c, rhs.text(symbol_name(s))));
  rhs.finish();
  for (size_t i = 0; i < states.size(); ++i) {
    c.d.ws.states.push_back(states[i]);
    c.d.ws.rhs.push_back(values[i]);
    c.d.ws.to_plant[states[i]] = states[i];
    c.d.ws.ctrl_states.push_back(states[i]);
    c.d.record(r.name + ".rhs." + symbol_name(states[i]), values[i]);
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
    c.d.record(r.name + ".rhs." + symbol_name(z.states[i]), z.rhs[i]);
    r.math.push_back(dot(tex_name(c, z.states[i])) + " = " + tex(c, z.rhs[i]));
  }
  c.d.zero_dynamics[r.name] = z.stability;
  r.notes.push_back("Linearized at the origin with the parameters' defaults: " + z.stability.summary() + ".");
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

}  // namespace lawgen::steps

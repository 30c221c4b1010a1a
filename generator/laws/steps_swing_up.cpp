// Step kind `energy_swing_up`: energy control of an underactuated mechanical plant (Åström and
// Furuta 2000), blended branch-free into a local law near the equilibrium.
//
// After a pfl step has made the actuated coordinates' accelerations the input v, the energy of
// the unactuated part E(x) = T(q, q') with the linearized velocities at 0, plus V(q) - V(q) with
// the unactuated coordinates at the equilibrium (0 there; a spring on the cart drops out; from
// the spec's own energies, or `energy = "..."`), must obey
// E' = beta(x) v exactly: that is checked, and a plant where E' has a part v does not multiply
// (the Furuta pendulum's own energy, with its centrifugal term) is refused with that part as the
// reason, or, with on_failure = "report", the part is a finding and the loop stays open. Then
//
//     v_swing = -k E beta - sum_i c_i (x_i - x_i,eq)     (the optional `centering` gains c_i)
//
// and with the c_i at 0, V = E^2/2 has V' = -k (E beta)^2 <= 0 for k > 0 (proved by expansion):
// the energy goes to the equilibrium's, the homoclinic orbit through it. The centering terms keep
// the actuated coordinates from drifting; the proof does not cover them (the report says so).
//
// Near the equilibrium the local law (`local = { u = "name" }`, e.g. an lqr step's export) takes
// over through the weight w = exp(-sum_a (1 - cos(a - a_eq)) / (1 - cos(width))) on the
// unactuated angles a: w = 1 with zero gradient at the equilibrium, so the closed loop's
// linearization there is the local law's, and the law check decides it exactly; w = 1/e at
// |a - a_eq| = width. The plant receives u = w u_local + (1 - w) u_swing: no switch, no branch.
#include "check/identity.hpp"
#include "check/structure.hpp"
#include "laws/step_support.hpp"
#include "model/lagrange.hpp"
#include "symbolic/evaluate.hpp"

namespace lawgen::steps {

using GiNaC::ex;

namespace {

constexpr double kPi = 3.141592653589793;

// Whether a pfl step made `q`'s acceleration an input.
bool linearized(const StepContext& c, const ex& q) {
  for (const auto& l : c.d.linearized_coordinates)
    if (l.is_equal(q)) return true;
  return false;
}

// T with the linearized coordinates' velocities at 0, plus V minus V with the unactuated
// coordinates at the equilibrium.
ex unactuated_energy(const StepContext& c, const Plant& p, const Location& where) {
  if (!p.lagrange) throw SpecError(where, "plant '" + p.name + "' was not derived from a Lagrangian: give energy = \"...\"");
  if (c.d.linearized_coordinates.empty())
    throw SpecError(where, "the energy of the unactuated part needs a pfl step first (or give energy = \"...\")");
  const LagrangeDerivation& l = *p.lagrange;
  GiNaC::exmap held, unactuated_at_rest;
  for (size_t i = 0; i < l.q.size(); ++i) {
    if (linearized(c, l.q[i])) held[l.v[i]] = 0;
    else unactuated_at_rest[l.q[i]] = p.equilibrium.at(l.q[i]);
  }
  return tidy(substitute(l.kinetic, held) + l.potential - substitute(l.potential, unactuated_at_rest));
}

}  // namespace

void energy_swing_up(StepContext& c, TomlTable& t, StepRecord& r) {
  WorkingSystem& w = c.d.ws;
  const Plant& p = *w.plant;
  const Location where = t.where("kind");
  if (p.equilibrium.empty()) throw SpecError(where, "plant '" + p.name + "' declares no equilibrium ([plant] equilibrium = { ... })");
  if (w.inputs.size() != 1 || w.plant_inputs.size() != 1)
    throw SpecError(where, "an energy swing-up needs one free input on a single-input plant (here " + std::to_string(w.inputs.size()) +
                               " free, " + std::to_string(w.plant_inputs.size()) + " plant input(s))");
  if (!same_symbols(w.states, p.state_ex()))
    throw SpecError(where, "an energy swing-up works in the plant's own coordinates: no coordinates step before it");
  const ex v = w.inputs[0];
  const auto& vs = GiNaC::ex_to<GiNaC::symbol>(v);

  const ex E = t.has("energy") ? step_expression(c, t.text("energy")) : unactuated_energy(c, p, where);
  const ex E_dot = w.derivative(E);
  const ex beta = canonical_simplify(E_dot.diff(vs));
  if (contains_symbol(beta, v)) throw SpecError(where, "E' is not affine in " + symbol_name(v));
  const ex drift = canonical_simplify(substitute(E_dot, {{v, ex(0)}})).normal();
  const IdentityResult no_drift = check_identity(drift, 0);
  const std::string on_failure = t.optional_string("on_failure").value_or("refuse");
  if (on_failure != "refuse" && on_failure != "report") throw SpecError(t.where("on_failure"), "must be \"refuse\" or \"report\"");
  if (!no_drift.holds) {
    const std::string reason = "energy swing-up does not apply: E' = beta*" + symbol_name(v) + " + (" +
                               emit::to_text(printable(drift)) + "), a part the input does not multiply, so the input cannot "
                               "steer the energy alone";
    if (on_failure == "refuse") throw SpecError(where, reason);
    // A finding for the report: the loop stays open, so the recipe must not emit a law.
    for (const char* key : {"gain", "centering", "width", "local"}) t.accept(key);
    c.d.record(r.name + ".E", E);
    c.d.record(r.name + ".E_dot", E_dot);
    r.math.push_back("E = " + tex(c, printable(E)));
    r.math.push_back("\\dot E = " + tex(c, printable(beta)) + "\\, " + tex_name(c, v) + " + " + tex(c, printable(drift)));
    r.notes.push_back(reason + " (" + no_drift.witness + ").");
    c.d.findings.push_back(reason);
    return;
  }

  const ex k = constant_expression(c, t.expression("gain"), "gain");
  if (value_at_defaults(c, k, t.where("gain"), "the gain") <= 0) throw SpecError(t.where("gain"), "the gain must be positive");
  ex centering = 0;
  std::string centered;
  if (auto ct = t.optional_table("centering")) {
    for (const auto& name : ct->keys_in_file_order()) {
      const ex x = state_named(c, name, ct->where(name));
      const ex gain = constant_expression(c, ct->expression(name), "centering gain");
      centering -= gain * (x - p.equilibrium.at(x));
      centered += (centered.empty() ? "" : ", ") + name;
    }
    ct->finish();
  }
  const ex v_swing = -k * E * beta + centering;

  // V = E^2/2 along the loop with the centering gains at 0: V' = E E' = -k (E beta)^2.
  const ex v_dot_energy = E * substitute(E_dot, {{v, -k * E * beta}});
  const IdentityResult decreasing = check_identity(v_dot_energy, -k * GiNaC::pow(E * beta, 2));
  if (!decreasing.holds) throw DerivationError("energy swing-up: V' != -k (E beta)^2: " + decreasing.witness);

  // The blend weight on the unactuated angles.
  std::vector<ex> angles;
  for (const size_t i : p.angle_states())
    if (!linearized(c, p.state[i])) angles.push_back(p.state[i]);
  if (angles.empty()) throw SpecError(where, "no unactuated angle state to blend on (Plant::angle_states, minus the pfl's coordinates)");
  const ex width = constant_expression(c, t.expression("width"), "width");
  const double width_value = value_at_defaults(c, width, t.where("width"), "the width");
  if (!(width_value > 0 && width_value < kPi))
    throw SpecError(t.where("width"), "the width must be an angle in (0, pi)");
  ex distance = 0;
  for (const auto& a : angles) distance += 1 - GiNaC::cos(a - p.equilibrium.at(a));
  const ex weight = GiNaC::exp(-distance / (1 - GiNaC::cos(width)));

  TomlTable local_table = t.table("local");
  const std::string u_name = w.plant->input[0].get_name();
  const ex u_local = step_expression(c, local_table.text(u_name));
  local_table.finish();

  // The plant input is affine in v after the pfl: u = u0 + u1 v, u0 and u1 as the pfl wrote them.
  const ex u_of_v = w.plant_inputs[0];
  const ex u1 = u_of_v.diff(vs);
  if (contains_symbol(canonical_simplify(u1), v) || canonical_simplify(u1).is_zero())
    throw SpecError(where, "the plant's input is not an invertible affine function of " + symbol_name(v));
  const ex u0 = substitute(u_of_v, {{v, ex(0)}});
  const ex u_swing = u0 + u1 * v_swing;
  const ex v_blend = weight * (u_local - u0) / u1 + (1 - weight) * v_swing;
  w.substitute_inputs({{v, v_blend}});
  // What the plant receives, written as the blend it is (the same function, fewer operations).
  const ex u_blend = weight * u_local + (1 - weight) * u_swing;
  const IdentityResult same = check_identity(w.plant_inputs[0], u_blend);
  if (!same.holds) throw DerivationError("energy swing-up: the blended input differs from its substitution: " + same.witness);
  // An angle held at pi/2 would put the constant pi into the code, which holds rationals only.
  if (u_blend.has(GiNaC::Pi))
    throw SpecError(where, "the equilibrium holds pi (an angle at pi/2, say): energy_swing_up needs one in rationals");
  w.plant_inputs[0] = u_blend;
  for (const auto& x : p.state) c.d.operating_point[x] = p.equilibrium.at(x);

  c.d.record(r.name + ".E", E);
  c.d.record(r.name + ".E_dot", E_dot);
  c.d.record(r.name + ".beta", beta);
  c.d.record(r.name + ".v_swing", v_swing);
  c.d.record(r.name + ".w", weight);
  c.d.record(r.name + ".u." + u_name, u_blend);
  c.d.monitors.push_back({monitor_name(c, r.name, "E"), E});
  c.d.monitors.push_back({monitor_name(c, r.name, "w"), weight});

  r.math.push_back("E = " + tex(c, E));
  r.math.push_back("\\dot E = " + tex(c, beta) + "\\, " + tex_name(c, v));
  r.math.push_back(tex_name(c, v) + "_{swing} = " + tex(c, v_swing));
  r.math.push_back("w = " + tex(c, weight));
  r.math.push_back(tex_name(c, w.plant->input[0]) + " = w\\, " + tex_name(c, w.plant->input[0]) + "_{local} + (1 - w)\\, " +
                   tex_name(c, w.plant->input[0]) + "_{swing}");
  r.notes.push_back(std::string(t.has("energy") ? "The recipe's energy E" : "The energy E of the unactuated part (the spec's T with the "
                                                                            "linearized velocities at 0, plus V minus V with the "
                                                                            "unactuated coordinates at the equilibrium)") +
                    " obeys E' = beta*" + symbol_name(v) + " with no other term (" + no_drift.how() + ").");
  r.notes.push_back("With V = E^2/2 and " + (centered.empty() ? std::string("no centering") : "the centering gains on " + centered + " at 0") +
                    ": V' = -k (E beta)^2 <= 0 for k > 0 (" + decreasing.how() + "), so the energy tends to the equilibrium's." +
                    (centered.empty() ? "" : " The centering terms keep the actuated coordinates near their target; this proof does not "
                                             "cover them, the simulations do."));
  r.notes.push_back("Blend: w = 1 with zero gradient at the equilibrium (the linearization there is the local law's) and w = 1/e at " +
                    emit::to_text(printable(width)) + " rad from it; u = w u_local + (1 - w) u_swing, branch-free (" + same.how() + ").");
  c.d.findings.push_back("energy swing-up with E' = beta*" + symbol_name(v) + " exactly, blended into the local law");
}

}  // namespace lawgen::steps

// Step kinds for an unknown constant of the true plant: unknown (declare it and design with its
// estimate) and adaptive (derive the estimate's law on the true loop and check V').
#include "laws/step_support.hpp"

#include <stdexcept>

#include "check/definiteness.hpp"
#include "laws/adaptive.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::steps {

using GiNaC::ex;

namespace {

// The plant's inputs with `values` put in for the perturbed ones.
std::vector<ex> perturbed_inputs(const Plant& p, const Uncertainty& u, const std::vector<ex>& values, const ex& theta) {
  GiNaC::exmap applied;
  for (size_t j = 0; j < p.input.size(); ++j) applied[p.input[j]] = values[j];
  std::vector<ex> out = values;
  for (const auto& [input, received] : u.true_inputs)
    for (size_t j = 0; j < p.input.size(); ++j)
      if (input.is_equal(p.input[j])) out[j] = substitute(substitute(received, {{u.unknown, theta}}), applied);
  return out;
}

// The true closed loop in the plant's states and the controller's, the estimate held constant;
// surfaces and gain still to be filled in.
AdaptationProblem true_loop(const Derivation& d, const Uncertainty& u) {
  const WorkingSystem& w = d.ws;
  const Plant& p = *w.plant;
  AdaptationProblem prob;
  prob.unknown = u.unknown;
  prob.estimate = u.estimate;
  prob.states = p.state_ex();
  std::vector<ex> law_inputs;
  for (const auto& pi : w.plant_inputs) law_inputs.push_back(w.in_plant_terms(pi));
  prob.true_field = p.field_with(perturbed_inputs(p, u, law_inputs, u.unknown));
  for (const auto& cs : w.ctrl_states) {
    prob.states.push_back(cs);
    try {
      prob.true_field.push_back(w.ctrl_rhs_in_plant_terms(cs));
    } catch (const std::invalid_argument& e) {
      throw DerivationError(e.what());
    }
  }
  // The identities hold for the law without its singularity shifts (they change it by a relative
  // O(delta/|x|) away from the singular set).
  for (auto& f : prob.true_field) f = substitute(f, d.unshift);
  return prob;
}

}  // namespace

void unknown(StepContext& c, TomlTable& t, StepRecord& r) {
  if (c.d.uncertainty) throw SpecError(t.where("unknown"), "a recipe has one unknown (step '" + c.d.uncertainty->step + "')");
  const WorkingSystem& w = c.d.ws;
  const Plant& p = *w.plant;
  if (!same_symbols(w.states, p.state_ex()) || !same_symbols(w.inputs, p.input_ex()) || !w.realized.empty())
    throw SpecError(t.where("kind"), "an unknown of the plant must be declared before any step transforms the plant");
  Uncertainty u;
  u.step = r.name;
  u.unknown = declare_or_reuse(c, t.string("unknown"), t.where("unknown"));
  u.estimate = declare_or_reuse(c, t.string("estimate"), t.where("estimate"));
  if (u.unknown.is_equal(u.estimate)) throw SpecError(t.where("estimate"), "the estimate needs a name of its own");
  TomlTable inputs = t.table("inputs");
  for (const auto& k : inputs.keys_in_file_order()) {
    const ex input = symbol_named(c, k, inputs.where(k));
    bool is_input = false;
    for (const auto& pi : p.input_ex()) is_input = is_input || pi.is_equal(input);
    if (!is_input) throw SpecError(inputs.where(k), "'" + k + "' is not an input of plant '" + p.name + "'");
    const ex received = step_expression(c, inputs.text(k));
    if (!contains_symbol(received, u.unknown))
      throw SpecError(inputs.where(k), "does not involve the unknown '" + symbol_name(u.unknown) + "'");
    u.true_inputs.push_back({input, received});
    r.math.push_back(tex_name(c, input) + " \\to " + tex(c, received));
  }
  inputs.finish();
  if (u.true_inputs.empty()) throw SpecError(t.where("inputs"), "names no input the unknown acts on");
  // The design model: the plant as the controller believes it, the estimate for the unknown.
  c.d.ws.rhs = p.field_with(perturbed_inputs(p, u, p.input_ex(), u.estimate));
  c.d.param_values[u.estimate] = 0;  // for numeric checks during the design; a state once adapted
  c.d.uncertainty = u;
  record_rhs(c, r.name, r);
  r.notes.push_back("The true plant receives the inputs above, with " + symbol_name(u.unknown) +
                    " an unknown constant. The design from here on works on the plant with the estimate " +
                    symbol_name(u.estimate) + " in its place, held constant (certainty equivalence); a step of kind "
                    "'adaptive' derives the estimate's dynamics on the true loop.");
}

void adaptive(StepContext& c, TomlTable& t, StepRecord& r) {
  require_closed_loop(c, t);
  if (!c.d.uncertainty) throw SpecError(t.where("kind"), "no unknown to adapt: declare it first (kind = \"unknown\")");
  if (c.d.design_model) throw SpecError(t.where("kind"), "adaptation on a design model is not supported");
  Uncertainty& u = *c.d.uncertainty;
  WorkingSystem& w = c.d.ws;
  const ex gain = step_expression(c, t.text("gain"));
  {
    const ex g = substitute(gain, c.d.param_values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(g) || !(GiNaC::ex_to<GiNaC::numeric>(g) > 0))
      throw SpecError(t.where("gain"), "the adaptation gain must be positive at the parameters' values (it is " +
                                           emit::to_text(g) + ")");
  }

  AdaptationProblem prob = true_loop(c.d, u);
  prob.gain = gain;
  const std::vector<std::string> names = t.strings("surfaces");
  if (names.empty()) throw SpecError(t.where("surfaces"), "needs at least one surface");
  ex reaching = 0;  // sum of s_i T_i in the surface variables
  std::vector<ex> sigmas;
  for (const auto& n : names) {
    auto s = c.d.ledger.find(n + ".s");
    auto target = c.d.ledger.find(n + ".target");
    auto reach = c.d.ledger.find(n + ".reaching_in_s");
    if (s == c.d.ledger.end() || target == c.d.ledger.end() || reach == c.d.ledger.end())
      throw SpecError(t.where("surfaces"), "'" + n + "' is not a sliding_mode step of this recipe");
    prob.surfaces.push_back(w.in_plant_terms(s->second));
    prob.targets.push_back(w.in_plant_terms(target->second));
    reaching += reach->second;
    sigmas.push_back(c.d.ledger.at(n + ".surface_symbol"));
  }

  AdaptationDesign d;
  try {
    d = adapt(prob);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("surfaces"), e.what());
  }
  for (size_t i = 0; i < names.size(); ++i)
    if (!d.surface_rate[i].holds)
      throw SpecError(t.where("surfaces"), "on the true plant " + names[i] + "' is not its target plus phi*(" +
                                               symbol_name(u.unknown) + " - " + symbol_name(u.estimate) +
                                               "): " + d.surface_rate[i].witness);
  if (!d.rate.holds)
    throw SpecError(t.where("surfaces"), "V' along the true loop is not the sum of s_i times its target: " + d.rate.witness);
  for (const ex& e : std::vector<ex>{d.estimate_rhs, d.claimed_rate})
    if (contains_symbol(e, u.unknown)) throw DerivationError("adaptive: the unknown survived into the law");
  c.d.param_values.erase(u.estimate);  // a state from here on
  std::vector<ex> vars = w.states;  // a reaching law's own state (super-twisting) is one of them
  vars.insert(vars.end(), sigmas.begin(), sigmas.end());
  const NegativityResult neg = check_negative(reaching, vars, c.d.param_values);
  if (!neg.holds())
    throw SpecError(t.where("surfaces"), "V' = sum of s_i times its target is not shown <= 0: " + neg.detail);

  w.ctrl_states.push_back(u.estimate);
  w.to_plant[u.estimate] = u.estimate;
  w.ctrl_dynamics_in_plant_terms[u.estimate] = d.estimate_rhs;
  u.adapted = true;

  const std::string est = tex_name(c, u.estimate), err = "(" + tex_name(c, u.unknown) + " - " + est + ")";
  for (size_t i = 0; i < names.size(); ++i) {
    c.d.record(r.name + ".phi." + names[i], d.regressor[i]);
    r.math.push_back(dot(names[i]) + " = " + tex(c, c.d.ledger.at(names[i] + ".target")) + " + \\phi_{" + names[i] +
                     "}\\," + err + ",\\quad \\phi_{" + names[i] + "} = " + emit::to_latex(d.regressor[i]));
  }
  c.d.record(r.name + ".rhs." + symbol_name(u.estimate), d.estimate_rhs);
  c.d.record(r.name + ".V", d.lyapunov);
  c.d.record(r.name + ".V_dot", d.claimed_rate);
  c.d.negativity[r.name] = neg;
  c.d.findings.push_back("with the unknown " + symbol_name(u.unknown) + " on the true plant, V' <= 0 along the adaptive loop (" +
                         d.rate.how() + ", " + (neg.kind == NegativityResult::Kind::NegativeDefinite ? "definite" : "semidefinite") +
                         ")");
  std::string sum;
  for (const auto& n : names) sum += (sum.empty() ? "" : " + ") + n + "\\,\\phi_{" + n + "}";
  r.math.push_back(dot(est) + " = " + emit::to_latex(gain) + "\\,(" + sum + ")");
  ex v_in_s = GiNaC::pow(u.unknown - u.estimate, 2) / (2 * gain);
  for (const auto& sigma : sigmas) v_in_s += GiNaC::pow(sigma, 2) / 2;
  r.math.push_back("V = " + emit::to_latex(v_in_s));
  r.math.push_back("\\dot V = " + tex(c, reaching));
  std::string how;
  for (size_t i = 0; i < names.size(); ++i) how += (how.empty() ? "" : "; ") + names[i] + "': " + d.surface_rate[i].how();
  r.notes.push_back("On the true plant (the unknown constant, the estimate a state): " + how + "; V' = sum of s_i times its target " +
                    d.rate.how() + "; " + neg.detail + ".");
  if (!c.d.unshift.empty())
    r.notes.push_back("These identities are those of the law without its shift away from the singular set "
                      "(sign_nz(.) -> 0); the shift changes the law by a relative O(delta/|x|) away from it.");
  r.notes.push_back("So s and the estimation error stay bounded and, the derivative being bounded along bounded "
                    "trajectories, s -> 0 (Barbalat); that the estimate converges to the unknown is not claimed "
                    "(it needs excitation; on the sliding set it may stop wherever the switching gain covers the rest).");
}

}  // namespace lawgen::steps

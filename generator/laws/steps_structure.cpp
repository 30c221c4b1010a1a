// Step kind `structure`: what the plant's structure allows, at the spec's declared equilibrium —
// linear controllability (exact rank), relative degrees of named outputs, and for a single input
// exact feedback linearizability with its linearizing output (check/structure.hpp).
#include "laws/step_support.hpp"

#include "check/identity.hpp"
#include "check/structure.hpp"
#include "transforms/normal_form.hpp"

namespace lawgen::steps {

using GiNaC::ex;

void structure(StepContext& c, TomlTable& t, StepRecord& r) {
  const WorkingSystem& w = c.d.ws;
  const Plant& p = *w.plant;
  require_plant_at_equilibrium(c, t, "a structure step examines");
  const GiNaC::exmap point = equilibrium_point(c, p);
  const std::string at = equilibrium_text(c, point);
  const size_t n = w.states.size();
  r.notes.push_back("At the equilibrium " + at + ".");

  const LinearControllability lc = linear_controllability(w.states, w.rhs, w.inputs, point, c.d.param_values);
  c.d.record(r.name + ".rank", lc.rank_at_defaults);
  c.d.record(r.name + ".controllable", lc.controllable() ? 1 : 0);
  std::string linear = std::string(lc.controllable() ? "linearly controllable" : "not linearly controllable") + " at " + at +
                       " (rank [B, AB, ...] = " + std::to_string(lc.rank_at_defaults) + " of " + std::to_string(n) +
                       " at the parameters' defaults, exact";
  if (w.inputs.size() == 1) {
    c.d.record(r.name + ".det_C", lc.determinant);
    r.math.push_back("\\det[B, AB, \\ldots, A^{" + std::to_string(n - 1) + "}B] = " + tex(c, lc.determinant));
    linear += GiNaC::is_a<GiNaC::numeric>(lc.determinant)
                  ? "; the determinant is a nonzero constant: at every parameter value"
                  : "; symbolically det = " + emit::to_text(lc.determinant) + ": the rank drops only where it vanishes";
  } else {
    linear += "; generic rank " + std::to_string(lc.symbolic_rank) + " in the parameters";
  }
  linear += ")";
  r.notes.push_back(linear + ".");
  c.d.findings.push_back(linear);

  if (t.has("outputs")) {
    size_t k = 0;
    for (const auto& o : t.strings("outputs")) {
      Location where = t.where("outputs");
      where.key += "[" + std::to_string(k++) + "]";
      const ex h = step_expression(c, {o, where});
      OutputStructure st;
      try {
        st = output_structure(w, {h});
      } catch (const std::invalid_argument& e) {
        throw SpecError(where, e.what());
      }
      const int deg = st.relative_degree[0];
      c.d.record(r.name + ".r." + std::to_string(k), deg);
      std::string s = "output " + o + ": ";
      if (deg < 1) {
        s += "no input reaches it (no relative degree)";
      } else {
        const ex coeff = st.decoupling(0, 0);
        const ex coeff_at = substitute(substitute(coeff, c.d.param_values), point).normal();
        s += "relative degree " + std::to_string(deg) + " (coefficient of the input in its derivative " + std::to_string(deg) + ": " +
             emit::to_text(tidy(coeff)) + (coeff_at.is_zero() ? ", which vanishes at the equilibrium: the relative degree is not defined there" : "") +
             (deg < static_cast<int>(n) ? "; " + std::to_string(static_cast<int>(n) - deg) + " state(s) of zero dynamics" : "") + ")";
      }
      r.notes.push_back(s + ".");
      c.d.findings.push_back(s);
    }
  } else {
    t.accept("outputs");
  }

  if (w.inputs.size() != 1) {
    r.notes.push_back("Exact feedback linearization is examined for single-input plants only.");
    return;
  }
  const ex u = w.inputs[0];
  ExVector f, g;
  for (const auto& e : w.rhs) {
    f.push_back(substitute(e, {{u, 0}}).normal());
    g.push_back(e.diff(GiNaC::ex_to<GiNaC::symbol>(u)).normal());
  }
  for (size_t i = 0; i < n; ++i)
    if (!check_identity(f[i] + g[i] * u, w.rhs[i]).holds)
      throw SpecError(t.where("kind"), "the plant is not affine in its input (" + symbol_name(w.states[i]) + "')");
  GiNaC::exmap states_at;
  for (const auto& x : w.states) states_at[x] = point.at(x);
  const FeedbackLinearization fl = feedback_linearization(w.states, f, g, states_at, c.d.param_values);
  c.d.record(r.name + ".involutive", fl.decided ? ex(fl.involutive ? 1 : 0) : ex(-1));
  std::string s;
  if (!fl.decided) s = "exact feedback linearizability undecided: " + fl.reason;
  else if (fl.full_rank && fl.involutive) s = "exactly feedback linearizable near the equilibrium: " + fl.reason;
  else s = "not exactly feedback linearizable: " + fl.reason;
  r.notes.push_back(s + ".");
  c.d.findings.push_back(s);
  if (fl.involutive) {
    if (fl.output) {
      c.d.record(r.name + ".output", *fl.output);
      r.math.push_back("h = " + tex(c, printable(*fl.output)));
    }
    r.notes.push_back("Linearizing output: " + fl.output_note + ".");
    c.d.findings.push_back("linearizing output " + fl.output_note);
  }
}

}  // namespace lawgen::steps

// Step kind `lqr`: the linear-quadratic regulator of the plant's linearization at its declared
// equilibrium, as the baseline every nonlinear design is compared with.
//
// (A, B) is the Jacobian at the equilibrium and trim input (the one jacobian_at the structure step
// and the law checks use), exact in the parameters and taken at their defaults; the Riccati
// equation is solved in double (laws/riccati.hpp). The law is u = u_trim(p) - K (x - x_eq), with
// each entry of K a parameter of the law whose default is the computed value: a user can retune
// it at run time, and the law check afterwards decides the closed loop's linearization exactly
// with K's decimal defaults as rationals. Angle states enter as x - x_eq, unwrapped: the law is
// local, a full turn away from x_eq it does not recognize the equilibrium. An equilibrium value
// with pi in it (q1 = pi/2) becomes a parameter too (q1_eq), its default the double, its exact
// value pi/2 in every check: emitted code holds rationals only.
//
// `wrap_angles = true` feeds an angle state (Plant::angle_states) in as sin(x - x_eq): the same
// linearization, the same K, but a law that sees the equilibrium again a full turn away. With
// `export = { u = "name" }` the step closes no loop: it defines `name` as the law of u for later
// steps (an energy swing-up blends into it near the equilibrium).
#include <Eigen/Core>

#include <complex>
#include <optional>
#include <cstdio>
#include <stdexcept>

#include "check/hurwitz.hpp"
#include "check/structure.hpp"
#include "laws/riccati.hpp"
#include "laws/step_support.hpp"
#include "spec/parameters.hpp"
#include "symbolic/evaluate.hpp"

namespace lawgen::steps {

using GiNaC::ex;

namespace {

// The matrix of exact rationals `m` (at the parameters' defaults) in double; `what` names it.
Eigen::MatrixXd to_double(const GiNaC::matrix& m, const GiNaC::exmap& defaults, const std::string& what,
                          const Location& where) {
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (unsigned i = 0; i < m.rows(); ++i)
    for (unsigned j = 0; j < m.cols(); ++j) {
      const ex v = substitute(m(i, j), defaults).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
        throw SpecError(where, what + "(" + std::to_string(i + 1) + ", " + std::to_string(j + 1) +
                                   ") is not a real number at the parameters' defaults: " + emit::to_text(printable(v)));
      out(i, j) = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    }
  return out;
}

// A weight: `key = [w1, ..., wk]` (the diagonal) or `key_matrix = [[...], ...]` (k x k), one of them.
Eigen::MatrixXd weight(TomlTable& t, const std::string& key, Eigen::Index k, const std::string& of) {
  const std::string full = key + "_matrix";
  if (t.has(key) == t.has(full))
    throw SpecError(t.where(), "give the weight on the " + of + " as either '" + key + "' (its diagonal) or '" + full +
                                   "' (the whole matrix)");
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(k, k);
  if (t.has(key)) {
    t.accept(full);
    const std::vector<double> d = t.numbers(key);
    if (static_cast<Eigen::Index>(d.size()) != k)
      throw SpecError(t.where(key), "key '" + key + "': " + std::to_string(d.size()) + " entries for " + std::to_string(k) + " " + of);
    for (Eigen::Index i = 0; i < k; ++i) w(i, i) = d[static_cast<size_t>(i)];
    return w;
  }
  t.accept(key);
  const auto rows = t.number_lists(full);
  if (static_cast<Eigen::Index>(rows.size()) != k)
    throw SpecError(t.where(full), "key '" + full + "': " + std::to_string(rows.size()) + " rows for " + std::to_string(k) + " " + of);
  for (Eigen::Index i = 0; i < k; ++i) {
    const auto& row = rows[static_cast<size_t>(i)];
    if (static_cast<Eigen::Index>(row.size()) != k)
      throw SpecError(t.where(full), "key '" + full + "': row " + std::to_string(i + 1) + " has " + std::to_string(row.size()) +
                                         " entries, not " + std::to_string(k));
    for (Eigen::Index j = 0; j < k; ++j) w(i, j) = row[static_cast<size_t>(j)];
  }
  return w;
}

// "J1 = 0.0045, g = 9.81": the plant parameters the linearization depends on, at their defaults.
std::string parameters_text(const Plant& p, const GiNaC::matrix& A, const GiNaC::matrix& B) {
  std::string s;
  for (const auto& prm : p.params)
    if (A.has(prm.symbol) || B.has(prm.symbol)) s += (s.empty() ? "" : ", ") + prm.name + " = " + format_number(prm.value);
  return s.empty() ? "any parameter values (the linearization depends on none)" : s;
}

// Six significant digits: weights and poles for the report (K's defaults are exact elsewhere).
std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string numbers_text(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (s.empty() ? "" : ", ") + short_number(v[i]);
  return s;
}

// `value` as the law can use it: itself, or, when it holds the constant pi (an angle's
// equilibrium, which emitted code cannot spell exactly), a parameter of the law named `name`
// whose default is its double and whose exact value, for every check, is `value` itself.
ex emittable(StepContext& c, const std::string& name, const ex& value, const std::string& what, const Location& where) {
  if (!value.has(GiNaC::Pi)) return value;
  Parameter p;
  p.name = name;
  p.value = value_at_defaults(c, value, where, what);
  p.description = what + ", exactly " + emit::to_text(printable(value)) + " (the checks use the exact value)";
  p.where = where;
  p.symbol = declare_symbol(c.scope, name, where);
  c.d.param_values[p.symbol] = value;
  c.d.params.push_back(p);
  return p.symbol;
}

}  // namespace

void lqr(StepContext& c, TomlTable& t, StepRecord& r) {
  require_plant_at_equilibrium(c, t, "an lqr step linearizes");
  WorkingSystem& w = c.d.ws;
  const Plant& p = *w.plant;
  const GiNaC::exmap point = equilibrium_point(c, p);
  const std::string at = equilibrium_text(c, point);
  const Eigen::Index n = static_cast<Eigen::Index>(w.states.size()), m = static_cast<Eigen::Index>(w.inputs.size());
  const GiNaC::matrix A = jacobian_at(w.rhs, w.states, point), B = jacobian_at(w.rhs, w.inputs, point);
  const Eigen::MatrixXd Q = weight(t, "q", n, "states"), R = weight(t, "r", m, "inputs");
  const std::string prefix = t.optional_string("gain_prefix").value_or("k");
  const Location where = t.where("kind");

  const Eigen::MatrixXd Ad = to_double(A, c.d.param_values, "A", where), Bd = to_double(B, c.d.param_values, "B", where);
  RiccatiSolution lq;
  try {
    lq = solve_care(Ad, Bd, Q, R);
  } catch (const std::invalid_argument& e) {
    throw SpecError(where, std::string("no LQR gain at ") + at + ": " + e.what());
  }
  const std::string computed_at = parameters_text(p, A, B);

  // u = u_trim - K (x - x_eq), K's entries the law's parameters.
  GiNaC::exmap law, x_eq, error;
  const bool wrap = t.boolean("wrap_angles", false);
  std::vector<bool> angle(static_cast<size_t>(n), false);
  if (wrap)
    for (const size_t i : p.angle_states()) angle[i] = true;
  for (size_t i = 0; i < w.states.size(); ++i) {
    const ex x = w.states[i];
    x_eq[x] = emittable(c, symbol_name(x) + "_eq", point.at(x), "the equilibrium's " + symbol_name(x), where);
    error[x] = angle[i] ? GiNaC::sin(x - x_eq.at(x)) : x - x_eq.at(x);
  }
  std::optional<TomlTable> exported = t.optional_table("export");
  for (Eigen::Index i = 0; i < m; ++i) {
    const ex u = w.inputs[static_cast<size_t>(i)];
    ex value = emittable(c, symbol_name(u) + "_trim", point.at(u), "the trim input " + symbol_name(u), where);
    for (Eigen::Index j = 0; j < n; ++j) {
      const ex x = w.states[static_cast<size_t>(j)];
      Parameter k;
      k.name = prefix + "_" + symbol_name(u) + "_" + symbol_name(x);
      k.value = lq.K(i, j);
      k.description = "LQR gain of " + symbol_name(u) + " on " + symbol_name(x) + " - " + symbol_name(x) + "_eq (step '" +
                      r.name + "', computed at " + computed_at + ")";
      k.where = where;
      validate_parameter(k);
      k.symbol = declare_symbol(c.scope, k.name, where, "k_{" + tex_name(c, u) + "," + tex_name(c, x) + "}");
      c.d.param_values[k.symbol] = exact_value(k.value);
      value -= k.symbol * error.at(x);
      c.d.record(r.name + ".K." + std::to_string(i) + "." + std::to_string(j), exact_value(k.value));
      c.d.params.push_back(std::move(k));
    }
    law[u] = value;
    c.d.record(r.name + ".u." + symbol_name(u), value);
    r.math.push_back(tex_name(c, u) + " = " + tex(c, value));
    if (exported) export_name(c, exported->string(symbol_name(u)), value, exported->where(symbol_name(u)));
  }
  for (const auto& x : w.states) c.d.operating_point[x] = point.at(x);
  if (exported) exported->finish();
  else w.substitute_inputs(law);

  std::string weights = "Q = diag(" + numbers_text(Q.diagonal()) + ")" + (Q.isDiagonal() ? "" : " plus off-diagonal terms") +
                        ", R = diag(" + numbers_text(R.diagonal()) + ")" + (R.isDiagonal() ? "" : " plus off-diagonal terms");
  std::string poles;
  for (Eigen::Index k = 0; k < n; ++k) {
    const std::complex<double> z = lq.closed_loop_poles[k];
    poles += (poles.empty() ? "" : ", ") + short_number(z.real()) +
             (z.imag() == 0 ? "" : (z.imag() > 0 ? " + " : " - ") + short_number(std::abs(z.imag())) + "i");
  }
  r.notes.push_back("Linearization at the equilibrium " + at + " (exact), at the plant parameters " + computed_at +
                    "; weights " + weights + ".");
  r.notes.push_back("Riccati equation solved in double (matrix sign function of the Hamiltonian, Newton-Kleinman "
                    "refinement): relative residual " + short_number(lq.relative_residual) +
                    ", P symmetric positive definite; closed-loop poles of the linearization " + poles + ".");
  r.notes.push_back("The gains " + prefix + "_<input>_<state> are the law's parameters, their defaults the computed K: "
                    "retuning them, or other plant parameters, keeps the trim input but not the optimality. " +
                    std::string(wrap ? "Angle states enter as sin(x - x_eq): the same linearization, periodic in the angle; "
                                       "still a local law."
                                     : "Angle states enter as x - x_eq without wrapping: a local law."));
  if (exported) r.notes.push_back("Exported for later steps; this step closes no loop.");
  c.d.findings.push_back("LQR gain computed at " + computed_at + ", weights " + weights);
}

}  // namespace lawgen::steps

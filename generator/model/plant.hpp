// A plant as lawgen sees it: a first-order state model  x' = f(x, u; p)  with named states,
// inputs and parameters. Plants come from a spec's Lagrangian (model/lagrange.hpp), from explicit
// state equations, or from a built-in design model such as an integrator chain.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "spec/errors.hpp"

namespace lawgen {

// A named constant of a plant or a law: symbolic in every derivation, a runtime argument of every
// generated function, with a default value.
struct Parameter {
  std::string name;
  GiNaC::realsymbol symbol;
  double value = 0;  // default
  std::string description;
  std::string unit;       // `unit = "kg"`, "" when not declared; shown in the generated headers
  bool positive = false;  // must be > 0 (masses, gains)
  bool nonzero = false;   // must be != 0 (eps: the thesis' transforms divide by it)
  bool folded = false;    // `--fold`: a constant in the laws' code (the plant's stays parametric)
  Location where;         // where it was declared, for error messages
  // The parameter range every stability verdict is also computed over (`check_at = [...]`).
  std::vector<double> check_at;
};

// The exact rational a decimal default stands for ("0.1" -> 1/10): the shortest decimal that
// round-trips to the double.
GiNaC::numeric exact_value(double v);

// The shortest decimal that reads back as `v` ("0.1", "2.5", "1e-06").
std::string format_number(double v);

// Checks `p.value` against its constraints; throws SpecError at `p.where`.
void validate_parameter(const Parameter& p);

struct LagrangeDerivation;  // model/lagrange.hpp

struct Plant {
  std::string name;   // identifier, e.g. "pvtol"
  std::string title;  // one line
  std::string source; // spec file label, e.g. "pvtol/pvtol.toml"
  std::vector<GiNaC::realsymbol> state;
  std::vector<GiNaC::realsymbol> input;
  std::vector<Parameter> params;
  std::vector<GiNaC::ex> rhs;  // d state[i]/dt
  std::vector<std::string> state_latex, input_latex;
  // [units]: a state's or input's unit ("m", "rad/s", "N"), for the generated headers' doc blocks.
  std::map<std::string, std::string> units;

  // Present when the model was derived from a Lagrangian; the report shows the steps.
  std::shared_ptr<const LagrangeDerivation> lagrange;

  // The operating point a structure step examines ([plant] equilibrium = { name = "value" }):
  // every state -> its value (0 when not listed), in the parameters; empty when none is declared.
  GiNaC::exmap equilibrium;
  GiNaC::exmap trim;  // inputs with a declared value there
  Location equilibrium_where;

  // Actuator limits ([limits] name = [lo, hi]): what the plant can receive, lo < hi, both finite;
  // in input order, inputs without a limit left out. A simulator saturates the law's command.
  struct InputLimit {
    size_t input = 0;  // index in `input`
    double lo = 0, hi = 0;
  };
  std::vector<InputLimit> limits;

  const Parameter* find_param(const std::string& name) const;
  GiNaC::lst param_symbols() const;
  // {parameter symbol -> exact default value}
  GiNaC::exmap param_values() const;
  std::vector<GiNaC::ex> state_ex() const { return {state.begin(), state.end()}; }
  std::vector<GiNaC::ex> input_ex() const { return {input.begin(), input.end()}; }

  // The vector field with the inputs set to `u` (expressions in anything).
  std::vector<GiNaC::ex> field_with(const std::vector<GiNaC::ex>& u) const;

  // The indices of the states that are angles: the vector field depends on them, and only
  // through sines and cosines of integer multiples of them (plus other terms), so that it is
  // 2 pi-periodic in each. A simulator tells a full roll from a displacement by them
  // (runtime/simulation/run_class.hpp); a state seen otherwise, or not at all, is not one.
  std::vector<size_t> angle_states() const;
};

}  // namespace lawgen

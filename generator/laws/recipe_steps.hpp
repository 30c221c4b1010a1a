// The steps a recipe's derivation is made of, one function per kind. Each reads its TOML table,
// calls the generic builder (transforms/, laws/, check/), updates the working system, records
// named quantities in the ledger for the thesis' claims, and writes a StepRecord for the report.
//
//   coordinates     states, [define] z = phi(x), [inverse] x = psi(z)       -> <name>.define.z, .rhs.z, .origin.z
//   inputs          new = [w...], [define] u = a(x) + B(x) w                -> <name>.rhs.<state>
//   extend          input, derivatives = [...], new_input                   (dynamic extension)
//   realize         equations = ["x2' = y1", ...], unknowns, virtual, on_failure = "report"|"assume"
//                                                                           -> <name>.solution.<w>, .residual.<i>,
//                                                                              .achieved.<i>, .input.<plant input>
//   surface         chain, one of lambda | poles = [n-1] | coefficients = [a0..a_{n-2}]
//                                                                           -> <name>.s, .s_dot
//   sliding_mode    chain, lambda | poles | coefficients, input,
//                   reaching = "sign"|"boundary_layer"|"super_twisting",
//                   gains = [...] or { k = , q = } (names: reaching_gain_names)
//                                                                           -> also .target, .solution, .reaching
//   backstepping    chain, input, gains                                      -> <name>.alpha<k>, .e<k>_dot(_open),
//                                                                              .V<k>_dot(_open), .u
//   design_model    model = "<name>", model_title: the working system from here on is that design model
//   define          symbols = [free...], [define] name = expression (usable by later steps)
//   controller_state states, [rhs]: law states with their dynamics (adaptive estimates)
//   lyapunov        V: V' along the current closed loop and whether it is negative -> <name>.V_dot
//   zero_dynamics   held = [...]: what remains with those states at 0, and its stability
//   include         file = "...": the [[step]]s of another file, in place
//   lagrangian      records the plant's Euler–Lagrange derivation (for claims about a model)
//   unknown         unknown, estimate, [inputs] u = expression in u and the unknown: what the true
//                   plant receives; the design continues with the estimate for the unknown (first step)
//   adaptive        surfaces = [sliding_mode steps], gain: the estimate's law derived on the true loop,
//                   V' checked                                              -> <name>.phi.<surface>,
//                                                                              .rhs.<estimate>, .V, .V_dot
//   structure       [outputs]: at the plant's [plant] equilibrium, linear controllability (exact
//                   rank), relative degrees, exact feedback linearizability (single input) and its
//                   linearizing output             -> <name>.rank, .controllable, .det_C, .r.<k>,
//                                                     .involutive (1, 0; -1 undecided), .output
//   lqr             q = [diagonal] or q_matrix = [[...]], r or r_matrix, gain_prefix = "k": at the
//                   plant's equilibrium, u = u_trim - K (x - x_eq) with K = R^-1 B^T P of the Riccati
//                   equation of the linearization; K's entries become the law's parameters
//                   <prefix>_<input>_<state>; wrap_angles = true: angles enter as sin(x - x_eq);
//                   export = { u = "name" }: define the law as `name`, close no loop
//                                                                       -> <name>.K.<i>.<j>, .u.<input>
//   pfl             coordinates = [...], new = [v...]: partial feedback linearization, q'' = v
//                                                                       -> <name>.u.<input>, .det, .rhs.<state>
//   energy_swing_up gain, width, local = { u = "expression" }, energy (default: the unactuated
//                   part's), centering = { state = "gain" }, on_failure = "refuse"|"report": energy
//                   control after a pfl, E' = beta v checked, blended into the local law by
//                   exp(-sum (1 - cos a)/(1 - cos width))
//                                                                       -> <name>.E, .E_dot, .beta,
//                                                                          .v_swing, .w, .u.<input>
#pragma once

#include <map>
#include <string>

#include "laws/derivation.hpp"
#include "spec/overrides.hpp"
#include "spec/project.hpp"
#include "spec/toml_table.hpp"

namespace lawgen {

struct StepContext {
  Project& project;
  Derivation& d;
  Scope& scope;  // the recipe's: steps declare their symbols here
  Overrides& overrides;
  std::vector<std::string> included = {};  // files read by include steps
  std::vector<std::string> include_chain = {};  // the recipe and the includes being read, resolved
  std::map<std::string, std::string> latex = {};  // the recipe's [latex]: spellings of its symbols
};

void run_step(StepContext& c, TomlTable& step);

// Parses an expression of a step: recipe scope, with inputs already chosen replaced by their values.
GiNaC::ex step_expression(StepContext& c, const SourcedText& text);

}  // namespace lawgen

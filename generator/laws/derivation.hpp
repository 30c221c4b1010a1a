// One recipe's derivation in progress: the working system, the ledger of named derived
// quantities that the thesis' claims are compared with, a record of every step for the report,
// and the design model, if the recipe declares one.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "check/claims.hpp"
#include "check/definiteness.hpp"
#include "check/hurwitz.hpp"
#include "check/hurwitz_region.hpp"
#include "laws/law.hpp"
#include "laws/realize.hpp"
#include "transforms/working_system.hpp"

namespace lawgen {

// What a step did, for the report: displayed equations (LaTeX, one per line) and sentences.
struct StepRecord {
  std::string name, kind, title;
  std::vector<std::string> math;
  std::vector<std::string> notes;
};

// A structural verdict on a whole law: closed-loop stability of its linearization, zero dynamics.
struct LawCheck {
  std::string law;    // "thesis" or "derived"
  std::string model;  // plant or design model name
  std::string what;
  bool holds = false;
  bool decided = true;  // false when the linearization does not exist (|s|^(1/2)), was not computed,
                        // or has roots on the imaginary axis and none to the right (inconclusive)
  std::string detail;
  std::string at;       // the parameter point, e.g. "eps = 0.1, g = 1"
  std::string verdict;  // short: "Hurwitz", "unstable: 1 root(s) in the right half-plane", ...
  // Exact root counts of the linearization (with multiplicity), when it was computed.
  struct RootCounts {
    int left = 0, imaginary_axis = 0, right = 0;
  };
  std::optional<RootCounts> roots;
  // The same check at every point of the declared parameter range (the parameters' check_at
  // values, crossed), when the law depends on any.
  std::vector<LawCheck> range;
  std::string range_axes;  // e.g. "g ∈ {1, 9.81} × eps ∈ {0.01, 0.1, 0.5, 1}"
  // Where in the parameters, all symbolic, the linearization is Hurwitz (exact conditions), when
  // the law is differentiable at the origin; kNotComputed with the reason when that was too large.
  std::optional<HurwitzRegion> region;
};

// An unknown constant of the true plant (step kind `unknown`). From that step on the design works
// on the plant with `estimate` in place of `unknown` (certainty equivalence); an `adaptive` step
// must then give the estimate its dynamics.
struct Uncertainty {
  GiNaC::ex unknown, estimate;
  std::vector<std::pair<GiNaC::ex, GiNaC::ex>> true_inputs;  // plant input -> what the true plant receives
  std::string step;       // the step that declared it
  bool adapted = false;   // an adaptive step has made the estimate a controller state
};

struct Derivation {
  WorkingSystem ws;
  std::map<std::string, GiNaC::ex> ledger;  // "bs.alpha3" -> expression in working states
  std::map<std::string, Realization> realizations;
  std::map<std::string, NegativityResult> negativity;  // lyapunov steps
  std::map<std::string, HurwitzResult> zero_dynamics;  // zero_dynamics steps
  std::vector<StepRecord> steps;
  std::vector<std::string> findings;  // for the report's summary: what steps proved, one clause each

  // The design model the recipe declares (a snapshot of the working system) and the map from the
  // working states at that point to the model's own symbols.
  const Plant* design_model = nullptr;
  GiNaC::exmap to_design;
  std::vector<GiNaC::ex> design_inputs;  // the working inputs at the snapshot
  WorkingSystem at_snapshot;             // the working system when the snapshot was taken

  std::optional<Uncertainty> uncertainty;
  // sign_nz(x) -> 0 for every x a linearize step shifted away from its singular value: the law
  // without the shifts, the one whose identities hold exactly.
  GiNaC::exmap unshift;
  // The coordinates a pfl step made into inputs (q'' = v): the actuated part of an energy swing-up.
  std::vector<GiNaC::ex> linearized_coordinates;

  std::vector<NamedExpr> monitors;       // in working states
  std::vector<Parameter> params;         // the recipe's own (gains)
  std::map<std::string, GiNaC::ex> ctrl_init;  // initial values of controller states, in the params (default 0)
  GiNaC::exmap param_values;             // every parameter symbol -> default (plant's and recipe's)
  // The plant state the law holds, when not the origin (an lqr step's equilibrium): state -> value
  // in the parameters. The law check linearizes there.
  GiNaC::exmap operating_point;

  void record(const std::string& key, const GiNaC::ex& value) { ledger[key] = value; }
  const GiNaC::ex& quantity(const std::string& key) const;  // throws std::out_of_range listing near keys
};

// Gives a law on the design model the maps between the true plant's state and the model's,
// when both are pure coordinate changes (no controller states involved, an inverse known).
void attach_design_maps(const Derivation& d, Law& law);

}  // namespace lawgen

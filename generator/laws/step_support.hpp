// What the step kinds of recipe_steps.cpp share: reading symbols, gains and states from a step's
// table, printing for the step record, and the step functions themselves (one file per theme:
// steps_transforms.cpp, steps_laws.cpp, steps_checks.cpp,
// steps_adaptive.cpp, steps_structure.cpp, steps_lqr.cpp, steps_swing_up.cpp). Internal to the recipe loader.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "emit/math_printer.hpp"
#include "laws/recipe_steps.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen::steps {

emit::SymbolOrder order_of(const StepContext& c);
std::string tex(const StepContext& c, const GiNaC::ex& e);   // LaTeX in the working system's order
std::string tex_name(const StepContext& c, const GiNaC::ex& s);
std::string dot(const std::string& tex);
GiNaC::ex symbol_named(StepContext& c, const std::string& name, const Location& where);
GiNaC::ex declare_or_reuse(StepContext& c, const std::string& name, const Location& where);
std::vector<GiNaC::ex> symbols_list(StepContext& c, TomlTable& t, const std::string& key, bool declare);
GiNaC::ex state_named(StepContext& c, const std::string& name, const Location& where);
// An expression in the parameters only (`what`: "gain", "pole"): a SpecError at its location otherwise.
GiNaC::ex constant_expression(StepContext& c, const SourcedText& text, const std::string& what);
// `e`, an expression in the parameters, at their defaults: a SpecError at `where` naming `what`
// ("the gain") when it is not a real number there.
double value_at_defaults(const StepContext& c, const GiNaC::ex& e, const Location& where, const std::string& what);
// An array of them (strings or numbers).
std::vector<GiNaC::ex> constant_list(StepContext& c, TomlTable& t, const std::string& key, const std::string& what);
void record_rhs(StepContext& c, const std::string& step, StepRecord& r);
void require_closed_loop(StepContext& c, TomlTable& t);
void export_name(StepContext& c, const std::string& name, const GiNaC::ex& value, const Location& where);
// A monitor's name, prefixed with its step's when an earlier step took the plain one.
std::string monitor_name(const StepContext& c, const std::string& step, const std::string& name);

// The plant at its declared equilibrium, for steps that examine the plant itself (structure, lqr):
// a SpecError unless it declares one and no step has transformed it yet (`what`: "a structure step
// examines").
void require_plant_at_equilibrium(const StepContext& c, const TomlTable& t, const std::string& what);
// Every state and input -> its value there: the declared trim inputs, the others solved from
// f(x0, u) = 0 (a SpecError when no input or more than one holds it).
GiNaC::exmap equilibrium_point(const StepContext& c, const Plant& p);
// "q1 = 0, w1 = 0, tau = 0".
std::string equilibrium_text(const StepContext& c, const GiNaC::exmap& point);

// The step kinds (recipe_steps.hpp documents their tables).
void coordinates(StepContext& c, TomlTable& t, StepRecord& r);
void inputs(StepContext& c, TomlTable& t, StepRecord& r);
void extend(StepContext& c, TomlTable& t, StepRecord& r);
void linearize(StepContext& c, TomlTable& t, StepRecord& r);
void pfl(StepContext& c, TomlTable& t, StepRecord& r);
void realize_step(StepContext& c, TomlTable& t, StepRecord& r);
void surface(StepContext& c, TomlTable& t, StepRecord& r);
void sliding_mode(StepContext& c, TomlTable& t, StepRecord& r);
void backstepping(StepContext& c, TomlTable& t, StepRecord& r);
void design_model(StepContext& c, TomlTable& t, StepRecord& r);
void define(StepContext& c, TomlTable& t, StepRecord& r);
void controller_state(StepContext& c, TomlTable& t, StepRecord& r);
void lyapunov(StepContext& c, TomlTable& t, StepRecord& r);
void zero_dynamics_step(StepContext& c, TomlTable& t, StepRecord& r);
void lagrangian(StepContext& c, TomlTable& t, StepRecord& r);
void unknown(StepContext& c, TomlTable& t, StepRecord& r);
void adaptive(StepContext& c, TomlTable& t, StepRecord& r);
void structure(StepContext& c, TomlTable& t, StepRecord& r);
void lqr(StepContext& c, TomlTable& t, StepRecord& r);
void energy_swing_up(StepContext& c, TomlTable& t, StepRecord& r);

// Whether `a` and `b` hold the same symbols in the same order.
bool same_symbols(const std::vector<GiNaC::ex>& a, const std::vector<GiNaC::ex>& b);

}  // namespace lawgen::steps

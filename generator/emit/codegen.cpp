#include "emit/codegen.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

#include "emit/c_printer.hpp"
#include "emit/escape.hpp"
#include "emit/expr_printer.hpp"
#include "emit/function_emitter.hpp"
#include "emit/identifiers.hpp"
#include "emit/prepare.hpp"
#include "report/derivation_json.hpp"
#include "report/derivation_report.hpp"
#include "spec/errors.hpp"
#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"
#include "util/fnv1a.hpp"

namespace lawgen::emit {

namespace {

// Text from the spec reaches templates as text_node()s (escape.hpp), the template choosing the
// context; identifiers (validated at spec load) and computed code are inserted as they are.

// The initializer of a const char* array: string literals separated by commas.
std::string name_list(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + cxx_string(names[i]);
  return s;
}

template <typename T>
std::vector<std::string> names_of(const std::vector<T>& symbols) {
  std::vector<std::string> out;
  for (const auto& s : symbols) out.push_back(GiNaC::ex_to<GiNaC::symbol>(s).get_name());
  return out;
}

mstch::array lines(const std::vector<std::string>& v) {
  mstch::array a;
  for (const auto& s : v) a.push_back(s);
  return a;
}

// What one header is generated for: the language, and for C99 the prefix of its functions
// (<prefix>_eval for double, <prefix>_evalf for float) and, upper-cased, of its constants. In C
// there are no namespaces: the prefix joins the generation's namespace and the plant or law, so
// that two generations, and the plant and its laws, coexist in one program.
struct Target {
  Language language;
  std::string prefix;
  std::string namespace_macro;  // the generation's, for what all its headers share
  std::string macro() const { return upper(prefix); }
};

Target target_for(const CodegenOptions& o, const std::string& name) {
  return {o.language, o.cxx_namespace + "_" + name, upper(o.cxx_namespace)};
}

// The function partial puts each doc line after "/// ": the lines are escaped for a // comment
// here. C++: one function template; C99: the function for double and for float (`variants`).
mstch::map function_context(const FunctionDef& def, const std::vector<std::string>& doc, const Target& t) {
  std::vector<std::string> comment_lines;
  for (const auto& d : doc) comment_lines.push_back(cxx_comment(d));
  if (t.language == Language::kCxx) {
    const EmittedFunction f = emit_function(def);
    return mstch::map{{"name", f.name},
                      {"parameters", f.parameters},
                      {"ops", std::to_string(f.ops)},
                      {"doc", lines(comment_lines)},
                      {"body", lines(f.body)}};
  }
  const std::string name = t.prefix + "_" + def.name;
  mstch::array variants;
  long ops = 0;
  for (const CScalar scalar : {CScalar::kDouble, CScalar::kFloat}) {
    const EmittedFunction f = emit_function(def, CDialect(scalar));
    ops = f.ops;
    variants.push_back(mstch::map{{"name", name + (scalar == CScalar::kFloat ? "f" : "")},
                                  {"parameters", f.parameters},
                                  {"body", lines(f.body)}});
  }
  return mstch::map{{"name", name}, {"ops", std::to_string(ops)}, {"doc", lines(comment_lines)}, {"variants", variants}};
}

// The index constants of one kind (states, inputs, ...) for both languages: {{#states}} {{cxx}}
// = {{index}} {{/states}}, {{c}} the C99 one.
mstch::array index_constants(const std::vector<std::string>& names, const std::string& kind, const std::string& what,
                             const Target& t, Identifiers& cxx, Identifiers& c) {
  mstch::array out;
  for (size_t i = 0; i < names.size(); ++i) {
    const auto [cxx_id, c_id] = add_index_constant(names[i], kind, what, t.macro(), cxx, c);
    out.push_back(mstch::map{{"index", std::to_string(i)}, {"cxx", cxx_id}, {"c", c_id}});
  }
  return out;
}

// What every template gets: the banner's fields and the generation's namespace. The fingerprint
// covers the command line's --set overrides too, which the banner lists: the same spec with
// other defaults is another generation.
mstch::map banner(const CodegenOptions& o, const Project& project, const std::string& spec, const std::string& hash) {
  std::string overrides;
  Fnv1a h;
  h.field(hash);
  for (const auto& a : project.overrides) {
    h.field(a);
    overrides += (overrides.empty() ? "--set " : " --set ") + a;
  }
  for (const auto& f : project.folds) {
    h.field("--fold " + f);
    overrides += (overrides.empty() ? "--fold " : " --fold ") + f;
  }
  // The project's fingerprint has them already; a source file's gets them here.
  const bool plain = project.overrides.empty() && project.folds.empty();
  const std::string fingerprint = plain || hash == project.fingerprint ? hash : h.hex();
  return mstch::map{{"version", o.version},
                    {"spec", text_node(spec)},
                    {"spec_hash", fingerprint},
                    {"has_overrides", !plain},
                    {"overrides", text_node(overrides)},
                    {"cxx_namespace", o.cxx_namespace},
                    {"macro_prefix", upper(o.cxx_namespace)}};
}

void merge(mstch::map& into, const mstch::map& from) {
  for (const auto& [k, v] : from) into[k] = v;
}

// "theta [rad]" when the spec gives a unit, else "theta".
std::string with_unit(const std::string& name, const std::string& unit) {
  return unit.empty() ? name : name + " [" + unit + "]";
}

// Whether a header's code has `p` as a constant: a law's, when it was folded (--fold); a
// plant's code never folds.
enum class Folding { kPlant, kLaw };
bool is_folded(const Parameter& p, Folding folding) { return folding == Folding::kLaw && p.folded; }

std::vector<std::string> param_doc(const std::vector<const Parameter*>& params, Folding folding) {
  std::vector<std::string> out;
  for (size_t i = 0; i < params.size(); ++i) {
    const Parameter& p = *params[i];
    out.push_back("params[" + std::to_string(i) + "] " + p.name + " = " + double_literal(p.value) +
                  (p.unit.empty() ? "" : " " + p.unit) + (p.description.empty() ? "" : ": " + p.description) +
                  (is_folded(p, folding) ? " [folded: the code has this value; params[" + std::to_string(i) +
                                               "] is not read]"
                                         : ""));
  }
  return out;
}

// The constraint of each parameter: kFixed (FIXED in C99) when folded, else positive (which
// implies nonzero), nonzero or none.
const char* constraint_name(const Parameter& p, Folding folding) {
  return is_folded(p, folding) ? "Fixed" : p.positive ? "Positive" : p.nonzero ? "Nonzero" : "None";
}

// For kParamConstraints.
std::string constraint_list(const std::vector<const Parameter*>& params, Folding folding) {
  std::string s;
  for (size_t i = 0; i < params.size(); ++i)
    s += (i ? ", " : "") + std::string("ParamConstraint::k") + constraint_name(*params[i], folding);
  return s;
}

// The same for C99, for the <PREFIX>_PARAM_CONSTRAINTS macro (enumerators of the C template's
// <MACRO_PREFIX>_PARAM_* enum).
std::string c_constraint_list(const std::vector<const Parameter*>& params, Folding folding, const Target& t) {
  std::string s;
  for (size_t i = 0; i < params.size(); ++i)
    s += (i ? ", " : "") + t.namespace_macro + "_PARAM_" + upper(constraint_name(*params[i], folding));
  return s;
}

// "x, vx, y" for a doc line.
std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s;
}

std::string fingerprint(const std::vector<const SourceFile*>& sources) {
  Fnv1a h;
  for (const auto* s : sources) {
    h.field(s->label);
    h.field(s->fingerprint);
  }
  return h.hex();
}

const SourceFile* source(const Project& project, const std::string& label) {
  for (const auto& s : project.sources)
    if (s.label == label) return &s;
  return nullptr;
}

// A plant's state equations, one line each, as plain text.
std::vector<std::string> equations(const Plant& p) {
  SymbolOrder order;
  for (const auto& s : p.state) order.order.push_back(s);
  for (const auto& s : p.input) order.order.push_back(s);
  std::vector<std::string> out;
  for (size_t i = 0; i < p.state.size(); ++i) out.push_back(p.state[i].get_name() + "' = " + to_text(p.rhs[i], order));
  return out;
}

// A C99 initializer list of double constants, for the <PREFIX>_PARAM_DEFAULTS macro.
std::string constant_list(const std::vector<double>& values) {
  std::string s;
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + double_literal(values[i]);
  return s;
}

// params[i] = default, for each Scalar the target has: param_defaults<Scalar>() in C++,
// <prefix>_param_defaults() and <prefix>_param_defaultsf() in C99.
mstch::array default_assignments(const std::vector<const Parameter*>& params, CScalar scalar) {
  mstch::array out;
  for (size_t i = 0; i < params.size(); ++i)
    out.push_back(mstch::map{{"index", std::to_string(i)}, {"value", c_constant(params[i]->value, scalar)}});
  return out;
}

// What the plant and law templates of both languages share: counts, names, parameters and their
// defaults and constraints, and the index constants (Identifiers refuses collisions).
mstch::map header_context(const Plant& p, const std::vector<const Parameter*>& params, Folding folding,
                          const Target& t, Identifiers& cxx, Identifiers& c) {
  reserve_fixed(t.macro(), cxx, c);
  std::vector<std::string> pnames, punits;
  std::vector<double> defaults;
  for (const auto* prm : params) {
    pnames.push_back(prm->name);
    punits.push_back(prm->unit);
    defaults.push_back(prm->value);
  }
  const auto states = names_of(p.state), inputs = names_of(p.input);
  // The units of the spec's [units], one per name ("" where it gives none).
  auto units_of = [&](const std::vector<std::string>& names) {
    std::vector<std::string> out;
    for (const auto& n : names) {
      const auto it = p.units.find(n);
      out.push_back(it == p.units.end() ? "" : it->second);
    }
    return out;
  };
  const auto state_units = units_of(states), input_units = units_of(inputs);
  // The doc block's order of state[] and input[], with their units.
  auto documented = [&](const std::vector<std::string>& names, const std::vector<std::string>& units) {
    std::vector<std::string> out;
    for (size_t i = 0; i < names.size(); ++i) out.push_back(with_unit(names[i], units[i]));
    return join(out);
  };
  return mstch::map{{"prefix", t.prefix},
                    {"macro", t.macro()},
                    {"num_states", std::to_string(p.state.size())},
                    {"num_inputs", std::to_string(p.input.size())},
                    {"num_params", std::to_string(params.size())},
                    {"has_params", !params.empty()},
                    {"state_names", name_list(states)},
                    {"input_names", name_list(inputs)},
                    {"param_names", name_list(pnames)},
                    {"state_units", name_list(state_units)},
                    {"input_units", name_list(input_units)},
                    {"param_units", name_list(punits)},
                    {"param_defaults", constant_list(defaults)},
                    {"param_constraints", constraint_list(params, folding)},
                    {"c_param_constraints", c_constraint_list(params, folding, t)},
                    {"param_doc", text_nodes(param_doc(params, folding))},
                    {"state_list", text_node(documented(states, state_units))},
                    {"input_list", text_node(documented(inputs, input_units))},
                    {"states", index_constants(states, "state", "state", t, cxx, c)},
                    {"inputs", index_constants(inputs, "input", "input", t, cxx, c)},
                    {"params", index_constants(pnames, "param", "parameter", t, cxx, c)},
                    {"defaults", default_assignments(params, CScalar::kDouble)},
                    {"defaults_float", default_assignments(params, CScalar::kFloat)}};
}

std::string render_plant(const Project& project, const Plant& p, const TemplateSet& t, const CodegenOptions& o) {
  FunctionDef def{"rhs",
                  {{"state", p.state_ex()}, {"input", p.input_ex()}, {"params", {}}},
                  {{"state_dot", p.rhs}}};
  std::vector<const Parameter*> params;
  for (const auto& prm : p.params) {
    def.inputs[2].symbols.push_back(prm.symbol);
    params.push_back(&prm);
  }
  std::vector<std::string> doc = {"State equations of " + p.name + ", state_dot = f(state, input; params)."};
  for (const auto& e : equations(p)) doc.push_back("  " + e);
  if (p.lagrange) doc.push_back("Derived by lawgen from the Lagrangian and generalized forces of the spec.");

  const Target target = target_for(o, p.name);
  Identifiers cxx(p.source, "plant " + p.name), c(p.source, "plant " + p.name);
  mstch::map ctx = header_context(p, params, Folding::kPlant, target, cxx, c);
  const SourceFile* src = source(project, p.source);
  const auto angles = p.angle_states();
  std::string angle_list;
  for (size_t i = 0; i < angles.size(); ++i) angle_list += (i ? ", " : "") + std::to_string(angles[i]);
  std::string limited, lows, highs;
  mstch::array limit_doc;
  for (const auto& lim : p.limits) {
    const std::string sep = limited.empty() ? "" : ", ";
    limited += sep + std::to_string(lim.input);
    lows += sep + double_literal(lim.lo);
    highs += sep + double_literal(lim.hi);
    limit_doc.push_back(text_node(p.input[lim.input].get_name() + " in [" + double_literal(lim.lo) + ", " + double_literal(lim.hi) + "]"));
  }
  merge(ctx, mstch::map{{"namespace", p.name},
                        {"title", text_node(p.title)},
                        {"num_angle_states", std::to_string(angles.size())},
                        {"has_angle_states", !angles.empty()},
                        {"angle_states", angle_list},
                        {"num_limits", std::to_string(p.limits.size())},
                        {"has_limits", !p.limits.empty()},
                        {"limited_inputs", limited},
                        {"limit_lows", lows},
                        {"limit_highs", highs},
                        {"limit_doc", limit_doc},
                        {"function", function_context(def, doc, target)}});
  merge(ctx, banner(o, project, src ? src->label : p.source, src ? src->fingerprint : project.fingerprint));
  return t.render(o.language == Language::kCxx ? "plant.hpp.mustache" : "c99/plant.h.mustache", ctx);
}

std::string render_law(const Project& project, const Law& l, const TemplateSet& t, const CodegenOptions& o) {
  const Plant& p = *l.plant;
  std::vector<const Parameter*> params;
  std::vector<GiNaC::ex> psyms;
  for (const auto& prm : p.params) params.push_back(&prm);
  for (const auto& prm : l.params) params.push_back(&prm);
  // A folded parameter is the exact rational its value stands for: the products of folded gains
  // are computed at generation, once, instead of at every call.
  GiNaC::exmap folded;
  for (const auto* prm : params) {
    psyms.push_back(prm->symbol);
    if (prm->folded) folded[prm->symbol] = exact_value(prm->value);
  }
  std::vector<GiNaC::ex> ctrl(l.ctrl_state.begin(), l.ctrl_state.end());

  const FunctionDef eval{"eval", {{"state", p.state_ex()}, {"ctrl", ctrl}, {"params", psyms}},
                         {{"input", l.output}, {"ctrl_dot", l.ctrl_rhs}}, folded};
  // eval split in two: what depends on the parameters alone, once per change (emit/prepare.hpp).
  std::vector<GiNaC::ex> eval_outputs = l.output, per_call = p.state_ex();
  eval_outputs.insert(eval_outputs.end(), l.ctrl_rhs.begin(), l.ctrl_rhs.end());
  per_call.insert(per_call.end(), ctrl.begin(), ctrl.end());
  const PreparedSplit split = split_prepared(eval_outputs, per_call);
  const FunctionDef prepare{"prepare", {{"params", psyms}}, {{"coeffs", split.values}}, folded};
  const FunctionDef eval_prepared{
      "eval_prepared",
      {{"state", p.state_ex()}, {"ctrl", ctrl}, {"params", psyms}, {"coeffs", split.coefficients}},
      {{"input", {split.outputs.begin(), split.outputs.begin() + static_cast<std::ptrdiff_t>(l.output.size())}},
       {"ctrl_dot", {split.outputs.begin() + static_cast<std::ptrdiff_t>(l.output.size()), split.outputs.end()}}},
      folded};
  std::vector<GiNaC::ex> mon;
  std::vector<std::string> mon_names;
  for (const auto& m : l.monitors) {
    mon.push_back(m.value);
    mon_names.push_back(m.name);
  }
  const FunctionDef monitors{"monitors", {{"state", p.state_ex()}, {"ctrl", ctrl}, {"params", psyms}}, {{"monitor", mon}},
                             folded};

  std::vector<GiNaC::ex> init = l.ctrl_init_expr;
  init.resize(l.ctrl_state.size(), 0);
  const FunctionDef init_fn{"ctrl_init", {{"params", psyms}}, {{"ctrl", init}}, folded};

  std::vector<std::string> eval_doc = {"The law " + l.qualified_name() + ": " + l.title + "."};
  for (const auto& d : l.definition) eval_doc.push_back(d);

  std::string init_list;
  for (size_t i = 0; i < l.ctrl_init.size(); ++i) init_list += (i ? ", " : "") + double_literal(l.ctrl_init[i]);

  const Target target = target_for(o, l.identifier());
  const std::string monitor_names = o.language == Language::kCxx ? "kMonitorNames" : target.macro() + "_MONITOR_NAMES";
  std::vector<std::string> mon_doc = {"Monitors of " + l.qualified_name() + ", monitor[i] in the order of " + monitor_names + "."};
  for (size_t i = 0; i < l.monitors.size() && i < 12; ++i) {
    const std::string text = to_text(l.monitors[i].value);
    if (text.size() < 100) mon_doc.push_back("  " + l.monitors[i].name + " = " + text);
  }
  mstch::array maps;
  if (l.true_plant) {
    std::vector<GiNaC::ex> tp;
    for (const auto& prm : l.true_plant->params) tp.push_back(prm.symbol);
    const FunctionDef from{"design_state_from_plant", {{"plant_state", l.true_plant->state_ex()}, {"plant_params", tp}},
                           {{"design_state", l.design_from_plant}}};
    const FunctionDef to{"plant_state_from_design", {{"design_state", p.state_ex()}, {"plant_params", tp}},
                         {{"plant_state", l.plant_from_design}}};
    maps.push_back(mstch::map{
        {"true_plant", l.true_plant->name},
        {"from", function_context(from, {"The design model's state from the state of " + l.true_plant->name +
                                         " (the recipe's coordinate changes); plant_params are " + l.true_plant->name + "'s."},
                                  target)},
        {"to", function_context(to, {"The state of " + l.true_plant->name + " from the design model's (the inverse map)."},
                                target)}});
  }

  std::vector<const SourceFile*> srcs;
  if (const SourceFile* s = source(project, p.source)) srcs.push_back(s);
  if (const SourceFile* s = source(project, l.source)) srcs.push_back(s);
  for (const auto& a : l.also_from)
    if (const SourceFile* s = source(project, a)) srcs.push_back(s);
  Identifiers cxx(l.source, "law " + l.qualified_name()), c(l.source, "law " + l.qualified_name());
  mstch::map ctx = header_context(p, params, Folding::kLaw, target, cxx, c);
  const auto ctrl_names = names_of(l.ctrl_state);
  merge(ctx, mstch::map{{"namespace", l.identifier()},
                        {"qualified_name", l.qualified_name()},
                        {"title", text_node(l.title)},
                        {"plant", p.name},
                        {"num_ctrl_states", std::to_string(l.ctrl_state.size())},
                        {"num_monitors", std::to_string(l.monitors.size())},
                        {"has_ctrl", !l.ctrl_state.empty()},
                        {"has_monitors", !l.monitors.empty()},
                        {"ctrl_names", name_list(ctrl_names)},
                        {"ctrl_list", text_node(join(ctrl_names))},
                        {"ctrl_init", init_list},
                        {"monitor_names", name_list(mon_names)},
                        {"ctrls", index_constants(ctrl_names, "ctrl", "controller state", target, cxx, c)},
                        {"monitor_indices", index_constants(mon_names, "monitor", "monitor", target, cxx, c)},
                        {"eval", function_context(eval, eval_doc, target)},
                        {"num_coeffs", std::to_string(split.values.size())},
                        {"prepare", function_context(prepare, {"The parameter-only part of eval: coeffs[0 .. kNumCoeffs) from params, once per "
                                                              "change of params, for eval_prepared."}, target)},
                        {"eval_prepared", function_context(eval_prepared, {"eval with its parameter-only part read from coeffs (filled by "
                                                                          "prepare from the same params): the same outputs, fewer "
                                                                          "operations per call."}, target)},
                        {"monitors", function_context(monitors, mon_doc, target)},
                        {"init", function_context(init_fn, {"The initial state of the law's own states ctrl for these params."}, target)},
                        {"maps", maps}});
  merge(ctx, banner(o, project, l.source, fingerprint(srcs)));
  return t.render(o.language == Language::kCxx ? "law.hpp.mustache" : "c99/law.h.mustache", ctx);
}

std::string render_registry(const Project& project, const LawSelection& selected, const TemplateSet& t,
                            const CodegenOptions& o) {
  mstch::array includes, plants, laws, maps;
  for (const Plant* plant : selected.plants) {
    const Plant& p = *plant;
    includes.push_back(plant_header(p));
    plants.push_back(mstch::map{{"id", p.name},
                                {"namespace", p.name},
                                {"name", text_node(p.name)},
                                {"title", text_node(p.title)},
                                {"has_params", !p.params.empty()},
                                {"has_angle_states", !p.angle_states().empty()},
                                {"has_limits", !p.limits.empty()}});
  }
  for (const Law* law : selected.laws) {
    const Law& l = *law;
    includes.push_back(law_header(l));
    laws.push_back(mstch::map{{"id", l.identifier()},
                              {"namespace", l.identifier()},
                              {"plant_id", l.plant->name},
                              {"name", text_node(l.qualified_name())},
                              {"title", text_node(l.title)},
                              {"has_ctrl", !l.ctrl_state.empty()},
                              {"has_params", !(l.params.empty() && l.plant->params.empty())},
                              {"has_monitors", !l.monitors.empty()}});
    if (l.true_plant)
      maps.push_back(mstch::map{{"id", l.identifier()}, {"namespace", l.identifier()}, {"true_plant_id", l.true_plant->name}});
  }
  mstch::map ctx{{"includes", includes},
                 {"plants", plants},
                 {"laws", laws},
                 {"maps", maps},
                 {"num_maps", std::to_string(maps.size())},
                 {"num_plants", std::to_string(selected.plants.size())},
                 {"num_laws", std::to_string(selected.laws.size())}};
  merge(ctx, banner(o, project, project.label, project.fingerprint));
  return t.render("registry.hpp.mustache", ctx);
}

}  // namespace

std::string plant_header(const Plant& p, Language language) {
  return p.name + (language == Language::kCxx ? "/plant.hpp" : "/plant.h");
}
std::string law_header(const Law& l, Language language) {
  return l.plant->name + "/laws/" + l.name + (language == Language::kCxx ? ".hpp" : ".h");
}

LawSelection select_laws(const Project& project, const std::vector<std::string>& laws) {
  LawSelection selected;
  for (const auto& name : laws)
    if (std::none_of(project.laws.begin(), project.laws.end(), [&](const Law& l) { return l.qualified_name() == name; }))
      throw std::invalid_argument("no law '" + name + "' to select");
  for (const auto& l : project.laws)
    if (laws.empty() || std::find(laws.begin(), laws.end(), l.qualified_name()) != laws.end()) selected.laws.push_back(&l);
  for (const auto& p : project.plants) {
    const bool needed = laws.empty() || std::any_of(selected.laws.begin(), selected.laws.end(), [&](const Law* l) {
                          return l->plant == &p || l->true_plant == &p;
                        });
    if (needed) selected.plants.push_back(&p);
  }
  return selected;
}

OutputSet generate_code(const Project& project, const TemplateSet& templates, const CodegenOptions& options) {
  const LawSelection selected = select_laws(project, options.laws);
  OutputSet out;
  if (options.language == Language::kC99) {
    // The plants and laws only: the law table, the registry and the report are the C++ runtime's.
    for (const Plant* p : selected.plants)
      out.add(plant_header(*p, Language::kC99), render_plant(project, *p, templates, options));
    for (const Law* l : selected.laws) out.add(law_header(*l, Language::kC99), render_law(project, *l, templates, options));
    return out;
  }
  mstch::map table_ctx;
  merge(table_ctx, banner(options, project, project.label, project.fingerprint));
  out.add("law_table.hpp", templates.render("law_table.hpp.mustache", table_ctx));
  for (const Plant* p : selected.plants) out.add(plant_header(*p), render_plant(project, *p, templates, options));
  for (const Law* l : selected.laws) out.add(law_header(*l), render_law(project, *l, templates, options));
  out.add("registry.hpp", render_registry(project, selected, templates, options));
  if (!options.laws.empty()) return out;
  out.add("report/derivation.md", report::derivation_report(project, templates, options.version));
  out.add("report/derivation.json", report::derivation_json(project, options.version));
  return out;
}

}  // namespace lawgen::emit

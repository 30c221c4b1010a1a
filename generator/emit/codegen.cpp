#include "emit/codegen.hpp"

#include <algorithm>

#include "emit/escape.hpp"
#include "emit/function_emitter.hpp"
#include "report/derivation_json.hpp"
#include "report/derivation_report.hpp"
#include "emit/math_printer.hpp"
#include "symbolic/traverse.hpp"
#include "util/fnv1a.hpp"

namespace lawgen::emit {

namespace {

// Text from the spec reaches templates as text_node()s (escape.hpp), the template choosing the
// context; identifiers (validated at spec load) and computed code are inserted as they are.

// A double literal: the shortest decimal that reads back exactly, with a ".0" if it needs one.
std::string shortest(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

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

// function.mustache puts each doc line after "/// ": the lines are escaped for a C++ comment here.
mstch::map function_context(const EmittedFunction& f, const std::vector<std::string>& doc) {
  std::vector<std::string> comment_lines;
  for (const auto& d : doc) comment_lines.push_back(cxx_comment(d));
  return mstch::map{{"name", f.name},
                    {"parameters", f.parameters},
                    {"ops", std::to_string(f.ops)},
                    {"doc", lines(comment_lines)},
                    {"body", lines(f.body)}};
}

std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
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
  // The project's fingerprint has them already; a source file's gets them here.
  const std::string fingerprint = project.overrides.empty() || hash == project.fingerprint ? hash : h.hex();
  return mstch::map{{"version", o.version},
                    {"spec", text_node(spec)},
                    {"spec_hash", fingerprint},
                    {"has_overrides", !project.overrides.empty()},
                    {"overrides", text_node(overrides)},
                    {"cxx_namespace", o.cxx_namespace},
                    {"macro_prefix", upper(o.cxx_namespace)}};
}

void merge(mstch::map& into, const mstch::map& from) {
  for (const auto& [k, v] : from) into[k] = v;
}

std::vector<std::string> param_doc(const std::vector<const Parameter*>& params) {
  std::vector<std::string> out;
  for (size_t i = 0; i < params.size(); ++i) {
    const Parameter& p = *params[i];
    out.push_back("params[" + std::to_string(i) + "] " + p.name + " = " + shortest(p.value) +
                  (p.description.empty() ? "" : ": " + p.description));
  }
  return out;
}

// The ParamConstraint of each parameter, for kParamConstraints (positive implies nonzero).
std::string constraint_list(const std::vector<const Parameter*>& params) {
  std::string s;
  for (size_t i = 0; i < params.size(); ++i) {
    const char* constraint = params[i]->positive  ? "ParamConstraint::kPositive"
                             : params[i]->nonzero ? "ParamConstraint::kNonzero"
                                                  : "ParamConstraint::kNone";
    s += (i ? ", " : "") + std::string(constraint);
  }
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

std::string render_plant(const Project& project, const Plant& p, const TemplateSet& t, const CodegenOptions& o) {
  FunctionDef def{"rhs",
                  {{"state", p.state_ex()}, {"input", p.input_ex()}, {"params", {}}},
                  {{"state_dot", p.rhs}}};
  std::vector<const Parameter*> params;
  for (const auto& prm : p.params) {
    def.inputs[2].symbols.push_back(prm.symbol);
    params.push_back(&prm);
  }
  const EmittedFunction f = emit_function(def);

  std::vector<std::string> doc = {"State equations of " + p.name + ", state_dot = f(state, input; params)."};
  for (const auto& e : equations(p)) doc.push_back("  " + e);
  if (p.lagrange) doc.push_back("Derived by lawgen from the Lagrangian and generalized forces of the spec.");

  std::vector<double> defaults;
  std::vector<std::string> pnames;
  for (const auto& prm : p.params) {
    defaults.push_back(prm.value);
    pnames.push_back(prm.name);
  }
  std::string def_list;
  for (size_t i = 0; i < defaults.size(); ++i) def_list += (i ? ", " : "") + shortest(defaults[i]);

  const SourceFile* src = source(project, p.source);
  const auto angles = p.angle_states();
  std::string angle_list;
  for (size_t i = 0; i < angles.size(); ++i) angle_list += (i ? ", " : "") + std::to_string(angles[i]);
  std::string limited, lows, highs;
  mstch::array limit_doc;
  for (const auto& lim : p.limits) {
    const std::string sep = limited.empty() ? "" : ", ";
    limited += sep + std::to_string(lim.input);
    lows += sep + shortest(lim.lo);
    highs += sep + shortest(lim.hi);
    limit_doc.push_back(text_node(p.input[lim.input].get_name() + " in [" + shortest(lim.lo) + ", " + shortest(lim.hi) + "]"));
  }
  mstch::map ctx{{"namespace", p.name},
                 {"title", text_node(p.title)},
                 {"num_states", std::to_string(p.state.size())},
                 {"num_angle_states", std::to_string(angles.size())},
                 {"has_angle_states", !angles.empty()},
                 {"angle_states", angle_list},
                 {"num_limits", std::to_string(p.limits.size())},
                 {"has_limits", !p.limits.empty()},
                 {"limited_inputs", limited},
                 {"limit_lows", lows},
                 {"limit_highs", highs},
                 {"limit_doc", limit_doc},
                 {"num_inputs", std::to_string(p.input.size())},
                 {"num_params", std::to_string(p.params.size())},
                 {"has_params", !p.params.empty()},
                 {"state_names", name_list(names_of(p.state))},
                 {"input_names", name_list(names_of(p.input))},
                 {"param_names", name_list(pnames)},
                 {"param_defaults", def_list},
                 {"param_constraints", constraint_list(params)},
                 {"param_doc", text_nodes(param_doc(params))},
                 {"function", function_context(f, doc)}};
  merge(ctx, banner(o, project, src ? src->label : p.source, src ? src->fingerprint : project.fingerprint));
  return t.render("plant.hpp.mustache", ctx);
}

std::string render_law(const Project& project, const Law& l, const TemplateSet& t, const CodegenOptions& o) {
  const Plant& p = *l.plant;
  std::vector<const Parameter*> params;
  std::vector<GiNaC::ex> psyms;
  for (const auto& prm : p.params) params.push_back(&prm);
  for (const auto& prm : l.params) params.push_back(&prm);
  for (const auto* prm : params) psyms.push_back(prm->symbol);
  std::vector<GiNaC::ex> ctrl(l.ctrl_state.begin(), l.ctrl_state.end());

  const EmittedFunction eval =
      emit_function({"eval", {{"state", p.state_ex()}, {"ctrl", ctrl}, {"params", psyms}},
                     {{"input", l.output}, {"ctrl_dot", l.ctrl_rhs}}});
  std::vector<GiNaC::ex> mon;
  std::vector<std::string> mon_names;
  for (const auto& m : l.monitors) {
    mon.push_back(m.value);
    mon_names.push_back(m.name);
  }
  const EmittedFunction monitors =
      emit_function({"monitors", {{"state", p.state_ex()}, {"ctrl", ctrl}, {"params", psyms}}, {{"monitor", mon}}});

  std::vector<GiNaC::ex> init = l.ctrl_init_expr;
  init.resize(l.ctrl_state.size(), 0);
  const EmittedFunction init_fn = emit_function({"ctrl_init", {{"params", psyms}}, {{"ctrl", init}}});

  std::vector<std::string> eval_doc = {"The law " + l.qualified_name() + ": " + l.title + "."};
  for (const auto& d : l.definition) eval_doc.push_back(d);
  std::vector<std::string> mon_doc = {"Monitors of " + l.qualified_name() + ", monitor[i] in the order of kMonitorNames."};
  for (size_t i = 0; i < l.monitors.size() && i < 12; ++i) {
    const std::string text = to_text(l.monitors[i].value);
    if (text.size() < 100) mon_doc.push_back("  " + l.monitors[i].name + " = " + text);
  }

  std::string def_list, init_list;
  std::vector<std::string> pnames;
  for (size_t i = 0; i < params.size(); ++i) {
    def_list += (i ? ", " : "") + shortest(params[i]->value);
    pnames.push_back(params[i]->name);
  }
  for (size_t i = 0; i < l.ctrl_init.size(); ++i) init_list += (i ? ", " : "") + shortest(l.ctrl_init[i]);

  mstch::array maps;
  if (l.true_plant) {
    std::vector<GiNaC::ex> tp;
    for (const auto& prm : l.true_plant->params) tp.push_back(prm.symbol);
    const EmittedFunction from = emit_function(
        {"design_state_from_plant", {{"plant_state", l.true_plant->state_ex()}, {"plant_params", tp}}, {{"design_state", l.design_from_plant}}});
    const EmittedFunction to = emit_function(
        {"plant_state_from_design", {{"design_state", p.state_ex()}, {"plant_params", tp}}, {{"plant_state", l.plant_from_design}}});
    maps.push_back(mstch::map{
        {"true_plant", l.true_plant->name},
        {"from", function_context(from, {"The design model's state from the state of " + l.true_plant->name +
                                         " (the recipe's coordinate changes); plant_params are " + l.true_plant->name + "'s."})},
        {"to", function_context(to, {"The state of " + l.true_plant->name + " from the design model's (the inverse map)."})}});
  }

  std::vector<const SourceFile*> srcs;
  if (const SourceFile* s = source(project, p.source)) srcs.push_back(s);
  if (const SourceFile* s = source(project, l.source)) srcs.push_back(s);
  for (const auto& a : l.also_from)
    if (const SourceFile* s = source(project, a)) srcs.push_back(s);
  mstch::map ctx{{"namespace", l.identifier()},
                 {"qualified_name", l.qualified_name()},
                 {"title", text_node(l.title)},
                 {"plant", p.name},
                 {"num_states", std::to_string(p.state.size())},
                 {"num_inputs", std::to_string(p.input.size())},
                 {"num_ctrl_states", std::to_string(l.ctrl_state.size())},
                 {"num_params", std::to_string(params.size())},
                 {"num_monitors", std::to_string(l.monitors.size())},
                 {"has_ctrl", !l.ctrl_state.empty()},
                 {"has_params", !params.empty()},
                 {"has_monitors", !l.monitors.empty()},
                 {"ctrl_names", name_list(names_of(l.ctrl_state))},
                 {"ctrl_init", init_list},
                 {"param_names", name_list(pnames)},
                 {"param_defaults", def_list},
                 {"param_constraints", constraint_list(params)},
                 {"param_doc", text_nodes(param_doc(params))},
                 {"monitor_names", name_list(mon_names)},
                 {"eval", function_context(eval, eval_doc)},
                 {"monitors", function_context(monitors, mon_doc)},
                 {"init", function_context(init_fn, {"The initial state of the law's own states ctrl for these params."})},
                 {"maps", maps}};
  merge(ctx, banner(o, project, l.source, fingerprint(srcs)));
  return t.render("law.hpp.mustache", ctx);
}

std::string render_registry(const Project& project, const TemplateSet& t, const CodegenOptions& o) {
  mstch::array includes, plants, laws, maps;
  for (const auto& p : project.plants) {
    includes.push_back(plant_header(p));
    plants.push_back(mstch::map{{"id", p.name},
                                {"namespace", p.name},
                                {"name", text_node(p.name)},
                                {"title", text_node(p.title)},
                                {"has_params", !p.params.empty()},
                                {"has_angle_states", !p.angle_states().empty()},
                                {"has_limits", !p.limits.empty()}});
  }
  for (const auto& l : project.laws) {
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
                 {"num_plants", std::to_string(project.plants.size())},
                 {"num_laws", std::to_string(project.laws.size())}};
  merge(ctx, banner(o, project, project.label, project.fingerprint));
  return t.render("registry.hpp.mustache", ctx);
}

}  // namespace

std::string plant_header(const Plant& p) { return p.name + "/plant.hpp"; }
std::string law_header(const Law& l) { return l.plant->name + "/laws/" + l.name + ".hpp"; }

OutputSet generate_code(const Project& project, const TemplateSet& templates, const CodegenOptions& options) {
  OutputSet out;
  mstch::map table_ctx;
  merge(table_ctx, banner(options, project, project.label, project.fingerprint));
  out.add("law_table.hpp", templates.render("law_table.hpp.mustache", table_ctx));
  for (const auto& p : project.plants) out.add(plant_header(p), render_plant(project, p, templates, options));
  for (const auto& l : project.laws) out.add(law_header(l), render_law(project, l, templates, options));
  out.add("registry.hpp", render_registry(project, templates, options));
  out.add("report/derivation.md", report::derivation_report(project, templates, options.version));
  out.add("report/derivation.json", report::derivation_json(project, options.version));
  return out;
}

}  // namespace lawgen::emit

#include "laws/recipe.hpp"

#include <algorithm>
#include <filesystem>
#include <set>

#include "check/definiteness.hpp"
#include "check/hurwitz.hpp"
#include "check/hurwitz_region.hpp"
#include "check/identity.hpp"
#include "check/structure.hpp"
#include "emit/math_printer.hpp"
#include "laws/recipe_steps.hpp"
#include "laws/thesis_comparison.hpp"
#include "model/integrator_chain.hpp"
#include "spec/parameters.hpp"
#include "spec/toml_table.hpp"
#include "symbolic/names.hpp"
#include "symbolic/evaluate.hpp"
#include "symbolic/functions.hpp"
#include "symbolic/lie.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;

namespace {

// --- the model a recipe starts from ------------------------------------------------------------

const Plant& start_model(Project& project, TomlTable& t) {
  if (t.has("plant")) {
    const std::string name = t.string("plant");
    const Plant* p = project.find_plant(name);
    if (!p) throw SpecError(t.where("plant"), "no plant named '" + name + "'");
    t.finish();
    return *p;
  }
  const std::string kind = t.string("kind");
  if (kind != "integrator_chain")
    throw SpecError(t.where("kind"), "unknown model kind '" + kind + "' (known: integrator_chain; or plant = \"...\")");
  const std::string name = t.string("name");
  const long order = t.integer("order");
  if (order < 1 || order > 64) throw SpecError(t.where("order"), "order must be between 1 and 64");
  const std::string prefix = t.optional_string("state_prefix").value_or("x");
  const std::string input = t.optional_string("input").value_or("u");
  t.finish();
  if (Plant* existing = project.find_plant(name)) {
    if (existing->state.size() != static_cast<size_t>(order) || existing->input.size() != 1 ||
        existing->input[0].get_name() != input || existing->state[0].get_name() != prefix + "1")
      throw SpecError(t.where("name"), "model '" + name + "' is already defined differently");
    return *existing;
  }
  project.scopes.emplace_back(&project.root());
  Scope& scope = project.scopes.back();
  Plant p;
  try {
    p = make_integrator_chain(name, static_cast<int>(order), prefix, input, scope);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("name"), e.what());
  }
  p.source = "built-in model";
  project.plants.push_back(std::move(p));
  project.plant_scopes[name] = &scope;
  return project.plants.back();
}

// --- laws from the derivation ------------------------------------------------------------------

// The closed-loop field of `law` on its plant: plant states then controller states.
void closed_loop(const Law& law, std::vector<ex>& states, std::vector<ex>& field) {
  states = law.plant->state_ex();
  field = law.plant->field_with(law.output);
  for (size_t i = 0; i < law.ctrl_state.size(); ++i) {
    states.push_back(law.ctrl_state[i]);
    field.push_back(law.ctrl_rhs[i]);
  }
}

// The closed loop prepared for linearization at the origin or the law's operating point, in the
// parameters at `values` (all of them symbolic when `values` is empty): the plant there, the
// controller at its initial state (the hover thrust of a dynamic extension is g, not 0). The switching term of sign() has
// derivative 0 and is left out (it is recorded); sat() is linear near 0; laws with |s|^(1/2) are
// not differentiable there.
struct AtOrigin {
  std::vector<ex> states, field;
  GiNaC::exmap origin;
  bool switching = false, smooth = true;
  // "x' = 1, ..." where the origin is not an equilibrium; empty where it is.
  std::string offset;
  std::vector<std::string> moving;  // the states whose derivative does not vanish there
};

AtOrigin at_origin(const Law& law, const GiNaC::exmap& values) {
  AtOrigin a;
  closed_loop(law, a.states, a.field);
  for (const auto& s : a.states) {
    auto it = law.operating_point.find(s);
    a.origin[s] = it == law.operating_point.end() ? ex(0) : substitute(it->second, values);
  }
  for (size_t i = 0; i < law.ctrl_state.size(); ++i)
    a.origin[law.ctrl_state[i]] = i < law.ctrl_init_expr.size() ? substitute(law.ctrl_init_expr[i], values).normal()
                                                                : ex(exact_value(law.ctrl_init[i]));
  const ex w = GiNaC::wild(0);
  for (auto& f : a.field) {
    for_each_node(f, [&](const ex& x) {
      if (!GiNaC::is_a<GiNaC::function>(x)) return;
      const std::string n = GiNaC::ex_to<GiNaC::function>(x).get_name();
      a.switching = a.switching || n == "sign";
      a.smooth = a.smooth && n != "abs";
    });
    f = substitute(f, values).subs(sat(w) == w);
  }
  if (!a.smooth) return a;
  for (size_t i = 0; i < a.states.size(); ++i) {
    const ex v = canonical_simplify(substitute(a.field[i], a.origin));
    if (v.is_zero()) continue;
    a.offset += (a.offset.empty() ? "" : ", ") + symbol_name(a.states[i]) + "' = " + emit::to_text(printable(v));
    a.moving.push_back(symbol_name(a.states[i]) + "'");
  }
  return a;
}

// Linearization of the closed loop at the origin (or the law's operating point): is it an
// equilibrium, and is it Hurwitz?
LawCheck linear_check(const Law& law, const std::string& which, const GiNaC::exmap& values) {
  LawCheck c;
  c.law = which;
  c.model = law.plant->name;
  std::string target = "the origin";
  if (!law.operating_point.empty()) {
    target = "the equilibrium ";
    for (const auto& x : law.plant->state)
      target += (target.back() == ' ' ? "" : ", ") + x.get_name() + " = " + emit::to_text(printable(law.operating_point.at(x)));
  }
  c.what = "closed-loop linearization at " + target;
  const AtOrigin a = at_origin(law, values);
  const auto& [states, field, origin, switching, smooth, offset, moving] = a;
  (void)moving;
  if (!smooth) {
    c.holds = false;
    c.decided = false;
    c.detail = "not differentiable at " + target + " (|s|^(1/2) terms); not linearized";
    c.verdict = "not linearizable";
    return c;
  }
  if (!offset.empty()) {
    c.holds = false;
    c.detail = target + " is not an equilibrium of the closed loop: " + offset + " there";
    c.verdict = "not an equilibrium";
    return c;
  }
  try {
    const HurwitzResult h = routh_hurwitz(jacobian_at(field, states, origin));
    c.holds = h.hurwitz;
    c.decided = !h.inconclusive();
    c.roots = LawCheck::RootCounts{h.left_half_plane_roots, h.imaginary_axis_roots, h.right_half_plane_roots};
    c.detail = h.summary() + (switching ? " (switching terms sign(.) excluded)" : "");
    c.verdict = h.hurwitz ? "Hurwitz"
                : h.right_half_plane_roots > 0
                    ? "unstable: " + std::to_string(h.right_half_plane_roots) + " root(s) in the right half-plane"
                    : "inconclusive: " + std::to_string(h.imaginary_axis_roots) + " root(s) on the imaginary axis";
  } catch (const std::invalid_argument& e) {
    c.holds = false;
    c.decided = false;
    c.detail = std::string("not decided: ") + e.what();
    c.verdict = "not decided";
  }
  return c;
}

// "eps = 0.1, g = 1": the values of the plant parameters in `field`'s symbols at `values`.
std::string point_text(const Project& project, const std::vector<ex>& field, const GiNaC::exmap& values) {
  std::string text;
  for (const auto& plant : project.plants)
    for (const auto& p : plant.params) {
      auto it = values.find(p.symbol);
      if (it == values.end() || std::none_of(field.begin(), field.end(), [&](const ex& f) { return f.has(p.symbol); }))
        continue;
      const std::string value = GiNaC::is_a<GiNaC::numeric>(it->second)
                                    ? format_number(GiNaC::ex_to<GiNaC::numeric>(it->second).to_double())
                                    : emit::to_text(it->second);
      text += (text.empty() ? "" : ", ") + p.name + " = " + value;
    }
  return text;
}

// Where in the parameters (the plant's and the law's, all symbolic) the linearization at the
// origin is Hurwitz, when the origin is an equilibrium for all of them.
std::optional<HurwitzRegion> symbolic_region(const Law& law) {
  const AtOrigin a = at_origin(law, {});
  if (!a.smooth) return std::nullopt;
  HurwitzRegion r;
  if (!a.offset.empty()) {
    std::string moving;
    for (const auto& m : a.moving) moving += (moving.empty() ? "" : ", ") + m;
    r.reason = "the linearization point is an equilibrium only at some values of the parameters (" + moving +
               " do not vanish identically there)";
    return r;
  }
  std::vector<ex> positive;
  for (const auto* params : {&law.plant->params, &law.params})
    for (const auto& p : *params)
      if (p.positive) positive.push_back(p.symbol);
  return hurwitz_region(jacobian_at(a.field, a.states, a.origin), positive);
}

// The region must contain exactly the points the exact numeric check found Hurwitz: a symbolic
// slip (a lost factor, a wrong sign of a determinant) fails here, at generation time.
void cross_check(const HurwitzRegion& region, const LawCheck& point, const GiNaC::exmap& values, const Law& law) {
  if (region.kind == HurwitzRegion::Kind::kNotComputed || !point.roots) return;
  if (region.contains(values) != point.holds)
    throw std::logic_error("the Hurwitz region of " + law.qualified_name() + " (" + region.text() + ") and the check at " +
                           point.at + " (" + point.verdict + ") disagree");
}

// `linear_check` at the defaults, and at every point of the declared parameter range (the
// crossed `check_at` values of the plant parameters the closed loop depends on).
LawCheck range_check(const Project& project, const Law& law, const std::string& which, const GiNaC::exmap& values) {
  std::vector<ex> states, field;
  closed_loop(law, states, field);
  for (const auto& init : law.ctrl_init_expr) field.push_back(init);
  LawCheck c = linear_check(law, which, values);
  c.at = point_text(project, field, values);
  c.region = symbolic_region(law);
  if (c.region) cross_check(*c.region, c, values, law);
  std::vector<std::pair<ex, std::vector<double>>> axes;
  for (const auto& plant : project.plants)
    for (const auto& p : plant.params)
      if (!p.check_at.empty() && std::any_of(field.begin(), field.end(), [&](const ex& f) { return f.has(p.symbol); }))
        axes.push_back({p.symbol, p.check_at});
  if (axes.empty()) return c;
  for (const auto& [symbol, at] : axes) {
    std::string values_text;
    for (double v : at) values_text += (values_text.empty() ? "" : ", ") + format_number(v);
    c.range_axes += (c.range_axes.empty() ? "" : " × ") + symbol_name(symbol) + " ∈ {" + values_text + "}";
  }
  std::vector<size_t> index(axes.size(), 0);
  for (;;) {
    GiNaC::exmap at = values;
    for (size_t a = 0; a < axes.size(); ++a) at[axes[a].first] = exact_value(axes[a].second[index[a]]);
    LawCheck point = linear_check(law, which, at);
    point.at = point_text(project, field, at);
    if (c.region) cross_check(*c.region, point, at, law);
    c.range.push_back(std::move(point));
    size_t a = 0;
    while (a < axes.size() && ++index[a] == axes[a].second.size()) index[a++] = 0;
    if (a == axes.size()) break;
  }
  return c;
}

void add_law(Project& project, Law law) {
  for (const auto& other : project.laws)
    if (other.plant == law.plant && other.name == law.name)
      throw SpecError(Location{law.source, "law.name", 0, 0}, "a law named '" + law.qualified_name() + "' exists already");
  project.laws.push_back(std::move(law));
}

Law derived_on_start(const Derivation& d, const Law& base, const Plant& start) {
  Law law = base;
  law.plant = &start;
  const WorkingSystem& w = d.ws;
  for (const auto& u : w.plant_inputs) law.output.push_back(w.in_plant_terms(u));
  for (const auto& c : w.ctrl_states) {
    law.ctrl_state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(c));
    try {
      law.ctrl_rhs.push_back(w.ctrl_rhs_in_plant_terms(c));
    } catch (const std::invalid_argument& e) {
      throw DerivationError(e.what());
    }
    const ex init = d.ctrl_init.count(symbol_name(c)) ? d.ctrl_init.at(symbol_name(c)) : ex(0);
    law.ctrl_init_expr.push_back(init);
    law.ctrl_init.push_back(GiNaC::ex_to<GiNaC::numeric>(substitute(init, d.param_values).evalf()).to_double());
  }
  for (const auto& m : d.monitors) law.monitors.push_back({m.name, w.in_plant_terms(m.value)});
  law.operating_point = d.operating_point;
  return law;
}

// The law on the design model: the inputs the design model had when it was declared, as chosen
// since, in the model's own symbols.
Law derived_on_design(const Derivation& d, const Law& base) {
  Law law = base;
  law.plant = d.design_model;
  const WorkingSystem& w = d.ws;
  for (const auto& u : d.design_inputs) {
    auto it = w.realized.find(u);
    if (it == w.realized.end()) throw DerivationError("the design model's input '" + symbol_name(u) + "' is never chosen");
    law.output.push_back(substitute(it->second, d.to_design));
  }
  for (const auto& c : w.ctrl_states) {
    if (d.to_design.count(c)) continue;  // a state of the design model itself
    const int i = w.index_of(c);
    law.ctrl_state.push_back(GiNaC::ex_to<GiNaC::realsymbol>(c));
    law.ctrl_rhs.push_back(substitute(w.rhs[static_cast<size_t>(i)], d.to_design));
    law.ctrl_init.push_back(0);
  }
  for (const auto& m : d.monitors) law.monitors.push_back({m.name, substitute(m.value, d.to_design)});
  attach_design_maps(d, law);
  return law;
}

std::vector<std::string> definition_lines(const Derivation& d, const std::string& how) {
  std::vector<std::string> out{how};
  for (const auto& s : d.steps) out.push_back("  step " + s.name + " (" + s.kind + "): " + s.title);
  for (const auto& a : d.ws.assumptions) out.push_back("  ASSUMES (not realizable on the plant): " + a);
  return out;
}

}  // namespace

std::vector<Parameter> read_recipe_parameters(const std::string& path, Overrides& overrides) {
  toml::table doc = TomlTable::parse_file(path);
  TomlTable root(doc, path, "");
  const std::string law = root.table("law").string("name");
  auto params = root.optional_table("parameters");
  if (!params) return {};
  Scope scratch;
  return read_parameters(*params, scratch, overrides, {}, law);
}

void load_recipe(Project& project, const std::string& path, const std::string& label, Overrides& overrides) {
  toml::table doc = TomlTable::parse_file(path);
  TomlTable root(doc, path, "");

  TomlTable head = root.table("law");
  Law base;
  base.name = head.string("name");
  {
    std::string why;
    if (!is_valid_symbol_name(base.name, &why)) throw SpecError(head.where("name"), "not a valid law name: " + why);
  }
  base.title = head.optional_string("title").value_or(base.name);
  base.source = label;
  const bool emits = head.boolean("emit", true);  // false: a comparison only (the thesis' model)
  // Designs outside the thesis may share a group in the report's summary ("flat").
  const std::string report_group = head.optional_string("report").value_or("");
  const std::string report_title = head.optional_string("report_title").value_or("");
  head.finish();

  TomlTable model = root.table("model");
  const Plant& start = start_model(project, model);
  project.scopes.emplace_back(project.plant_scopes.at(start.name));
  Scope& scope = project.scopes.back();

  Derivation d;
  d.ws = working_system_of(start);
  for (const auto& p : start.params) d.param_values[p.symbol] = exact_value(p.value);
  if (auto params = root.optional_table("parameters")) {
    d.params = read_parameters(*params, scope, overrides, {}, base.name);
    params->finish();
  }
  for (const auto& p : d.params) {
    if (start.find_param(p.name)) throw SpecError(p.where, "'" + p.name + "' is a parameter of the plant already");
    d.param_values[p.symbol] = exact_value(p.value);
  }

  StepContext ctx{project, d, scope, overrides};
  ctx.include_chain.push_back(std::filesystem::weakly_canonical(path).string());
  // [ctrl_init]: initial values of controller states, expressions of the parameters' defaults
  // (the extended thrust starts at the hover value g, away from its singular value 0).
  std::vector<std::pair<std::string, SourcedText>> ctrl_init;
  if (auto ci = root.optional_table("ctrl_init")) {
    for (const auto& k : ci->keys_in_file_order()) ctrl_init.push_back({k, ci->text(k)});
    ci->finish();
  }
  if (auto latex = root.optional_table("latex")) {
    for (const auto& k : latex->keys_in_file_order()) ctx.latex[k] = latex->string(k);
    latex->finish();
  }
  for (auto& step : root.tables("step")) run_step(ctx, step);
  for (const auto& inc : ctx.included) {
    register_source(project, inc);
    base.also_from.push_back(source_label(project.spec_path, inc));
  }
  for (const auto& [name, text] : ctrl_init) {
    const ex e = parse_expression(text.text, scope, text.where);
    const ex v = substitute(e, d.param_values).evalf();
    if (!GiNaC::is_a<GiNaC::numeric>(v)) throw SpecError(text.where, "must depend on parameters only");
    bool found = false;
    for (const auto& c : d.ws.ctrl_states) found = found || symbol_name(c) == name;
    if (!found) throw SpecError(text.where, "'" + name + "' is not a controller state of this design");
    d.ctrl_init[name] = e;
  }
  if (d.uncertainty && !d.uncertainty->adapted)
    throw SpecError(root.where("step"), "the unknown '" + symbol_name(d.uncertainty->unknown) + "' (step '" +
                                            d.uncertainty->step + "') is never adapted: add a step of kind \"adaptive\"");
  if (emits && !d.ws.inputs.empty()) {
    std::string names;
    for (const auto& u : d.ws.inputs) names += (names.empty() ? "" : ", ") + symbol_name(u);
    throw SpecError(root.where("step"), "the derivation leaves inputs free: " + names);
  }
  base.params = d.params;

  const bool compare = root.has("thesis_law");
  DesignRecord record;
  record.source = label;
  record.assumptions = d.ws.assumptions;

  std::vector<Law> laws;
  std::vector<std::string> which;
  if (emits) {
    Law l = derived_on_start(d, base, start);
    l.name = base.name + (compare ? "_derived" : "");
    l.title = base.title + (compare ? " — as derived by lawgen" : "");
    l.definition = definition_lines(d, "Derived by lawgen from " + label + " on " + start.name + ":");
    laws.push_back(std::move(l));
    which.push_back("derived");
  }
  if (emits && d.design_model) {
    Law l = derived_on_design(d, base);
    l.name = base.name + (compare ? "_derived" : "");
    l.title = base.title + (compare ? " — as derived by lawgen" : "") + ", on the design model";
    l.definition = definition_lines(d, "Derived by lawgen from " + label + " on the design model " + d.design_model->name + ":");
    laws.push_back(std::move(l));
    which.push_back("derived");
  }

  std::optional<Thesis> thesis;
  if (root.has("thesis") && root.has("source"))
    throw SpecError(root.where("source"), "a recipe compares with one source: [thesis] or [source], not both");
  const bool published = root.has("source");
  if (auto t = root.optional_table(published ? "source" : "thesis")) {
    thesis = read_thesis(project, *t, scope, d, published);
    finish_order(*thesis, d);
    record.section = thesis->section;
    record.title = thesis->title;
    record.summary = thesis->summary;
    record.cite = thesis->cite;
  } else {
    root.accept("thesis");
    root.accept("source");
    record.title = base.title;
    record.section = report_group;
    record.group_title = report_title;
  }

  if (compare) {
    if (!thesis) throw SpecError(root.where("thesis_law"), "[thesis_law] needs a [thesis] section");
    TomlTable tl = root.table("thesis_law");
    const std::string title = tl.optional_string("title").value_or(base.title + " — as printed in the thesis");
    read_printed_choices(tl, *thesis);
    std::optional<Law> on_design;
    if (auto dm = tl.optional_table("design_model")) {
      if (!d.design_model) throw SpecError(tl.where("design_model"), "the recipe declares no design model");
      on_design = printed_on_design(d, *thesis, *dm, base);
      on_design->name = base.name + "_printed";
      on_design->title = title + ", on the design model";
      on_design->definition = {"The law as the thesis prints it (" + label + "), on the design model " +
                               d.design_model->name + "."};
    }
    if (auto pl = tl.optional_table("plant")) {
      Law l = printed_on_plant(d, *thesis, *pl, base, start, on_design ? &*on_design : nullptr);
      l.name = base.name + "_printed";
      l.title = title;
      l.definition = {"The law as the thesis prints it (" + label + "), on " + start.name + "."};
      laws.push_back(std::move(l));
      which.push_back("thesis");
    }
    if (on_design) {
      laws.push_back(std::move(*on_design));
      which.push_back("thesis");
    }
    tl.finish();
  }

  for (size_t i = 0; i < laws.size(); ++i) {
    record.law_checks.push_back(range_check(project, laws[i], which[i], d.param_values));
    record.laws.push_back(laws[i].qualified_name());
  }

  if (thesis) {
    if (root.has("claim"))
      for (auto& c : root.tables("claim")) {
        record.claims.push_back(check_claim(c, *thesis, d, record.law_checks));
        c.finish();
      }
    else
      root.accept("claim");
  } else if (root.has("claim")) {
    throw SpecError(root.where("claim"), "claims need a [thesis] or [source] section");
  }
  root.finish();

  record.steps = d.steps;
  record.findings = d.findings;
  for (auto& l : laws) add_law(project, std::move(l));
  project.designs.push_back(std::move(record));
}

}  // namespace lawgen

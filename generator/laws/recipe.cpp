#include "laws/recipe.hpp"

#include "check/identity.hpp"
#include "emit/math_printer.hpp"
#include "laws/backstepping.hpp"
#include "model/integrator_chain.hpp"
#include "spec/parameters.hpp"
#include "spec/toml_table.hpp"

namespace lawgen {

namespace {

// The design model a recipe names: built once per project, shared by recipes that name it again
// with the same definition.
Plant& design_model(Project& project, TomlTable& t) {
  const std::string kind = t.string("kind");
  if (kind != "integrator_chain")
    throw SpecError(t.where("kind"), "unknown design model kind '" + kind + "' (known: integrator_chain)");
  const std::string name = t.string("name");
  const long order = t.integer("order");
  if (order < 1 || order > 64) throw SpecError(t.where("order"), "order must be between 1 and 64");
  const std::string prefix = t.optional_string("state_prefix").value_or("x");
  const std::string input = t.optional_string("input").value_or("u");
  t.finish();

  if (Plant* existing = project.find_plant(name)) {
    if (existing->state.size() != static_cast<size_t>(order) || existing->input.size() != 1 ||
        existing->input[0].get_name() != input || existing->state[0].get_name() != prefix + "1")
      throw SpecError(t.where("name"), "design model '" + name + "' is already defined differently");
    return *existing;
  }
  if (name == project.main_plant().name) throw SpecError(t.where("name"), "'" + name + "' is the spec's plant");
  project.scopes.emplace_back(&project.root());
  Scope& scope = project.scopes.back();
  Plant p;
  try {
    p = make_integrator_chain(name, static_cast<int>(order), prefix, input, scope);
  } catch (const std::invalid_argument& e) {
    throw SpecError(t.where("name"), e.what());
  }
  p.source = "built-in design model";
  project.plants.push_back(std::move(p));
  project.plant_scopes[name] = &scope;
  return project.plants.back();
}

void build_backstepping(Project& project, Law law, TomlTable& section, Scope& scope, Overrides& overrides) {
  const Plant& plant = *law.plant;
  if (plant.input.size() != 1)
    throw SpecError(section.where(), "backstepping here needs a single-input model ('" + plant.name + "' has " +
                                         std::to_string(plant.input.size()) + " inputs)");
  StrictFeedbackChain chain;
  try {
    chain = as_strict_feedback(plant.state_ex(), plant.rhs, plant.input[0]);
  } catch (const std::invalid_argument& e) {
    throw SpecError(section.where(), e.what());
  }

  const std::vector<double> defaults = section.numbers("gains");
  if (defaults.size() != chain.order())
    throw SpecError(section.where("gains"), "needs " + std::to_string(chain.order()) + " gains (one per state), got " +
                                                std::to_string(defaults.size()));
  std::vector<GiNaC::ex> gains;
  for (size_t i = 0; i < defaults.size(); ++i) {
    Location where = section.where("gains");
    where.key += "[" + std::to_string(i) + "]";
    law.params.push_back(make_parameter("c" + std::to_string(i + 1), defaults[i],
                                        "backstepping gain of error e" + std::to_string(i + 1), true, where, scope,
                                        overrides));
    gains.push_back(law.params.back().symbol);
  }
  section.finish();

  const BacksteppingDesign d = backstep(chain, gains);
  const BacksteppingCheck check = verify_backstepping(d);
  if (!check.error_dynamics.holds || !check.lyapunov_rate.holds)
    throw DerivationError("backstepping identities fail for " + law.qualified_name() + ": " +
                          check.error_dynamics.witness + " " + check.lyapunov_rate.witness);

  law.output = {d.control()};
  for (size_t i = 0; i < d.error.size(); ++i) law.monitors.push_back({"e" + std::to_string(i + 1), d.error[i]});
  law.monitors.push_back({"V", d.lyapunov});

  const size_t n = chain.order();
  const std::string u = plant.input[0].get_name();
  law.definition = {
      "Recursive backstepping on the strict-feedback chain " + plant.title + ":",
      "  e1 = " + GiNaC::ex_to<GiNaC::symbol>(chain.states[0]).get_name() + ", alpha1 = (-c1*e1 - f1)/g1,",
      "  e_i = xi_i - alpha_{i-1},  alpha_i = (-c_i*e_i - g_{i-1}*e_{i-1} - f_i + d/dt alpha_{i-1})/g_i,",
      "  " + u + " = alpha_" + std::to_string(n) + ".",
      "V = sum_i e_i^2/2 and V' = -sum_i c_i*e_i^2 along the closed loop:",
      "  error dynamics e_i' = -g_{i-1}*e_{i-1} - c_i*e_i + g_i*e_{i+1}: " + check.error_dynamics.how() + ";",
      "  V' identity: " + check.lyapunov_rate.how() + ".",
  };
  project.laws.push_back(std::move(law));
}

}  // namespace

void load_recipe(Project& project, const std::string& path, const std::string& label, Overrides& overrides) {
  toml::table doc = TomlTable::parse_file(path);
  TomlTable root(doc, path, "");

  TomlTable head = root.table("law");
  Law law;
  law.name = head.string("name");
  {
    std::string why;
    if (!is_valid_symbol_name(law.name, &why)) throw SpecError(head.where("name"), "not a valid law name: " + why);
  }
  law.title = head.optional_string("title").value_or(law.name);
  law.source = label;
  const std::string design = head.string("design");
  head.finish();

  TomlTable model = root.table("design_model");
  Plant& plant = design_model(project, model);
  law.plant = &plant;
  for (const auto& other : project.laws)
    if (other.plant == &plant && other.name == law.name)
      throw SpecError(root.where("law"), "a law named '" + law.qualified_name() + "' exists already");

  project.scopes.emplace_back(project.plant_scopes.at(plant.name));
  Scope& scope = project.scopes.back();

  if (design == "backstepping") {
    TomlTable section = root.table("backstepping");
    build_backstepping(project, std::move(law), section, scope, overrides);
  } else {
    throw SpecError(head.where("design"), "unknown design '" + design + "' (known: backstepping)");
  }
  root.finish();
}

}  // namespace lawgen

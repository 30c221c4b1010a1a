#include "laws/recipe_steps.hpp"

#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>

#include "laws/step_support.hpp"
#include "symbolic/traverse.hpp"

namespace lawgen {

using GiNaC::ex;
using namespace steps;

ex step_expression(StepContext& c, const SourcedText& text) {
  return substitute(parse_expression(text.text, c.scope, text.where), c.d.ws.realized);
}

void run_step(StepContext& c, TomlTable& t) {
  if (t.has("kind") && t.table_node_is_string("kind") && t.string("kind") == "include") {
    // The steps of another file, in place: the thesis repeats its reduction of §3.2 in §3.3.
    const std::string path = c.project.reads.admit(t.file(), t.string("file"), t.where("file"), "included file");
    t.finish();
    // A file that includes itself, directly or through others, would recurse without end.
    const std::string identity = std::filesystem::weakly_canonical(path).string();
    if (std::find(c.include_chain.begin(), c.include_chain.end(), identity) != c.include_chain.end()) {
      std::string chain;
      for (const auto& f : c.include_chain) chain += source_label(c.project.spec_path, f) + " -> ";
      throw SpecError(t.where("file"), "include cycle: " + chain + source_label(c.project.spec_path, path));
    }
    c.included.push_back(path);
    c.include_chain.push_back(identity);
    toml::table doc = TomlTable::parse_file(path);
    TomlTable root(doc, path, "");
    for (auto& step : root.tables("step")) run_step(c, step);
    root.finish();
    c.include_chain.pop_back();
    return;
  }
  StepRecord r;
  r.kind = t.string("kind");
  r.name = t.string("name");
  r.title = t.optional_string("title").value_or(r.name);
  static const std::map<std::string, std::function<void(StepContext&, TomlTable&, StepRecord&)>> kinds{
      {"coordinates", coordinates},   {"inputs", inputs},
      {"extend", extend},             {"realize", realize_step},
      {"surface", surface},           {"sliding_mode", sliding_mode},
      {"backstepping", backstepping}, {"design_model", design_model},
      {"define", define},             {"controller_state", controller_state},
      {"lyapunov", lyapunov},         {"zero_dynamics", zero_dynamics_step},
      {"lagrangian", lagrangian},     {"linearize", linearize},
      {"unknown", unknown},           {"adaptive", adaptive},
      {"structure", structure},       {"lqr", lqr},
      {"pfl", pfl},                   {"energy_swing_up", energy_swing_up}};
  auto it = kinds.find(r.kind);
  if (it == kinds.end()) {
    std::string known;
    for (const auto& [k, f] : kinds) known += (known.empty() ? "" : ", ") + k;
    throw SpecError(t.where("kind"), "unknown step kind '" + r.kind + "' (known: " + known + ")");
  }
  // The estimate's dynamics live in the plant's terms only: later steps could not differentiate along them.
  if (c.d.uncertainty && c.d.uncertainty->adapted)
    throw SpecError(t.where("kind"), "the adaptive step must be the recipe's last");
  for (const auto& s : c.d.steps)
    if (s.name == r.name) throw SpecError(t.where("name"), "a step named '" + r.name + "' exists already");
  it->second(c, t, r);
  t.finish();
  c.d.steps.push_back(std::move(r));
}

}  // namespace lawgen

#include "lawsim/report.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "output/json.hpp"
#include "output/summary_json.hpp"

namespace lawsim_cli {

void print_json(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall) {
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;
  const auto state_names = names_of(plant.state_names, plant.num_states);
  lawsim::JsonWriter j;
  j.begin_object();
  j.key("law").string(law.name);
  j.key("plant").string(plant.name);
  j.key("method").string(method_name(r.sim));
  if (r.sim.method == lawsim::Method::kRk4) {
    j.key("h").number(r.sim.step);
  } else {
    j.key("rtol").number(r.sim.rtol);
    j.key("atol").number(r.sim.atol);
  }
  j.key("t_end").number(r.sim.t_end);
  j.key("parameters").begin_object();
  j.key("plant");
  lawsim::write_named_values(j, names_of(plant.param_names, plant.num_params), r.plant_params);
  j.key("law");
  lawsim::write_named_values(j, names_of(law.param_names, law.num_params), r.law_params);
  j.end_object();
  lawsim::write_units(j, law);
  j.key("initial_state");
  lawsim::write_named_values(j, state_names, r.x0);
  j.key("initial_ctrl_state");
  lawsim::write_named_values(j, names_of(law.ctrl_state_names, law.num_ctrl_states), r.c0);
  j.key("verdict");
  lawsim::write_verdict(j, lawsim::classify(s));
  j.key("summary");
  lawsim::write_summary(j, s, state_names, names_of(plant.input_names, plant.num_inputs));
  if (wall) {
    j.key("wall_time").begin_object();
    j.key("runs").integer(wall->runs);
    j.key("mean_s").number(wall->mean_s);
    j.key("min_s").number(wall->min_s);
    j.end_object();
  }
  j.end_object();
  fmt::print("{}\n", j.str());
}

namespace {

std::string named_list(const std::vector<std::string>& names, const Eigen::VectorXd& values) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < names.size(); ++i) items.push_back(fmt::format("{} {:.6g}", names[i], values[static_cast<Eigen::Index>(i)]));
  return join(items);
}

}  // namespace

void print_text(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall) {
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;
  fmt::print("{} on {}, {}, t = 0 .. {}: {}\n", law.name, plant.name, method_name(r.sim), r.sim.t_end,
             lawsim::to_string(s.termination));
  fmt::print("  verdict: {}\n", lawsim::classify(s).text);
  fmt::print("  final |x| = {:.6g} at t = {:.6g}", s.final_state_norm, s.final_time);
  if (s.settling_time) fmt::print(", settled from t = {:.6g}", *s.settling_time);
  if (s.divergence_time) fmt::print(", diverged at t = {:.6g}", *s.divergence_time);
  fmt::print("\n  peak |u|: {}\n", named_list(names_of(plant.input_names, plant.num_inputs), s.peak_abs_input));
  if (!r.sim.limits.empty()) {
    std::vector<std::string> items;
    for (const auto& l : r.sim.limits)
      items.push_back(fmt::format("{} in [{:.6g}, {:.6g}] {:.4g}% of the time", plant.input_names[l.input], l.lo, l.hi,
                                  100 * s.saturated_fraction[l.input]));
    fmt::print("  saturated: {}\n", join(items));
  }
  fmt::print("  max |x|: {}\n", named_list(names_of(plant.state_names, plant.num_states), s.max_abs_state));
  fmt::print("  {} steps ({} rejected), {} plant evaluations, {} law evaluations\n", s.accepted_steps, s.rejected_steps,
             s.rhs_evals, s.law_evals);
  if (wall) fmt::print("  wall time per run over {} runs: mean {:.3g} s, min {:.3g} s\n", wall->runs, wall->mean_s, wall->min_s);
}

void list_laws(const LawList& laws) {
  std::size_t name_width = 0;
  std::size_t plant_width = 0;
  for (const gen::LawInfo* law : laws) {
    name_width = std::max(name_width, std::string_view(law->name).size());
    plant_width = std::max(plant_width, std::string_view(law->plant->name).size());
  }
  for (const gen::LawInfo* law : laws) {
    const auto dims = fmt::format("{} states, {} inputs, {} ctrl states", law->plant->num_states,
                                  law->plant->num_inputs, law->num_ctrl_states);
    fmt::print("{:<{}}  {:<{}}  {}  {}\n", law->name, name_width, law->plant->name, plant_width, dims, law->title);
  }
}

}  // namespace lawsim_cli

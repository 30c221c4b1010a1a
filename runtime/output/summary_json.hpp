// The JSON form of a run's Summary.
//
// Per-state and per-input vectors become objects keyed by name ({"x": 0.5, "theta": 0.1}), so a
// reader does not depend on the order of states. Absent optional times (not settled, not
// diverged) and non-finite numbers are null.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "output/csv.hpp"
#include "output/json.hpp"
#include "simulation/run_class.hpp"
#include "simulation/summary.hpp"

namespace lawsim {

// Writes {names[0]: values[0], ...} as the next value.
inline void write_named_values(JsonWriter& json, const std::vector<std::string>& names, const Eigen::VectorXd& values) {
  if (static_cast<Eigen::Index>(names.size()) != values.size())
    throw std::logic_error("write_named_values: " + std::to_string(names.size()) + " names for " +
                           std::to_string(values.size()) + " values");
  json.begin_object();
  for (std::size_t i = 0; i < names.size(); ++i) json.key(names[i]).number(values[static_cast<Eigen::Index>(i)]);
  json.end_object();
}

// {"name": "text", ...}, e.g. parameters' units.
inline void write_named_strings(JsonWriter& json, const std::vector<std::string>& names,
                                const std::vector<std::string>& texts) {
  if (names.size() != texts.size())
    throw std::logic_error("write_named_strings: " + std::to_string(names.size()) + " names for " +
                           std::to_string(texts.size()) + " texts");
  json.begin_object();
  for (std::size_t i = 0; i < names.size(); ++i) json.key(names[i]).string(texts[i]);
  json.end_object();
}

// A law's units as the next two members: "parameter_units" {"plant": {...}, "law": {...}} and
// "columns", the trajectory CSV's columns in order, [{"name", "unit"}, ...] ("" where the spec
// gives no unit; the CSV's header row names the columns bare).
template <class LawInfo>
void write_units(JsonWriter& json, const LawInfo& law) {
  const auto& plant = *law.plant;
  json.key("parameter_units").begin_object();
  json.key("plant");
  write_named_strings(json, detail::strings(plant.param_names, plant.num_params),
                      detail::strings(plant.param_units, plant.num_params));
  json.key("law");
  write_named_strings(json, detail::strings(law.param_names, law.num_params), detail::strings(law.param_units, law.num_params));
  json.end_object();
  json.key("columns").begin_array();
  const auto columns = law_trajectory_columns(law), units = law_trajectory_units(law);
  for (std::size_t i = 0; i < columns.size(); ++i) {
    json.begin_object();
    json.key("name").string(columns[i]);
    json.key("unit").string(units[i]);
    json.end_object();
  }
  json.end_array();
}

// Writes the summary as the next value, an object with the members termination, final_time,
// final_state, final_state_norm, settled, settling_time, settled_modulo_turns,
// settling_time_modulo_turns, diverged, divergence_time, attitudes (per angle state: name,
// max_abs, final, tail_min, tail_max, tail_max_abs_wrapped), stall_mean_step, peak_abs_input,
// saturated_fraction, max_abs_state, accepted_steps, rejected_steps, rhs_evals, law_evals.
inline void write_summary(JsonWriter& json, const Summary& s, const std::vector<std::string>& state_names,
                          const std::vector<std::string>& input_names) {
  json.begin_object();
  json.key("termination").string(to_string(s.termination));
  json.key("final_time").number(s.final_time);
  json.key("final_state");
  write_named_values(json, state_names, s.final_state);
  json.key("final_state_norm").number(s.final_state_norm);
  json.key("settled").boolean(s.settled);
  json.key("settling_time").number(s.settling_time);
  json.key("settled_modulo_turns").boolean(s.settled_modulo_turns);
  json.key("settling_time_modulo_turns").number(s.settling_time_modulo_turns);
  json.key("diverged").boolean(s.diverged());
  json.key("divergence_time").number(s.divergence_time);
  json.key("attitudes").begin_array();
  for (const auto& a : s.attitudes) {
    json.begin_object();
    json.key("state").string(state_names[static_cast<std::size_t>(a.state)]);
    json.key("max_abs").number(a.max_abs);
    json.key("final").number(a.final_value);
    json.key("tail_min").number(a.tail_min);
    json.key("tail_max").number(a.tail_max);
    json.key("tail_max_abs_wrapped").number(a.tail_max_abs_wrapped);
    json.end_object();
  }
  json.end_array();
  json.key("stall_mean_step").number(s.stall_mean_step);
  json.key("peak_abs_input");
  write_named_values(json, input_names, s.peak_abs_input);
  json.key("saturated_fraction");
  write_named_values(json, input_names, s.saturated_fraction);
  json.key("max_abs_state");
  write_named_values(json, state_names, s.max_abs_state);
  json.key("accepted_steps").integer(s.accepted_steps);
  json.key("rejected_steps").integer(s.rejected_steps);
  json.key("rhs_evals").integer(s.rhs_evals);
  json.key("law_evals").integer(s.law_evals);
  json.end_object();
}

// Writes the verdict as the next value: {"class": to_string(), "label": label(), "time", "text"}.
inline void write_verdict(JsonWriter& json, const RunVerdict& v) {
  json.begin_object();
  json.key("class").string(to_string(v.run_class));
  json.key("label").string(label(v.run_class));
  json.key("time").number(v.time);
  json.key("text").string(v.text);
  json.end_object();
}

}  // namespace lawsim

// The JSON summaries: one per run beside its CSV file, and summary.json with every run, the
// robustness comparison and the regions of attraction.
#include <filesystem>

#include "lawrun/report/report_parts.hpp"
#include "output/summary_json.hpp"

namespace lawrun {

namespace fs = std::filesystem;

namespace {

void optional_string(lawsim::JsonWriter& j, const std::optional<std::string>& text) {
  if (text) {
    j.string(*text);
  } else {
    j.null();
  }
}

}  // namespace

void write_run_json(lawsim::JsonWriter& j, const ReportInput& in, std::size_t i) {
  const PlannedRun& run = (*in.runs)[i];
  const RunOutcome& o = (*in.outcomes)[i];
  const gen::LawInfo& law = *run.law;
  const gen::PlantInfo& plant = *law.plant;
  const auto states = names_of(plant.state_names, plant.num_states);
  const auto inputs = names_of(plant.input_names, plant.num_inputs);
  j.begin_object();
  j.key("scenario").string(run.scenario->name);
  // null when the scenario reproduces no thesis figure or design.
  j.key("figures");
  optional_string(j, run.scenario->figures);
  j.key("design");
  optional_string(j, run.scenario->design);
  j.key("law").string(law.name);
  j.key("plant").string(plant.name);
  j.key("model").string(model_of(*in.registry, plant));
  j.key("method").string(run.method.label());
  j.key("sample_rate");
  if (run.method.method == lawsim::Method::kSampled) {
    j.number(run.method.sample_rate);
  } else {
    j.null();
  }
  j.key("t_end").number(run.request.sim.t_end);
  j.key("sweep").begin_object();
  for (const auto& [name, value] : run.point.values) j.key(name).number(value);
  j.end_object();
  j.key("parameters").begin_object();
  j.key("plant");
  lawsim::write_named_values(j, names_of(plant.param_names, plant.num_params), run.request.plant_params);
  j.key("law");
  lawsim::write_named_values(j, names_of(law.param_names, law.num_params), run.request.law_params);
  j.end_object();
  j.key("initial_state");
  lawsim::write_named_values(j, states, run.request.x0);
  j.key("initial_ctrl_state");
  lawsim::write_named_values(j, names_of(law.ctrl_state_names, law.num_ctrl_states), run.request.c0);
  j.key("disturbance");
  if (const auto& d = run.scenario->disturbance) {
    j.begin_object();
    j.key("state").string(d->state);
    j.key("amplitude").number(d->amplitude);
    j.key("frequency").number(d->frequency);
    j.end_object();
  } else {
    j.null();
  }
  j.key("input_bias");
  if (const auto& b = run.scenario->input_bias) {
    j.begin_object();
    j.key("input").string(b->input);
    j.key("value").number(b->value);
    j.end_object();
  } else {
    j.null();
  }
  // The law's model of the plant: null when exact, else the parameter the law has scaled.
  j.key("law_scale");
  if (run.law_model) {
    j.begin_object();
    j.key("parameter").string(run.law_model->parameter);
    j.key("factor").number(run.law_model->factor);
    j.end_object();
  } else {
    j.null();
  }
  j.key("condition").string(condition_of(*run.scenario, run.law_model));
  j.key("csv").string(run.stem + ".csv");
  lawsim::write_units(j, law);
  j.key("verdict");
  lawsim::write_verdict(j, o.verdict);
  j.key("metrics").begin_object();
  j.key("settling_time").number(o.summary.settling_time);
  j.key("peak_abs_input");
  lawsim::write_named_values(j, inputs, o.summary.peak_abs_input);
  j.key("max_abs_roll").number(o.max_abs_roll);
  j.key("roll_left_band").boolean(o.roll_left_band);
  j.key("roll_exit_time").number(o.roll_exit_time);
  j.key("total_variation_per_second");
  lawsim::write_named_values(j, inputs, o.variation_rate);
  j.key("last_step").number(o.last_step);
  j.end_object();
  j.key("summary");
  lawsim::write_summary(j, o.summary, states, inputs);
  j.end_object();
}

void write_json_files(const ReportInput& in, const std::string& out_dir) {
  lawsim::JsonWriter all;
  all.begin_object();
  all.key("scenario_file").string(in.file->path);
  all.key("derivation_report");  // null when no scenario names a design, and none was read
  optional_string(all, in.derivation ? std::optional<std::string>(in.derivation->path()) : std::nullopt);
  all.key("runs").begin_array();
  for (std::size_t i = 0; i < in.runs->size(); ++i) {
    lawsim::JsonWriter one;
    write_run_json(one, in, i);
    write_text_file((fs::path(out_dir) / ((*in.runs)[i].stem + ".json")).string(), one.str() + "\n");
    write_run_json(all, in, i);
  }
  all.end_array();
  all.key("robustness");
  write_robustness_json(all, in);
  all.key("regions");
  write_regions_json(all, in);
  all.end_object();
  write_text_file((fs::path(out_dir) / "summary.json").string(), all.str() + "\n");
}

}  // namespace lawrun

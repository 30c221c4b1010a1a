// The robustness comparison ([robustness] of the scenario file): per law, the runs of the listed
// scenarios side by side, one row per condition (disturbance, input bias, law model) and sweep
// point, one column per method, so that the nominal run and each perturbation of it can be read
// across.
#include <iterator>

#include "lawrun/report/report_parts.hpp"

namespace lawrun {

namespace {

// The listed scenarios, in the order of the [robustness] table.
std::vector<const Scenario*> listed(const ReportInput& in) {
  std::vector<const Scenario*> scenarios;
  for (const auto& name : in.file->robustness->scenarios) {
    for (const auto& s : in.file->scenarios) {
      if (s.name == name) scenarios.push_back(&s);
    }
  }
  return scenarios;
}

// The indices of the runs of the listed scenarios.
std::vector<std::size_t> compared_runs(const ReportInput& in) {
  const auto scenarios = listed(in);
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < in.runs->size(); ++i) {
    if (std::count(scenarios.begin(), scenarios.end(), (*in.runs)[i].scenario) > 0) indices.push_back(i);
  }
  return indices;
}

// Verdict, settling time and final error in one table cell.
std::string result_cell(const RunOutcome& o) {
  using lawsim::RunClass;
  const std::string what = lawsim::label(o.verdict.run_class);
  std::string text;
  switch (o.verdict.run_class) {
    case RunClass::kConverged:
    case RunClass::kConvergedAfterRoll:
      text = fmt::format("{}, t_s = {}, \\|x(T)\\| = {:.2g}", what, num(o.verdict.time), o.summary.final_state_norm);
      break;
    case RunClass::kBounded:
    case RunClass::kTumbling: text = fmt::format("{}, \\|x(T)\\| = {:.2g}", what, o.summary.final_state_norm); break;
    case RunClass::kDiverged:
    case RunClass::kStalled: text = fmt::format("{} at t = {}", what, num(o.verdict.time)); break;
  }
  return o.roll_left_band ? text + ", θ out" : text;
}

struct Row {
  const Scenario* scenario;
  std::optional<LawScale> law_model;
};

void write_law(std::string& md, const ReportInput& in, const gen::LawInfo& law) {
  auto out = std::back_inserter(md);
  const auto scenarios = listed(in);
  std::vector<MethodSpec> methods;
  std::vector<Row> rows;
  for (const auto* s : scenarios) {
    if (std::count(s->laws.begin(), s->laws.end(), &law) == 0) continue;
    for (const auto& m : s->methods) append_unique(methods, m);
    for (const auto& model : s->law_models()) rows.push_back({s, model});
  }

  std::vector<std::size_t> runs;
  for (const auto i : compared_runs(in)) {
    if ((*in.runs)[i].law == &law) runs.push_back(i);
  }
  const auto converged = std::count_if(runs.begin(), runs.end(), [&](std::size_t i) {
    return (*in.outcomes)[i].verdict.run_class == lawsim::RunClass::kConverged && !(*in.outcomes)[i].roll_left_band;
  });
  fmt::format_to(out, "### `{}`\n\nConverged with the roll angle inside (−π/2, π/2) in {} of {} runs (every sweep "
                      "point, condition and method).",
                 law.name, converged, runs.size());
  // Where it did not, by condition: the methods that failed at the same sweep points together,
  // so that no failure hides behind the count.
  std::vector<std::string> failures;
  for (const auto& row : rows) {
    std::vector<std::pair<std::string, std::vector<std::string>>> groups;  // points -> methods
    for (const auto& method : methods) {
      std::vector<std::string> failed;
      std::size_t total = 0;
      for (const auto i : runs) {
        const PlannedRun& run = (*in.runs)[i];
        if (run.scenario != row.scenario || !(run.law_model == row.law_model) || !(run.method == method)) continue;
        ++total;
        const RunOutcome& o = (*in.outcomes)[i];
        if (o.verdict.run_class != lawsim::RunClass::kConverged || o.roll_left_band) failed.push_back(run.point.text());
      }
      if (failed.empty()) continue;
      const std::string points = failed.size() == total ? "at every sweep point" : "at " + join(failed, "; ");
      const auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& g) { return g.first == points; });
      if (group == groups.end()) {
        groups.push_back({points, {method.label()}});
      } else {
        group->second.push_back(method.label());
      }
    }
    for (const auto& [points, failed_methods] : groups) {
      failures.push_back(fmt::format("- {} — {}: {}\n", condition_of(*row.scenario, row.law_model),
                                     join(failed_methods), points));
    }
  }
  md += failures.empty() ? "\n\n" : " Not converged:\n\n";
  for (const auto& line : failures) md += line;
  md += "\n| condition | scenario | sweep |";
  for (const auto& m : methods) fmt::format_to(out, " {} |", m.label());
  md += "\n|---|---|---|";
  for (std::size_t k = 0; k < methods.size(); ++k) md += "---|";
  md += '\n';
  for (const auto& row : rows) {
    for (const auto& point : in.file->robustness->points) {
      std::string cells;
      for (const auto& method : methods) {
        std::string text = "—";
        for (const auto i : runs) {
          const PlannedRun& run = (*in.runs)[i];
          if (run.scenario == row.scenario && run.law_model == row.law_model && run.method == method &&
              run.point == point) {
            text = result_cell((*in.outcomes)[i]);
          }
        }
        cells += fmt::format(" {} |", text);
      }
      fmt::format_to(out, "| {} | `{}` | {} |{}\n", cell(condition_of(*row.scenario, row.law_model)),
                     row.scenario->name, point.text(), cells);
    }
  }
  md += '\n';
}

}  // namespace

std::string condition_of(const Scenario& scenario, const std::optional<LawScale>& law_model) {
  std::vector<std::string> parts;
  if (law_model) parts.push_back(law_model->label());
  if (const auto& d = scenario.disturbance) {
    parts.push_back(fmt::format("disturbance {} sin({} t) on {}' ({})", num(d->amplitude), num(d->frequency), d->state,
                                md_text(d->description)));
  }
  if (const auto& b = scenario.input_bias) {
    parts.push_back(fmt::format("input bias {} on {} ({})", num(b->value), b->input, md_text(b->description)));
  }
  return parts.empty() ? "nominal" : join(parts);
}

void write_robustness(std::string& md, const ReportInput& in) {
  if (!in.file->robustness) return;
  auto out = std::back_inserter(md);
  const auto scenarios = listed(in);
  std::vector<std::string> names;
  std::vector<const gen::LawInfo*> laws;
  for (const auto* s : scenarios) {
    names.push_back(fmt::format("`{}`", s->name));
    for (const auto* law : s->laws) append_unique(laws, law);
  }
  std::vector<std::string> points;
  for (const auto& point : in.file->robustness->points) points.push_back(point.text());
  fmt::format_to(out,
                 "## Robustness\n\n"
                 "The runs of scenarios {} compared law by law. Each row is one condition at one sweep point: "
                 "*nominal* (the law's model of the plant exact, no disturbance, no bias), a law model with a "
                 "scaled parameter, a disturbance or an input bias (each scenario's notes say why it was "
                 "chosen); each column one method, the continuous loop (dopri5) or the law sampled with a "
                 "zero-order hold. A cell gives the verdict, the settling time t_s and the final error |x(T)|, "
                 "the norm of the plant state at the end of the run; \"θ out\" marks a run whose roll angle "
                 "left (−π/2, π/2). The tables show {}; the counts above each cover every sweep point. Every "
                 "run's trajectory and summary are under `runs/<scenario>/`.\n\n",
                 join(names), join(points));
  for (const auto* law : laws) write_law(md, in, *law);
}

void write_robustness_json(lawsim::JsonWriter& j, const ReportInput& in) {
  if (!in.file->robustness) {
    j.null();
    return;
  }
  j.begin_object();
  j.key("scenarios").begin_array();
  for (const auto& name : in.file->robustness->scenarios) j.string(name);
  j.end_array();
  // Every run of those scenarios, at every sweep point (the report's tables show some points).
  j.key("runs").begin_array();
  for (const auto i : compared_runs(in)) {
    const PlannedRun& run = (*in.runs)[i];
    const RunOutcome& o = (*in.outcomes)[i];
    j.begin_object();
    j.key("law").string(run.law->name);
    j.key("scenario").string(run.scenario->name);
    j.key("condition").string(condition_of(*run.scenario, run.law_model));
    j.key("sweep").begin_object();
    for (const auto& [name, value] : run.point.values) j.key(name).number(value);
    j.end_object();
    j.key("method").string(run.method.label());
    j.key("verdict").string(lawsim::to_string(o.verdict.run_class));
    j.key("settling_time").number(o.summary.settling_time);
    j.key("final_error").number(o.summary.final_state_norm);
    j.key("max_abs_roll").number(o.max_abs_roll);
    j.key("roll_left_band").boolean(o.roll_left_band);
    j.key("csv").string(run.stem + ".csv");
    j.end_object();
  }
  j.end_array();
  j.end_object();
}

}  // namespace lawrun

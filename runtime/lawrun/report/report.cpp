#include "lawrun/report/report.hpp"

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <iterator>
#include <sstream>
#include <string_view>
#include <system_error>
#include <tuple>

#include <fmt/format.h>

#include "lawrun/report/report_parts.hpp"
#include "output/atomic_file.hpp"

namespace lawrun {

namespace {

// "a" or "a–b", at the precision of the tables.
std::string range(const std::vector<double>& values) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return num(*lo) == num(*hi) ? num(*lo) : fmt::format("{}–{}", num(*lo), num(*hi));
}

// The value of the input called `name`, if the law's plant has one.
std::optional<double> input_value(const gen::PlantInfo& plant, const Eigen::VectorXd& values, const std::string& name) {
  for (int i = 0; i < plant.num_inputs; ++i) {
    if (name == plant.input_names[i]) return values[i];
  }
  return std::nullopt;
}

// The input names of the laws' plants: those of the plant with the most inputs first (u1, u2
// rather than chain6's lone u2 first), then any others in order of appearance.
std::vector<std::string> input_names(std::vector<const gen::LawInfo*> laws) {
  std::stable_sort(laws.begin(), laws.end(), [](const gen::LawInfo* a, const gen::LawInfo* b) {
    return a->plant->num_inputs > b->plant->num_inputs;
  });
  std::vector<std::string> names;
  for (const auto* law : laws) {
    for (const auto& name : names_of(law->plant->input_names, law->plant->num_inputs)) append_unique(names, name);
  }
  return names;
}

// A run's method, with its law model when that is not exact: "sampled 1000 Hz, law eps = 0.8 × plant's".
std::string method_and_model(const PlannedRun& run) {
  return run.law_model ? fmt::format("{}, {}", run.method.label(), run.law_model->label()) : run.method.label();
}

// The runs of one scenario ordered for reading: by law, then method, then law model, then sweep
// point.
std::vector<std::size_t> runs_of(const ReportInput& in, const Scenario& scenario) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < in.runs->size(); ++i) {
    if ((*in.runs)[i].scenario == &scenario) indices.push_back(i);
  }
  const auto position = [](const auto& items, const auto& item) {
    return std::find(items.begin(), items.end(), item) - items.begin();
  };
  std::stable_sort(indices.begin(), indices.end(), [&](std::size_t a, std::size_t b) {
    const PlannedRun& ra = (*in.runs)[a];
    const PlannedRun& rb = (*in.runs)[b];
    const auto models = scenario.law_models();
    return std::make_tuple(position(scenario.laws, ra.law), position(scenario.methods, ra.method),
                           position(models, ra.law_model)) <
           std::make_tuple(position(scenario.laws, rb.law), position(scenario.methods, rb.method),
                           position(models, rb.law_model));
  });
  return indices;
}

// How a group of runs ended, counted by verdict: "converged in 6 of 6 (settling t = 9.53)".
std::string tally(const ReportInput& in, const std::vector<std::size_t>& indices) {
  using lawsim::RunClass;
  // What is measured per class: the settling time, the final |x|, or where the run stopped.
  const auto measure = [](RunClass c) {
    switch (c) {
      case RunClass::kConverged:
      case RunClass::kConvergedAfterRoll: return "settling t";
      case RunClass::kBounded:
      case RunClass::kTumbling: return "final |x|";
      case RunClass::kDiverged:
      case RunClass::kStalled: break;
    }
    return "t";
  };
  std::vector<std::string> clauses;
  for (const auto c : lawsim::kRunClasses) {
    std::vector<double> values;
    for (const auto i : indices) {
      const RunOutcome& o = (*in.outcomes)[i];
      if (o.verdict.run_class != c) continue;
      values.push_back(o.verdict.time.value_or(o.summary.final_state_norm));
    }
    if (!values.empty()) {
      clauses.push_back(fmt::format("{} in {} of {} ({} = {})", lawsim::label(c), values.size(), indices.size(),
                                    measure(c), range(values)));
    }
  }
  return join(clauses);
}

void write_how(std::string& md, const ReportInput& in) {
  const ScenarioFile& file = *in.file;
  const auto& run = file.run;
  auto out = std::back_inserter(md);
  fmt::format_to(out, "## How the runs were made\n\n");

  std::vector<const gen::PlantInfo*> plants;
  for (const auto& scenario : file.scenarios) {
    for (const auto* law : scenario.laws) append_unique(plants, law->plant);
  }
  fmt::format_to(out, "- **Models.**");
  for (const auto* plant : plants) {
    fmt::format_to(out, " `{}` ({}): {}.", plant->name, model_of(*in.registry, *plant), md_text(plant->title));
  }
  // The thesis' sentences only where the file reproduces the thesis (its scenarios name designs).
  const bool thesis = file.names_designs();
  fmt::format_to(out, " A law named `<plant>.<law>` runs on that plant{}.\n",
                 thesis ? "; the thesis designs its FOSMC and backstepping laws on the design model and claims them "
                          "for the aircraft, so both are run"
                        : "");
  fmt::format_to(out,
                 "- **Initial conditions.** Each scenario gives its initial condition in the coordinates of one "
                 "plant{}. A run on another plant starts from its image under the generated design map "
                 "(`plant_state_from_design` or `design_state_from_plant` of a `DesignMapInfo`), evaluated with "
                 "the true plant's parameters at that sweep point; where several maps connect the two plants, "
                 "lawrun checks that they agree. Each run's JSON file records its `initial_state`.\n",
                 thesis ? " (the figure captions' (x1(0), ..., x6(0)) are the states of the design the figures belong to)"
                        : "");

  std::vector<std::string> axes;
  for (const auto& axis : file.sweep) {
    std::vector<std::string> values;
    for (const double v : axis.values) values.push_back(num(v));
    axes.push_back(fmt::format("{} ∈ {{{}}}", axis.name, join(values)));
  }
  fmt::format_to(out,
                 "- **Sweep.** Every scenario runs at {}: each value is set by name in the plant's and in the "
                 "law's parameter vector (the law's model of the plant is then exact, except in the runs with a "
                 "scaled law parameter, below).",
                 join(axes));
  for (const auto* plant : plants) {
    bool depends = false;
    for (const auto& scenario : file.scenarios) {
      for (const auto* law : scenario.laws) {
        if (law->plant != plant) continue;
        for (const auto& axis : file.sweep) {
          for (const auto& names : {names_of(law->param_names, law->num_params),
                                    names_of(plant->param_names, plant->num_params)}) {
            depends = depends || std::count(names.begin(), names.end(), axis.name) > 0;
          }
        }
      }
    }
    if (!depends) {
      fmt::format_to(out, " Neither `{}` nor its laws have any of the swept parameters.", plant->name);
    }
  }
  fmt::format_to(out, "\n");

  fmt::format_to(out,
                 "- **Methods.** `dopri5`: the continuous closed loop, adaptive Dormand–Prince 5(4) with rtol = {}, "
                 "atol = {}, at most {} accepted steps. `sampled N Hz`: the law is evaluated N times per second "
                 "and its outputs are held in between (zero-order hold, as on hardware), the plant being "
                 "integrated between samples by the same dopri5. Output rows every {} s; the duration is given "
                 "per scenario.\n",
                 run.rtol, run.atol, run.max_steps, run.output_dt);
  fmt::format_to(out,
                 "- **Verdicts.** {} Angle states are the plant's coordinates its dynamics see only through "
                 "sin and cos (the generated registry lists them: `theta` of pvtol; chain6 has none). A stalled "
                 "dopri5 run is the integrator chattering across a sliding-mode law's switching surface: the "
                 "sign() term switches within every step, which the error control answers with tiny steps — the "
                 "reason for the sampled runs.\n",
                 lawsim::thresholds_sentence(run.settle_threshold, run.divergence_bound));
  fmt::format_to(out,
                 "- **Chattering (TV/s).** The total variation of an input, sum_k |u_(k+1) − u_k|, divided "
                 "by the simulated time: how far the input travels per second. For the sampled runs the sum "
                 "runs over the law's samples (the values actually held), for dopri5 over the output rows. A "
                 "smooth input that settles has a small one; a sign() switching at every sample, 2k per sample. "
                 "(The plotted input of a sampled run is the held value at the output rows, which can alias "
                 "switching faster than the rows.)\n");
  fmt::format_to(out,
                 "- **Roll.** max |θ| over the run (the roll angle: `theta` of pvtol, `x5` of chain6, as the "
                 "scenario file's `[plants]` says), and the first output row at which θ left (−π/2, π/2), "
                 "i.e. the aircraft turned on its side.\n");
  fmt::format_to(out,
                 "- **Perturbations.** A scenario may add a disturbance d(t) to the derivative of one plant "
                 "state; an *input bias*, a constant the plant receives on top of the law's command on one "
                 "input (an actuator offset the law does not know of; the recorded input is the law's "
                 "command); and *law models*: for each factor of a `law_scale`, one more run in which the law's "
                 "value of a plant parameter is that factor times the plant's.\n\n");
}

void write_table(std::string& md, const ReportInput& in, const Scenario& scenario) {
  const auto inputs = input_names(scenario.laws);
  auto out = std::back_inserter(md);
  md += "| law | model | sweep | method | verdict | settling t |";
  for (const auto& name : inputs) fmt::format_to(out, " peak \\|{}\\| |", name);
  md += " max \\|θ\\| | θ left at |";
  for (const auto& name : inputs) fmt::format_to(out, " TV({})/s |", name);
  md += "\n|";
  for (std::size_t column = 0; column < 8 + 2 * inputs.size(); ++column) md += "---|";
  md += '\n';
  for (const auto i : runs_of(in, scenario)) {
    const PlannedRun& run = (*in.runs)[i];
    const RunOutcome& o = (*in.outcomes)[i];
    const gen::PlantInfo& plant = *run.law->plant;
    fmt::format_to(out, "| `{}` | {} | {} | {} | {} | {} |", run.law->name, plant.name, run.point.text(),
                   method_and_model(run), cell(o.verdict.text), num(o.summary.settling_time));
    for (const auto& name : inputs) fmt::format_to(out, " {} |", num(input_value(plant, o.summary.peak_abs_input, name)));
    const std::string left = o.roll_exit_time ? num(*o.roll_exit_time) : (o.roll_left_band ? "between rows" : "no");
    fmt::format_to(out, " {} | {} |", num(o.max_abs_roll), left);
    for (const auto& name : inputs) fmt::format_to(out, " {} |", num(input_value(plant, o.variation_rate, name)));
    md += '\n';
  }
  md += '\n';
}

void write_scenario(std::string& md, const ReportInput& in, const Scenario& scenario) {
  auto out = std::back_inserter(md);
  fmt::format_to(out, "### `{}`: {}{}\n\n", scenario.name, md_text(scenario.title),
                 scenario.figures ? fmt::format(" (thesis figs. {})", md_text(*scenario.figures)) : "");
  std::vector<std::string> ic;
  for (const double v : scenario.ic) ic.push_back(num(v));
  fmt::format_to(out, "Initial condition, in the coordinates of `{}` ({}): ({}). Duration {} s.", scenario.ic_plant->name,
                 join(names_of(scenario.ic_plant->state_names, scenario.ic_plant->num_states)), join(ic),
                 num(scenario.duration));
  if (scenario.disturbance) {
    const auto& d = *scenario.disturbance;
    fmt::format_to(out, " Disturbance: d(t) = {} sin({} t) added to {}' ({}).", num(d.amplitude), num(d.frequency),
                   d.state, md_text(d.description));
  }
  if (scenario.input_bias) {
    const auto& b = *scenario.input_bias;
    fmt::format_to(out, " Input bias: the plant receives {} + {} ({}).", b.input, num(b.value), md_text(b.description));
  }
  if (!scenario.law_scales.empty()) {
    std::vector<std::string> models;
    for (const auto& scale : scenario.law_scales) models.push_back(scale.label());
    fmt::format_to(out, " Besides the exact law model, every run is repeated with: {}.", join(models));
  }
  if (!scenario.notes.empty()) fmt::format_to(out, " {}", md_text(scenario.notes));
  fmt::format_to(out, "\n\n");
  if (!scenario.absent_laws.empty()) {
    std::vector<std::string> absent;
    for (const auto& name : scenario.absent_laws) absent.push_back(fmt::format("`{}`", name));
    fmt::format_to(out, "Optional laws not in this registry, skipped: {}.\n\n", join(absent));
  }

  for (const auto& set : *in.plots) {
    if (set.scenario != &scenario) continue;
    fmt::format_to(out, "Plots at {} ({} runs", set.point.text(), scenario.plot_method.label());
    std::vector<std::string> silent;
    for (const auto* law : scenario.laws) {
      if (law->num_monitors == 0) silent.push_back(fmt::format("`{}`", law->name));
    }
    if (!silent.empty()) fmt::format_to(out, "; without monitors, so absent from the surface plot: {}", join(silent));
    fmt::format_to(out, "):\n\n");
    for (const auto& image : set.images) fmt::format_to(out, "![{}]({})\n", md_text(image.title), image.path);
    md += '\n';
  }
  write_table(md, in, scenario);
}

void write_design(std::string& md, const ReportInput& in, const std::string& design) {
  std::vector<const Scenario*> scenarios;
  for (const auto& s : in.file->scenarios) {
    if (s.design == design) scenarios.push_back(&s);
  }
  // The summary is plain text from derivation.json: inert Markdown here, like every scenario text.
  const std::string& summary = *in.derivation->find(design);
  const std::string heading = summary.substr(0, summary.find(':'));
  auto out = std::back_inserter(md);
  fmt::format_to(out, "## {}\n\n", md_text(heading));
  fmt::format_to(out, "What the derivation report's summary (`{}`) says of this design:\n\n> {}\n\n",
                 in.derivation->path(), md_text(summary));

  std::vector<const gen::LawInfo*> laws;
  std::vector<const gen::PlantInfo*> plants;
  for (const auto* s : scenarios) {
    for (const auto* law : s->laws) {
      append_unique(laws, law);
      append_unique(plants, law->plant);
    }
  }
  std::vector<std::string> names;
  for (const auto* s : scenarios) names.push_back(fmt::format("`{}`", s->name));
  // The perturbed runs (disturbance, input bias, a scaled law parameter) would blur what the
  // design does as designed; they are in the scenarios' tables and the robustness section.
  fmt::format_to(out,
                 "What the runs show (scenarios {}; every sweep point and method; unperturbed runs only: no "
                 "disturbance, no input bias, the law's model exact):\n\n",
                 join(names));
  const auto select = [&](auto&& keep) {
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < in.runs->size(); ++i) {
      const PlannedRun& run = (*in.runs)[i];
      if (run.scenario->design == design && unperturbed(run) && keep(run)) indices.push_back(i);
    }
    return indices;
  };
  for (const auto* plant : plants) {
    const auto on_plant = select([&](const PlannedRun& r) { return r.law->plant == plant; });
    const auto converged = std::count_if(on_plant.begin(), on_plant.end(), [&](std::size_t i) {
      return (*in.outcomes)[i].verdict.run_class == lawsim::RunClass::kConverged;
    });
    fmt::format_to(out, "- On `{}` ({}): {} of {} runs converged.\n", plant->name, model_of(*in.registry, *plant),
                   converged, on_plant.size());
  }
  for (const auto* law : laws) {
    const auto& roll_name = law->plant->state_names[in.file->roles(*law->plant).roll[0]];
    std::vector<MethodSpec> methods;
    for (const auto* s : scenarios) {
      for (const auto& m : s->methods) {
        if (std::count(s->laws.begin(), s->laws.end(), law) > 0) append_unique(methods, m);
      }
    }
    fmt::format_to(out, "- `{}` on `{}`:", law->name, law->plant->name);
    for (const auto& method : methods) {
      const auto indices = select([&](const PlannedRun& r) { return r.law == law && r.method == method; });
      fmt::format_to(out, " {}: {};", method.label(), tally(in, indices));
    }
    const auto all = select([&](const PlannedRun& r) { return r.law == law; });
    const auto left = std::count_if(all.begin(), all.end(), [&](std::size_t i) { return (*in.outcomes)[i].roll_left_band; });
    fmt::format_to(out, " {} left (−π/2, π/2) in {} of {} runs.\n", roll_name, left, all.size());
  }
  md += '\n';
  for (const auto* s : scenarios) write_scenario(md, in, *s);
}

std::string cell_code(const RunOutcome& o) {
  using lawsim::RunClass;
  const double t = o.verdict.time.value_or(0.0);
  std::string code;
  switch (o.verdict.run_class) {
    case RunClass::kConverged: code = fmt::format("conv@{:.3g}", t); break;
    case RunClass::kConvergedAfterRoll: code = fmt::format("roll+conv@{:.3g}", t); break;
    case RunClass::kBounded: code = "bounded"; break;
    case RunClass::kTumbling: code = "tumbling"; break;
    case RunClass::kDiverged: code = fmt::format("div@{:.3g}", t); break;
    case RunClass::kStalled: code = fmt::format("stall@{:.3g}", t); break;
  }
  return o.roll_left_band ? code + "^" : code;
}

}  // namespace

void write_text_file(const std::string& path, const std::string& text) {
  lawsim::AtomicFile file(path);
  if (std::fputs(text.c_str(), file.stream()) < 0) throw std::system_error(errno, std::generic_category(), path);
  file.commit();
}

std::string report_markdown(const ReportInput& in) {
  std::string md;
  auto out = std::back_inserter(md);
  // A file whose scenarios name no thesis design gets neither the thesis' title nor its sections.
  const bool thesis = in.file->names_designs();
  fmt::format_to(out, "# {}\n\n",
                 thesis ? "The thesis' simulations, rerun: design models and the true aircraft" : "Simulation runs");
  fmt::format_to(out,
                 "Written by lawrun from `{}`: {} runs. Every verdict in this report is measured from those runs "
                 "(trajectories and JSON summaries under `runs/`, all of them in `summary.json`){}. The robustness "
                 "comparison and the regions of attraction, when the scenario file asks for them, close the "
                 "report.\n\n",
                 in.file->path, in.runs->size(),
                 thesis ? fmt::format("; the reasons quoted per design are the summary of lawgen's derivation "
                                      "report, `{}`",
                                      in.derivation->path())
                        : "");
  write_how(md, in);
  std::vector<std::string> designs;
  for (const auto& s : in.file->scenarios) {
    if (s.design) append_unique(designs, *s.design);
  }
  for (const auto& design : designs) write_design(md, in, design);
  std::vector<const Scenario*> without_design;
  for (const auto& s : in.file->scenarios) {
    if (!s.design) without_design.push_back(&s);
  }
  if (!without_design.empty()) fmt::format_to(out, "## {}\n\n", thesis ? "Other scenarios" : "Scenarios");
  for (const auto* s : without_design) write_scenario(md, in, *s);
  write_robustness(md, in);
  write_regions(md, in);
  return md;
}

void print_table(const ReportInput& in, std::FILE* out) {
  const auto points = in.file->sweep_points();
  std::size_t scenario_width = 8;
  std::size_t law_width = 3;
  std::size_t method_width = 6;
  std::size_t cell_width = 0;
  for (std::size_t i = 0; i < in.runs->size(); ++i) {
    const PlannedRun& run = (*in.runs)[i];
    scenario_width = std::max(scenario_width, run.scenario->name.size());
    law_width = std::max(law_width, std::string_view(run.law->name).size());
    method_width = std::max(method_width, method_and_model(run).size());
    cell_width = std::max({cell_width, cell_code((*in.outcomes)[i]).size(), run.point.label().size()});
  }
  fmt::print(out, "{:<{}}  {:<{}}  {:<{}}", "scenario", scenario_width, "law", law_width, "method", method_width);
  for (const auto& point : points) fmt::print(out, "  {:<{}}", point.label(), cell_width);
  fmt::print(out, "\n");
  for (const auto& scenario : in.file->scenarios) {
    const auto indices = runs_of(in, scenario);
    // runs_of orders by law, method and law model, each group listing the sweep points in order.
    for (std::size_t g = 0; g < indices.size(); g += points.size()) {
      const PlannedRun& run = (*in.runs)[indices[g]];
      fmt::print(out, "{:<{}}  {:<{}}  {:<{}}", scenario.name, scenario_width, run.law->name, law_width,
                 method_and_model(run), method_width);
      for (std::size_t p = 0; p < points.size(); ++p) {
        fmt::print(out, "  {:<{}}", cell_code((*in.outcomes)[indices[g + p]]), cell_width);
      }
      fmt::print(out, "\n");
    }
  }
  fmt::print(out,
             "conv@t: converged, settling time t; roll+conv@t: converged after a full roll; bounded: bounded "
             "without converging; tumbling; div@t: diverged at t; stall@t: integrator stalled at t; ^: the roll "
             "angle left (-pi/2, pi/2)\n");
  for (std::size_t i = 0; i < in.region_jobs->size(); ++i) {
    const RegionJob& job = (*in.region_jobs)[i];
    const RegionResult& result = (*in.region_results)[i];
    fmt::print(out, "region {}  {}  {}: {} of {} starts converged ({:.1f} %), {} tumbling, {} left (-pi/2, pi/2)\n",
               job.region->name, job.law->name, job.point.label(), result.count(lawsim::RunClass::kConverged),
               result.cells.size(), 100.0 * result.converged_fraction(), result.count(lawsim::RunClass::kTumbling),
               result.count_left_band());
  }
}

}  // namespace lawrun

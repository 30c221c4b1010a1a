// lawrun: runs a scenario file's simulations of the generated laws (the thesis' figures of
// chapter 4, on the design models and on the true aircraft, over a parameter sweep, with the
// perturbations the file asks for) and its region-of-attraction grids, and writes, under --out:
// every trajectory as CSV with a JSON summary (runs/), each grid's verdicts as CSV (regions/),
// all summaries in summary.json, gnuplot scripts and PNG figures (plots/) and report.md; a
// compact verdict table goes to stdout.
//
// The laws come from the registry.hpp that lawgen generates, linked in: no subprocess but
// gnuplot, run with execvp (no shell) on scripts whose every value is quoted for gnuplot. Every
// input (the scenario file, the derivation report it quotes, the plot templates, --out) is checked
// against limits.hpp before anything is written; bad input is one line on stderr and exit status
// 2. The output folder is written whole into a staging folder and switched in at the end
// (output_folder.hpp). If gnuplot is missing or fails, everything else is still written and the
// exit status is 1. Progress goes to stderr (running/progress.hpp) unless --quiet.
//
// `--shard K/N` runs a slice of the simulations into a shard output, and `lawrun merge OUT
// SHARD...` joins the N of them into what the unsharded run writes (shards/shard.hpp).

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "jit/loader.hpp"
#include "lawrun/scenario/limits.hpp"
#include "lawrun/output/output_folder.hpp"
#include "lawrun/plots/plots.hpp"
#include "lawrun/report/report.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "lawrun/shards/shard.hpp"
#include "output/resource_path.hpp"
#include "registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace gen = lawgen_generated;

struct Options {
  std::string scenarios;
  std::string out;
  std::string derivation;  // empty: none given and none found next to lawrun
  bool derivation_given = false;  // --derivation given: quoted even for the laws of a `spec`
  std::string templates;  // empty: none given and none found next to lawrun
  std::string gnuplot = "gnuplot";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool no_plots = false;
  bool quiet = false;
  std::string shard;                 // "K/N", or empty: the whole file
  std::vector<std::string> shards;   // merge: the shard output folders
  lawsim::ResourceSearch templates_search;   // where the default --templates was looked for
  lawsim::ResourceSearch derivation_search;  // and the default --derivation
  std::string cache_dir;  // for a scenario file's `spec`: the JIT loader's --cache-dir and --lawgen
  std::string lawgen;     // (empty: its defaults)
  lawgen_jit::JitResources jit;
};

constexpr const char* kTemplate = "figures.gp.mustache";
constexpr const char* kRegionTemplate = "region.gp.mustache";

// Exit statuses (stated in --help).
constexpr int kExitPlotsFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitFailed = 4;  // the same convention as lawgen and lawsim
constexpr int kMaxJobs = 256;

// An error message as one line of plain text: it may quote the input (a name, a key), whose line
// breaks or terminal escapes must not reach the terminal as such.
std::string one_line(const std::string& message) {
  constexpr std::size_t kMaxLength = 2000;
  std::string text;
  for (const char ch : message.substr(0, kMaxLength)) {
    const auto byte = static_cast<unsigned char>(ch);
    text += byte < 0x20 || byte == 0x7f ? fmt::format("\\x{:02x}", byte) : std::string(1, ch);
  }
  return message.size() > kMaxLength ? text + " [...]" : text;
}

void print_error(const std::string& message) { fmt::print(stderr, "lawrun: error: {}\n", one_line(message)); }

lawrun::Registry compiled_registry() {
  return {{gen::kPlants.begin(), gen::kPlants.end()},
          {gen::kLaws.begin(), gen::kLaws.end()},
          {gen::kDesignMaps.begin(), gen::kDesignMaps.end()}};
}

std::vector<std::string> law_names(const lawrun::Registry& registry) {
  std::vector<std::string> names;
  for (const auto* law : registry.laws) names.emplace_back(law->name);
  return names;
}

// The loader of a scenario file's `spec` (jit/loader.hpp, as lawsim --spec).
lawrun::SpecLoader spec_loader(const Options& opt) {
  return [&opt](const std::string& path) {
    lawgen_jit::LoadedRegistry loaded;
    try {
      loaded = lawgen_jit::load_spec({path, opt.cache_dir, opt.lawgen, opt.jit});
    } catch (const lawgen_jit::JitError& e) {
      // The loader speaks of lawsim's --spec; here the key `spec` is named before its message.
      constexpr std::string_view kSpecPrefix = "--spec: ";
      const std::string message = e.what();
      throw lawrun::InputError(message.rfind(kSpecPrefix, 0) == 0 ? message.substr(kSpecPrefix.size()) : message);
    }
    return lawrun::LoadedSpec{{loaded.plants, loaded.laws, loaded.design_maps},
                              loaded.derivation_report().string(),
                              fmt::format("lawrun: note: {}", loaded.describe(path))};
  };
}

// Everything a job needs, checked before anything is written: the scenario file, the derivation
// report it quotes (read only when it names designs), the plot templates, the plan.
struct Job {
  lawrun::ShardSource source;  // what the file and the derivation report were read from
  lawrun::ScenarioFile file;
  std::optional<lawrun::DerivationSummary> derivation;
  std::string plot_template;
  std::string region_template;
  std::vector<lawrun::PlannedRun> runs;
  std::vector<lawrun::RegionJob> region_jobs;
};

// Parses `source` against the built-in registry (and the laws of its `spec`), whose derivation
// text is read here when the file names designs and the source has none: from --derivation, or
// for a file with a `spec` and no --derivation the report lawgen wrote for the spec. Reads the
// templates when `plots`, and plans the runs.
Job make_job(lawrun::ShardSource source, const Options& opt, bool plots) {
  Job job;
  job.file = lawrun::parse_scenario_text(source.scenario_text, source.scenario_path, compiled_registry(),
                                         spec_loader(opt));
  const lawrun::Registry& registry = job.file.registry;
  source.laws = law_names(registry);
  if (job.file.names_designs()) {
    if (!source.derivation_text) {
      const bool from_spec = job.file.spec_laws && !opt.derivation_given;
      const std::string path = from_spec ? job.file.spec_laws->derivation_report : opt.derivation;
      if (path.empty())
        throw lawrun::InputError(fmt::format("--derivation: none given, and the default derivation report is {}",
                                             opt.derivation_search.describe()));
      source.derivation_path = path;
      source.derivation_text = lawrun::read_input_file(path, "the derivation report");
    }
    job.derivation = lawrun::DerivationSummary::parse(*source.derivation_text, *source.derivation_path);
  } else {
    // Only a file that names designs quotes the derivation report; any other needs none.
    source.derivation_path.reset();
    source.derivation_text.reset();
  }
  for (const auto& scenario : job.file.scenarios) {
    if (scenario.design && job.derivation->find(*scenario.design) == nullptr) {
      throw lawrun::InputError(fmt::format("{}: scenario '{}' belongs to design §{}, whose summary {} "
                                           "does not have",
                                           source.scenario_path, scenario.name, *scenario.design,
                                           *source.derivation_path));
    }
  }
  if (plots && opt.templates.empty())
    throw lawrun::InputError(fmt::format("--templates: none given, and the default plot templates folder is {}",
                                         opt.templates_search.describe()));
  const auto read_template = [&](const char* name, const char* what) {
    return lawrun::read_input_file((fs::path(opt.templates) / name).string(), what);
  };
  if (plots) job.plot_template = read_template(kTemplate, "the plot template");
  if (plots && !job.file.regions.empty()) job.region_template = read_template(kRegionTemplate, "the region plot template");
  job.runs = lawrun::plan_runs(job.file, registry);
  job.region_jobs = lawrun::plan_regions(job.file, registry);
  for (const auto& scenario : job.file.scenarios) {
    for (const auto& name : scenario.absent_laws) {
      fmt::print(stderr, "lawrun: note: scenario '{}': optional law '{}' is not in the registry; skipped\n",
                 scenario.name, one_line(name));
    }
  }
  for (const auto& region : job.file.regions) {
    for (const auto& name : region.absent_laws) {
      fmt::print(stderr, "lawrun: note: region '{}': optional law '{}' is not in the registry; skipped\n",
                 region.name, one_line(name));
    }
  }
  if (job.file.spec_laws) fmt::print(stderr, "{}\n", one_line(job.file.spec_laws->note));
  job.source = std::move(source);
  return job;
}

// The scenario file as read; make_job() adds the names of the laws it is resolved against.
lawrun::ShardSource source_of(const Options& opt) {
  return {LAWGEN_VERSION, {}, opt.scenarios, lawrun::read_input_file(opt.scenarios, "the scenario file"),
          std::nullopt, std::nullopt};
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Writes the output of a whole job into `folder`'s staging folder, whose runs/ already hold every
// trajectory, and switches it in: the region CSVs, the JSON summaries, the plot scripts, the
// report, then the plots by gnuplot. Prints the verdict table. Returns the exit status.
int write_output(const Options& opt, const Job& job, const lawrun::Registry& registry, lawrun::OutputFolder& folder,
                 const std::vector<lawrun::RunOutcome>& outcomes,
                 const std::vector<lawrun::RegionResult>& region_results) {
  const std::string dir = folder.staging().string();
  fs::create_directories(folder.staging() / "plots");
  for (std::size_t i = 0; i < job.region_jobs.size(); ++i) {
    lawrun::write_region_csv(job.region_jobs[i], region_results[i], job.file, dir);
  }
  const std::vector<lawrun::PlotImage> no_images;
  lawrun::ReportInput in{&job.file,     &registry,         job.derivation ? &*job.derivation : nullptr,
                         &job.runs,     &outcomes,         nullptr,
                         &job.region_jobs, &region_results, &no_images};

  const auto scripts = opt.no_plots ? std::vector<lawrun::PlotScript>() : lawrun::build_plot_scripts(in, job.plot_template, dir);
  const auto pictures =
      opt.no_plots ? std::vector<lawrun::RegionPicture>() : lawrun::build_region_pictures(in, job.region_template);
  std::vector<lawrun::PlotSet> sets;
  std::vector<std::string> script_paths;
  for (const auto& script : scripts) {
    lawrun::write_text_file((folder.staging() / script.path).string(), script.text);
    sets.push_back(script.set);
    script_paths.push_back(script.path);
  }
  std::vector<lawrun::PlotImage> region_images;
  for (const auto& picture : pictures) {
    lawrun::write_text_file((folder.staging() / picture.script_path).string(), picture.script);
    region_images.push_back(picture.image);
    script_paths.push_back(picture.script_path);
  }
  in.plots = &sets;
  in.region_images = &region_images;
  lawrun::write_json_files(in, dir);
  lawrun::write_text_file((folder.staging() / "report.md").string(), lawrun::report_markdown(in));

  int status = 0;
  try {
    for (const auto& path : script_paths) lawrun::run_gnuplot(opt.gnuplot, path, dir);
  } catch (const lawrun::PlotError& e) {
    print_error(fmt::format("{}; the trajectories, summaries and report.md are written, the plots are not", e.what()));
    status = kExitPlotsFailed;
  }
  folder.commit();
  lawrun::print_table(in, stdout);
  return status;
}

// The whole file, or with --shard its slice into a shard output.
int run(const Options& opt) {
  const fs::path out = lawrun::OutputFolder::check(opt.out);
  const std::optional<lawrun::ShardSpec> shard =
      opt.shard.empty() ? std::nullopt : std::optional<lawrun::ShardSpec>(lawrun::parse_shard_spec(opt.shard));
  // A shard draws no plots: the merge does.
  const Job job = make_job(source_of(opt), opt, !opt.no_plots && !shard);
  const lawrun::Registry& registry = job.file.registry;
  const std::size_t total_starts = lawrun::region_start_count(job.region_jobs);

  // Everything is checked; from here on output is written, into the staging folder.
  const auto start = std::chrono::steady_clock::now();
  lawrun::OutputFolder folder(out);
  const std::string dir = folder.staging().string();
  if (!shard) {
    lawrun::Progress progress(job.runs.size() + total_starts, "runs",
                              lawrun::Progress::style_for(opt.quiet, stderr), stderr);
    const auto outcomes = lawrun::execute_all(job.runs, dir, opt.jobs, &progress);
    std::vector<lawrun::RegionResult> region_results;
    for (const auto& region_job : job.region_jobs) region_results.push_back(lawrun::run_region(region_job, opt.jobs, &progress));
    progress.finish();
    const int status = write_output(opt, job, registry, folder, outcomes, region_results);
    fmt::print("{} runs and {} region-grid runs in {:.1f} s on {} threads; report: {}\n", job.runs.size(), total_starts,
               seconds_since(start), opt.jobs, (fs::path(opt.out) / "report.md").string());
    return status;
  }

  lawrun::ShardData data{"", job.source, *shard, job.runs.size(), total_starts, {}, {}};
  std::vector<std::size_t> my_runs;
  for (std::size_t i = 0; i < job.runs.size(); ++i) {
    if (shard->holds(i)) my_runs.push_back(i);
  }
  // The region starts of this shard, as (job, start) pairs.
  std::vector<std::pair<std::size_t, std::size_t>> my_starts;
  for (std::size_t j = 0, global = job.runs.size(); j < job.region_jobs.size(); ++j) {
    for (std::size_t s = 0; s < job.region_jobs[j].starts.size(); ++s, ++global) {
      if (shard->holds(global)) my_starts.emplace_back(j, s);
    }
  }
  lawrun::Progress progress(my_runs.size() + my_starts.size(), "runs",
                            lawrun::Progress::style_for(opt.quiet, stderr), stderr);
  const auto outcomes = lawrun::execute_selected(job.runs, my_runs, dir, opt.jobs, &progress);
  for (std::size_t k = 0; k < my_runs.size(); ++k) data.runs.push_back({my_runs[k], job.runs[my_runs[k]].stem, outcomes[k]});
  std::vector<lawrun::RegionCell> cells(my_starts.size());
  lawrun::parallel_for(my_starts.size(), opt.jobs, [&](std::size_t k) {
    cells[k] = lawrun::run_region_start(job.region_jobs[my_starts[k].first], my_starts[k].second);
    progress.advance();
  });
  progress.finish();
  std::vector<std::size_t> offsets;  // of each region job's starts among all
  for (std::size_t j = 0, offset = 0; j < job.region_jobs.size(); offset += job.region_jobs[j++].starts.size()) {
    offsets.push_back(offset);
  }
  for (std::size_t k = 0; k < my_starts.size(); ++k) {
    data.cells.push_back({offsets[my_starts[k].first] + my_starts[k].second, cells[k]});
  }
  lawrun::write_shard_file(data, dir);
  folder.commit();
  fmt::print("shard {}: {} of {} runs and {} of {} region-grid runs in {:.1f} s on {} threads; shard output: {} "
             "(join the shards with lawrun merge)\n",
             shard->text(), my_runs.size(), job.runs.size(), my_starts.size(), total_starts, seconds_since(start),
             opt.jobs, opt.out);
  return 0;
}

// lawrun merge OUT SHARD...: the shards' results into the output one unsharded run writes.
int merge(const Options& opt) {
  const fs::path out = lawrun::OutputFolder::check(opt.out);
  std::vector<lawrun::ShardData> shards;
  for (const auto& folder : opt.shards) {
    // OUT replaces its folder whole: it must not be a shard it reads.
    std::error_code error;
    if (fs::exists(out) && fs::equivalent(out, folder, error)) {
      throw lawrun::InputError(fmt::format("merge: the output folder {} is also a shard given ({})", opt.out, folder));
    }
    shards.push_back(lawrun::read_shard_file(folder));
  }
  // The first shard's file gives the laws (its `spec` loaded again) that every shard must have run.
  const Job job = make_job(shards.front().source, opt, !opt.no_plots);
  const lawrun::Registry& registry = job.file.registry;
  lawrun::check_shard_set(shards, LAWGEN_VERSION, job.source.laws);
  const lawrun::MergedResults merged = lawrun::merge_results(shards, job.runs, job.region_jobs);

  const auto start = std::chrono::steady_clock::now();
  lawrun::OutputFolder folder(out);
  for (std::size_t i = 0; i < job.runs.size(); ++i) {
    const fs::path target = folder.staging() / (job.runs[i].stem + ".csv");
    fs::create_directories(target.parent_path());
    fs::copy_file(merged.csv_files[i], target);
  }
  const int status = write_output(opt, job, registry, folder, merged.outcomes, merged.regions);
  fmt::print("{} shards merged: {} runs and {} region-grid runs in {:.1f} s; report: {}\n", shards.size(),
             job.runs.size(), lawrun::region_start_count(job.region_jobs), seconds_since(start),
             (fs::path(opt.out) / "report.md").string());
  return status;
}

// The exit statuses, what lawrun reads and writes, and the limits of limits.hpp.
std::string help_footer() {
  namespace lim = lawrun::limits;
  return fmt::format(R"(
Exit status (the same convention for lawgen, lawsim and lawrun):
  0  every run and every plot was written
  {}  gnuplot is missing or failed: everything but the plots was written
  {}  bad input (command line, scenario file, derivation report, templates, --out): one error line,
     "file:line:column: key 'k': problem" where that applies, and nothing written
  {}  writing the output failed (disk full, permissions): the previous output is left as it was
A run's verdict (converged, converged after a full roll, bounded without converging, tumbling,
diverged, integrator stalled) is a result, not an error.

Reads: the scenario file, --derivation (only when a scenario names a thesis `design`) and the
templates in --templates, nothing else but a `spec` (below); each must be a regular file of at
most {} bytes. A scenario file names no other file than its `spec`, which is relative to the
scenario file's folder, so lawrun runs from any folder: the defaults of --templates and
--derivation (the report of the laws lawrun was built with) are found relative to the lawrun
executable, in <bin>/../share/lawgen/templates/plots and <bin>/../share/lawgen/report/derivation.json
(installed), else in the source tree the build tree was made from.
Laws from a spec: a scenario file's top-level `spec = "plant.toml"` adds that lawgen spec's plants
and laws to the ones lawrun was built with, as `lawsim --spec` does: lawrun runs lawgen on it,
compiles the generated laws into a shared object with the C++ compiler ($CXX, else the one lawrun
was built with, else c++ from $PATH), caches it in --cache-dir (default $XDG_CACHE_HOME/lawgen,
else ~/.cache/lawgen; a folder or entry not yours or writable by others is refused) and loads it.
A spec's plant replaces a built-in plant of the same name, with the built-in laws on it. Without
--derivation, the designs of such a file are quoted from the derivation report lawgen wrote for
the spec. A missing or bad spec, or no compiler, is bad input. `lawrun merge` loads it again.
Shards: `lawrun FILE --shard K/N --out DIR` runs the simulations i (scenario runs first, then
region starts) with i mod N = K - 1 and writes their trajectories and results to DIR (no report);
`lawrun merge OUT DIR...` checks that the N shard outputs are one split of one scenario file by
this lawrun and writes to OUT the same files as one unsharded run, byte for byte.
Writes: the --out folder only, and whole: the output goes to a hidden staging folder beside it,
switched in at the end with one rename, so an interrupted run leaves the previous output. An
existing --out folder is replaced only if it is empty or lawrun wrote it (it holds {}).

Limits of a scenario file: numbers finite and at most {:g} in magnitude; names of letters,
digits, '_' and '-', at most {} characters; at most {} sweep points; max_steps at most {} per run;
sampled rates at most {:g} Hz; at most {:g} output rows per run and {:g} in all; region grids of
at most {} points per law and sweep point and {} values of the third state; at most {}
simulations in all.)",
                     kExitPlotsFailed, kExitBadInput, kExitFailed, lim::kMaxInputBytes, lawrun::OutputFolder::kMarker,
                     lim::kMaxMagnitude, lim::kMaxNameLength, lim::kMaxSweepPoints, lim::kMaxStepsPerRun,
                     lim::kMaxSampleRate, lim::kMaxRowsPerRun, lim::kMaxRowsTotal, lim::kMaxGridSize, lim::kMaxSlices,
                     lim::kMaxRuns);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  opt.templates_search = lawsim::find_resource(lawsim::executable_path(argv[0]), "templates/plots",
                                               LAWGEN_TEMPLATES_FROM_BUILD "/plots", kTemplate);
  opt.templates = opt.templates_search.found.string();
  // The derivation report of the laws compiled in: generated/ beside the registry, installed
  // into share/lawgen/report.
  opt.derivation_search = lawsim::find_resource(lawsim::executable_path(argv[0]), "report/derivation.json",
                                                LAWGEN_GENERATED_FROM_BUILD "/report/derivation.json", "");
  opt.derivation = opt.derivation_search.found.string();
  opt.jit = lawgen_jit::find_jit_resources(lawsim::executable_path(argv[0]), LAWGEN_JIT_LAWGEN_FROM_BUILD,
                                           LAWGEN_JIT_SOURCE_FROM_BUILD);
  // `lawrun merge ...` is the merge's command line; anything else is a run's (a scenario file
  // called "merge" is ./merge).
  const bool merging = argc > 1 && std::string(argv[1]) == "merge";
  CLI::App app(merging ? "Joins the shard outputs of `lawrun --shard K/N` into the trajectories, summaries, plots "
                         "and report one unsharded run writes."
                       : "Runs the scenarios of a scenario file on the generated laws and writes trajectories, "
                         "summaries, plots and a report.",
               merging ? "lawrun merge" : "lawrun");
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.footer(help_footer());
  CLI::Option* derivation = nullptr;
  if (merging) {
    app.add_option("out", opt.out, "Output folder (created, or replaced whole)")->required()->type_name("OUT");
    app.add_option("shards", opt.shards, "The shard output folders, every K of one K/N once")
        ->required()
        ->type_name("SHARD...");
  } else {
    app.add_option("scenarios", opt.scenarios, "The scenario file (TOML)")->required()->type_name("FILE");
    app.add_option("--out", opt.out, "Output folder (created, or replaced whole); with --shard, the shard output")
        ->required()
        ->type_name("DIR");
    derivation = app.add_option("--derivation", opt.derivation,
                                "lawgen's derivation report as data (derivation.json), quoted per design; read only "
                                "when a scenario names a design (default with a `spec`: the spec's)")
        ->type_name("FILE")
        ->default_str(opt.derivation_search.describe());
    app.add_option("--shard", opt.shard,
                   "Run only shard K of N (the simulations i with i mod N = K - 1) into a shard output, for "
                   "lawrun merge")
        ->type_name("K/N");
    app.add_option("--jobs", opt.jobs, "Runs in parallel")
        ->type_name("N")
        ->check(CLI::Range(1, kMaxJobs))
        ->capture_default_str();
  }
  app.add_option("--templates", opt.templates, "Folder of the gnuplot templates")
      ->type_name("DIR")
      ->default_str(opt.templates_search.describe());
  app.add_option("--cache-dir", opt.cache_dir, "Where a scenario file's `spec` is cached compiled (see Laws from a spec)")
      ->type_name("DIR");
  app.add_option("--lawgen", opt.lawgen, "The lawgen a scenario file's `spec` is generated with (default: the one beside lawrun)")
      ->type_name("FILE");
  app.add_option("--gnuplot", opt.gnuplot, "The gnuplot executable")->type_name("PATH")->capture_default_str();
  app.add_flag("--no-plots", opt.no_plots, "Write no plots (and do not need gnuplot)");
  app.add_flag("--quiet", opt.quiet, "No progress on stderr (errors and notes only)");
  try {
    app.parse(merging ? argc - 1 : argc, merging ? argv + 1 : argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(fmt::format("{} (see {} --help)", e.what(), app.get_name()));
    return kExitBadInput;
  }
  opt.derivation_given = derivation != nullptr && derivation->count() > 0;
  try {
    return merging ? merge(opt) : run(opt);
  } catch (const lawrun::InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitFailed;
  }
}

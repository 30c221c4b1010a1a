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
// exit status is 1.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lawrun/scenario/limits.hpp"
#include "lawrun/output/output_folder.hpp"
#include "lawrun/plots/plots.hpp"
#include "lawrun/report/report.hpp"
#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "output/resource_path.hpp"
#include "registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace gen = lawgen_generated;

struct Options {
  std::string scenarios;
  std::string out;
  std::string derivation;  // empty: none given and none found next to lawrun
  std::string templates;  // empty: none given and none found next to lawrun
  std::string gnuplot = "gnuplot";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool no_plots = false;
  lawsim::ResourceSearch templates_search;   // where the default --templates was looked for
  lawsim::ResourceSearch derivation_search;  // and the default --derivation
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

int run(const Options& opt) {
  const fs::path out = lawrun::OutputFolder::check(opt.out);
  const lawrun::Registry registry{{gen::kPlants.begin(), gen::kPlants.end()},
                                  {gen::kLaws.begin(), gen::kLaws.end()},
                                  {gen::kDesignMaps.begin(), gen::kDesignMaps.end()}};
  const lawrun::ScenarioFile file = lawrun::parse_scenario_file(opt.scenarios, registry);
  if (opt.derivation.empty())
    throw lawrun::InputError(fmt::format("--derivation: none given, and the default derivation report is {}",
                                         opt.derivation_search.describe()));
  const auto derivation = lawrun::DerivationSummary::read(opt.derivation);
  for (const auto& scenario : file.scenarios) {
    if (derivation.find(scenario.design) == nullptr) {
      throw lawrun::InputError(fmt::format("{}: scenario '{}' belongs to design §{}, whose summary {} "
                                           "does not have",
                                           opt.scenarios, scenario.name, scenario.design, opt.derivation));
    }
  }
  if (!opt.no_plots && opt.templates.empty())
    throw lawrun::InputError(fmt::format("--templates: none given, and the default plot templates folder is {}",
                                         opt.templates_search.describe()));
  const auto read_template = [&](const char* name, const char* what) {
    return lawrun::read_input_file((fs::path(opt.templates) / name).string(), what);
  };
  const std::string plot_template = opt.no_plots ? std::string() : read_template(kTemplate, "the plot template");
  const std::string region_template = opt.no_plots || file.regions.empty()
                                          ? std::string()
                                          : read_template(kRegionTemplate, "the region plot template");
  const auto runs = lawrun::plan_runs(file, registry);
  const auto region_jobs = lawrun::plan_regions(file, registry);
  for (const auto& scenario : file.scenarios) {
    for (const auto& name : scenario.absent_laws) {
      fmt::print(stderr, "lawrun: note: scenario '{}': optional law '{}' is not in the registry; skipped\n",
                 scenario.name, one_line(name));
    }
  }
  for (const auto& region : file.regions) {
    for (const auto& name : region.absent_laws) {
      fmt::print(stderr, "lawrun: note: region '{}': optional law '{}' is not in the registry; skipped\n",
                 region.name, one_line(name));
    }
  }

  // Everything is checked; from here on output is written, into the staging folder.
  const auto start = std::chrono::steady_clock::now();
  lawrun::OutputFolder folder(out);
  const std::string dir = folder.staging().string();
  fs::create_directories(folder.staging() / "plots");
  const auto outcomes = lawrun::execute_all(runs, dir, opt.jobs);
  std::vector<lawrun::RegionResult> region_results;
  std::size_t region_runs = 0;
  for (const auto& job : region_jobs) {
    region_results.push_back(lawrun::run_region(job, opt.jobs));
    lawrun::write_region_csv(job, region_results.back(), file, dir);
    region_runs += job.starts.size();
  }
  const std::vector<lawrun::PlotImage> no_images;
  lawrun::ReportInput in{&file, &registry, &derivation, &runs, &outcomes, nullptr, &region_jobs, &region_results,
                         &no_images};

  const auto scripts = opt.no_plots ? std::vector<lawrun::PlotScript>() : lawrun::build_plot_scripts(in, plot_template);
  const auto pictures =
      opt.no_plots ? std::vector<lawrun::RegionPicture>() : lawrun::build_region_pictures(in, region_template);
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
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{} runs and {} region-grid runs in {:.1f} s on {} threads; report: {}\n", runs.size(), region_runs,
             seconds, opt.jobs, (fs::path(opt.out) / "report.md").string());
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

Reads: the scenario file, --derivation and the templates in --templates, nothing else; each must
be a regular file of at most {} bytes. A scenario file names no other file, so lawrun runs from
any folder: the defaults of --templates and --derivation (the report of the laws lawrun was
built with) are found relative to the lawrun executable, in <bin>/../share/lawgen/templates/plots
and <bin>/../share/lawgen/report/derivation.json (installed), else in the source tree the build
tree was made from.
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
  CLI::App app("Runs the scenarios of a scenario file on the generated laws and writes trajectories, summaries, "
               "plots and a report.",
               "lawrun");
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.footer(help_footer());
  app.add_option("scenarios", opt.scenarios, "The scenario file (TOML)")->required()->type_name("FILE");
  app.add_option("--out", opt.out, "Output folder (created, or replaced whole)")->required()->type_name("DIR");
  app.add_option("--derivation", opt.derivation, "lawgen's derivation report as data (derivation.json), quoted per design")
      ->type_name("FILE")
      ->default_str(opt.derivation_search.describe());
  app.add_option("--templates", opt.templates, "Folder of the gnuplot templates")
      ->type_name("DIR")
      ->default_str(opt.templates_search.describe());
  app.add_option("--gnuplot", opt.gnuplot, "The gnuplot executable")->type_name("PATH")->capture_default_str();
  app.add_option("--jobs", opt.jobs, "Runs in parallel")
      ->type_name("N")
      ->check(CLI::Range(1, kMaxJobs))
      ->capture_default_str();
  app.add_flag("--no-plots", opt.no_plots, "Write no plots (and do not need gnuplot)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(fmt::format("{} (see lawrun --help)", e.what()));
    return kExitBadInput;
  }
  try {
    return run(opt);
  } catch (const lawrun::InputError& e) {
    print_error(e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    print_error(e.what());
    return kExitFailed;
  }
}

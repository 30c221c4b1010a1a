// lawrun: runs a scenario file's simulations of the generated laws (the thesis' figures of
// chapter 4, on the design models and on the true aircraft, over a parameter sweep, with the
// perturbations the file asks for) and its region-of-attraction grids, and writes, under --out:
// every trajectory as CSV with a JSON summary (runs/), each grid's verdicts as CSV (regions/),
// all summaries in summary.json, gnuplot scripts and PNG figures (plots/) and report.md; a
// compact verdict table goes to stdout.
//
// The laws come from the registry.hpp that lawgen generates, linked in: no subprocess but
// gnuplot. Every input (the scenario file, the derivation report it quotes, the plot template)
// is checked before anything is written; bad input is one line on stderr and exit status 2.
// If gnuplot is missing or fails, everything else is still written and the exit status is 1.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "lawrun/plots.hpp"
#include "lawrun/report.hpp"
#include "lawrun/runner.hpp"
#include "lawrun/scenario.hpp"
#include "registry.hpp"

namespace {

namespace fs = std::filesystem;
namespace gen = lawgen_generated;

struct Options {
  std::string scenarios;
  std::string out;
  std::string derivation = "generated/report/derivation.md";
  std::string templates = LAWRUN_DEFAULT_TEMPLATES;
  std::string gnuplot = "gnuplot";
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool no_plots = false;
};

constexpr const char* kTemplate = "figures.gp.mustache";
constexpr const char* kRegionTemplate = "region.gp.mustache";

int run(const Options& opt) {
  const lawrun::Registry registry{{gen::kPlants.begin(), gen::kPlants.end()},
                                  {gen::kLaws.begin(), gen::kLaws.end()},
                                  {gen::kDesignMaps.begin(), gen::kDesignMaps.end()}};
  const lawrun::ScenarioFile file = lawrun::parse_scenario_file(opt.scenarios, registry);
  const auto derivation = lawrun::DerivationSummary::read(opt.derivation);
  for (const auto& scenario : file.scenarios) {
    if (derivation.find(scenario.design) == nullptr) {
      throw lawrun::InputError(fmt::format("{}: scenario '{}' belongs to design §{}, which the \"## Summary\" of {} "
                                           "does not list",
                                           opt.scenarios, scenario.name, scenario.design, opt.derivation));
    }
  }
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
                 scenario.name, name);
    }
  }
  for (const auto& region : file.regions) {
    for (const auto& name : region.absent_laws) {
      fmt::print(stderr, "lawrun: note: region '{}': optional law '{}' is not in the registry; skipped\n",
                 region.name, name);
    }
  }

  // Everything is checked; from here on output is written.
  const auto start = std::chrono::steady_clock::now();
  fs::create_directories(fs::path(opt.out) / "plots");
  const auto outcomes = lawrun::execute_all(runs, opt.out, opt.jobs);
  std::vector<lawrun::RegionResult> region_results;
  std::size_t region_runs = 0;
  for (const auto& job : region_jobs) {
    region_results.push_back(lawrun::run_region(job, opt.jobs));
    lawrun::write_region_csv(job, region_results.back(), file, opt.out);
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
    lawrun::write_text_file((fs::path(opt.out) / script.path).string(), script.text);
    sets.push_back(script.set);
    script_paths.push_back(script.path);
  }
  std::vector<lawrun::PlotImage> region_images;
  for (const auto& picture : pictures) {
    lawrun::write_text_file((fs::path(opt.out) / picture.script_path).string(), picture.script);
    region_images.push_back(picture.image);
    script_paths.push_back(picture.script_path);
  }
  in.plots = &sets;
  in.region_images = &region_images;
  lawrun::write_json_files(in, opt.out);
  lawrun::write_text_file((fs::path(opt.out) / "report.md").string(), lawrun::report_markdown(in));
  lawrun::print_table(in, stdout);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{} runs and {} region-grid runs in {:.1f} s on {} threads; report: {}\n", runs.size(), region_runs,
             seconds, opt.jobs, (fs::path(opt.out) / "report.md").string());
  std::fflush(stdout);

  try {
    for (const auto& path : script_paths) lawrun::run_gnuplot(opt.gnuplot, path, opt.out);
  } catch (const lawrun::PlotError& e) {
    fmt::print(stderr, "lawrun: error: {}; the trajectories, summaries and report.md are written, the plots are not\n",
               e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  CLI::App app("Runs the scenarios of a scenario file on the generated laws and writes trajectories, summaries, "
               "plots and a report.",
               "lawrun");
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.add_option("scenarios", opt.scenarios, "The scenario file (TOML)")->required()->type_name("FILE");
  app.add_option("--out", opt.out, "Output folder (created)")->required()->type_name("DIR");
  app.add_option("--derivation", opt.derivation, "lawgen's derivation report, quoted per design")
      ->type_name("FILE")
      ->capture_default_str();
  app.add_option("--templates", opt.templates, "Folder of the gnuplot template")->type_name("DIR")->capture_default_str();
  app.add_option("--gnuplot", opt.gnuplot, "The gnuplot executable")->type_name("PATH")->capture_default_str();
  app.add_option("--jobs", opt.jobs, "Runs in parallel")->type_name("N")->check(CLI::PositiveNumber)->capture_default_str();
  app.add_flag("--no-plots", opt.no_plots, "Write no plots (and do not need gnuplot)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "lawrun: error: {}\n", e.what());
    return 2;
  }
  try {
    return run(opt);
  } catch (const lawrun::InputError& e) {
    fmt::print(stderr, "lawrun: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "lawrun: error: {}\n", e.what());
    return 1;
  }
}

#include "lawrun/running/region.hpp"

#include <algorithm>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "lawrun/report/report.hpp"

namespace lawrun {

std::size_t RegionResult::count(lawsim::RunClass verdict) const {
  return static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [&](const RegionCell& c) { return c.verdict == verdict; }));
}

std::size_t RegionResult::count_left_band() const {
  return static_cast<std::size_t>(
      std::count_if(cells.begin(), cells.end(), [](const RegionCell& c) { return c.roll_left_band; }));
}

double RegionResult::converged_fraction() const {
  return cells.empty() ? 0.0 : static_cast<double>(count(lawsim::RunClass::kConverged)) / static_cast<double>(cells.size());
}

std::vector<RegionJob> plan_regions(const ScenarioFile& file, const Registry& registry) {
  std::vector<RegionJob> jobs;
  for (const auto& region : file.regions) {
    const auto a = region.axes[0].values();
    const auto b = region.axes[1].values();
    const auto c = region.axes[2].values();
    for (const auto& point : region.points) {
      for (const auto* law : region.laws) {
        RegionJob job{&region, law, point, {}, {}, fmt::format("regions/{}/{}/{}", region.name, point.label(), law->name)};
        RunStart start{fmt::format("region '{}'", region.name), region.ic_plant, region.ic};
        for (const double va : a) {
          for (const double vb : b) {
            for (const double vc : c) {
              job.starts.push_back({va, vb, vc});
              for (std::size_t k = 0; k < 3; ++k) {
                start.ic[static_cast<std::size_t>(region.axes[k].index)] = job.starts.back()[k];
              }
              RunRequest r = make_base_request(file, start, *law, point, region.method, region.duration, std::nullopt,
                                               registry);
              // The verdict needs no rows; without them a run costs only its steps.
              r.sim.output_dt = 0.0;
              job.requests.push_back(std::move(r));
            }
          }
        }
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

RegionCell run_region_start(const RegionJob& job, std::size_t start) {
  const RunOutcome o = execute(job.requests[start], nullptr);
  const lawsim::RunClass verdict = o.verdict.run_class;
  const bool at_rest = verdict == lawsim::RunClass::kConverged || verdict == lawsim::RunClass::kConvergedAfterRoll;
  return {verdict, at_rest ? o.verdict.time : std::nullopt, o.max_abs_roll, o.roll_left_band};
}

RegionResult run_region(const RegionJob& job, int jobs, Progress* progress) {
  RegionResult result;
  result.cells.resize(job.requests.size());
  parallel_for(job.requests.size(), jobs, [&](std::size_t i) {
    result.cells[i] = run_region_start(job, i);
    if (progress != nullptr) progress->advance();
  });
  return result;
}

std::vector<std::string> region_columns(const RegionJob& job, const ScenarioFile& file) {
  std::vector<std::string> columns;
  for (const auto& axis : job.region->axes) columns.push_back(axis.state + "0");
  const gen::PlantInfo& plant = *job.law->plant;
  columns.insert(columns.end(), {"verdict", "settling_time",
                                 fmt::format("max_abs_{}", plant.state_names[file.roles(plant).roll[0]])});
  return columns;
}

void write_region_csv(const RegionJob& job, const RegionResult& result, const ScenarioFile& file,
                      const std::string& out_dir) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(out_dir) / (job.stem + ".csv");
  fs::create_directories(path.parent_path());
  std::string text;
  auto out = std::back_inserter(text);
  const auto columns = region_columns(job, file);
  for (std::size_t i = 0; i < columns.size(); ++i) fmt::format_to(out, "{}{}", i == 0 ? "" : ",", columns[i]);
  text += '\n';
  for (std::size_t i = 0; i < job.starts.size(); ++i) {
    const RegionCell& cell = result.cells[i];
    const auto& s = job.starts[i];
    fmt::format_to(out, "{},{},{},{},{},{}\n", s[0], s[1], s[2], lawsim::to_string(cell.verdict),
                   cell.settling_time ? fmt::format("{}", *cell.settling_time) : std::string(), cell.max_abs_roll);
  }
  write_text_file(path.string(), text);
}

}  // namespace lawrun

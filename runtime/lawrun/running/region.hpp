// Region-of-attraction estimates ([[region]] of the scenario file): every law of a region is run
// from every point of its grid of initial states, at each of its sweep points, and each run gets
// a short verdict. One CSV file per law and sweep point holds the grid's verdicts, never a
// trajectory (there are thousands of runs).
//
// Each start's verdict is its run's class (simulation/run_class.hpp), the words of every run:
// converged, converged after a full roll, bounded without converging, tumbling, diverged,
// integrator stalled. Beside it, whether the roll angle left (-pi/2, pi/2) at some point, whatever
// came after (the flat designs promise it does not; a start with |theta0| >= pi/2 has at t = 0).
//
// The estimate is what it is: a sample of the region on a grid. A converged grid point says
// nothing of the states between it and its neighbours, and the verdict depends on the run's
// duration (a slow start may be counted as not converged).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lawrun/running/runner.hpp"
#include "lawrun/scenario/scenario.hpp"

namespace lawrun {

// One region's runs of one law at one sweep point.
struct RegionJob {
  const Region* region = nullptr;
  const gen::LawInfo* law = nullptr;
  SweepPoint point;
  std::vector<std::array<double, 3>> starts;  // the grid values, first axis slowest
  std::vector<RunRequest> requests;           // parallel to starts; no output rows
  std::string stem;  // "regions/<region>/<point>/<law>", relative to the output folder
};

struct RegionCell {
  lawsim::RunClass verdict = lawsim::RunClass::kBounded;
  std::optional<double> settling_time;  // when converged, with or without a full roll
  double max_abs_roll = 0.0;
  bool roll_left_band = false;          // the roll angle reached +-pi/2 at some point
};

struct RegionResult {
  std::vector<RegionCell> cells;  // parallel to the job's starts

  std::size_t count(lawsim::RunClass verdict) const;
  std::size_t count_left_band() const;  // starts whose roll angle reached +-pi/2
  double converged_fraction() const;  // 0 for an empty grid
};

// Every region's jobs: region by region, then sweep point, law. Throws InputError when design
// maps disagree at a start (so that nothing has been written yet).
std::vector<RegionJob> plan_regions(const ScenarioFile& file, const Registry& registry);

// The verdict of the job's start `start`.
RegionCell run_region_start(const RegionJob& job, std::size_t start);

// Runs every start of the job, `jobs` at a time, advancing `progress` (if any) by one per start.
RegionResult run_region(const RegionJob& job, int jobs, Progress* progress = nullptr);

// The CSV header: the three grid states with "0" appended (x0, y0, theta0), verdict,
// settling_time (empty unless converged), max_abs_<roll state>.
std::vector<std::string> region_columns(const RegionJob& job, const ScenarioFile& file);

// Writes out_dir/<stem>.csv (the folder is created).
void write_region_csv(const RegionJob& job, const RegionResult& result, const ScenarioFile& file,
                      const std::string& out_dir);

}  // namespace lawrun

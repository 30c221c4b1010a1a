// Turning a scenario file into runs, and running them.
//
// plan_runs() expands every scenario over the sweep, its laws, its methods and its law models,
// resolving each into a RunRequest: the parameter vectors with the swept values set by name (in
// the plant's and the law's vector alike; a vector without that name is left alone), then the
// law's value of a scaled parameter (LawScale) set to the factor times the plant's; and the
// initial state in the coordinates of the law's plant. An initial condition given in another
// plant's coordinates is carried over by the generated design maps (DesignMapInfo):
// plant_state_from_design when it is given on the design model and the law runs on the true
// plant, design_state_from_plant the other way round, each evaluated with the true plant's
// parameters at that sweep point. When several maps connect the two plants, all of them are
// evaluated and must agree.
//
// execute() simulates one request with lawsim's ClosedLoop and simulate(), streaming the output
// rows into the CSV file, the metrics (metrics.hpp) and per-column extents (for the plots'
// ranges); nothing of the trajectory is kept in memory. An input bias wraps the plant in a
// lawsim::BiasedPlant, so that the recorded input is the law's command.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lawrun/running/metrics.hpp"
#include "lawrun/running/progress.hpp"
#include "lawrun/scenario/scenario.hpp"
#include "simulation/simulate.hpp"
#include "simulation/summary.hpp"

namespace lawrun {

// d(t) = amplitude sin(frequency t) on the derivative of plant state `state`; ClosedLoop's
// Disturbance.
struct SineDisturbance {
  Eigen::Index state = 0;
  Eigen::Index num_states = 0;
  double amplitude = 0.0;
  double frequency = 0.0;

  void operator()(double t, const double* /*x*/, double* d) const {
    for (Eigen::Index i = 0; i < num_states; ++i) d[i] = 0.0;
    d[state] = amplitude * std::sin(frequency * t);
  }
};

// A constant added to plant input `input` (lawsim::BiasedPlant).
struct InputBias {
  Eigen::Index input = 0;
  double value = 0.0;
};

// One run, fully resolved.
struct RunRequest {
  const gen::LawInfo* law = nullptr;
  Eigen::VectorXd x0, c0;                  // plant state and controller state at t0
  Eigen::VectorXd plant_params, law_params;
  lawsim::SimOptions sim;
  std::optional<SineDisturbance> disturbance;
  std::optional<InputBias> input_bias;
  Eigen::Index roll_index = 0;             // the plant state checked against (-pi/2, pi/2)
};

// The smallest and largest finite value of one CSV column; empty when there was none.
struct Extent {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();

  bool empty() const { return min > max; }
  void add(double value) {
    if (!std::isfinite(value)) return;
    min = std::min(min, value);
    max = std::max(max, value);
  }
};

struct RunOutcome {
  lawsim::Summary summary;
  lawsim::RunVerdict verdict;
  Eigen::VectorXd variation_rate;        // total variation per unit of time, per input
  double max_abs_roll = 0.0;             // over the output rows and the integrator's steps
  bool roll_left_band = false;           // max_abs_roll >= pi/2 (lawsim::kAttitudeBand)
  std::optional<double> roll_exit_time;  // the first output row outside (-pi/2, pi/2)
  std::optional<double> last_step;       // mean step over the last output interval
  std::vector<Extent> extents;           // per column of csv_columns()
};

// The CSV header of a law's runs: t, states, inputs, controller states, monitors.
std::vector<std::string> csv_columns(const gen::LawInfo& law);
// Their units, parallel to csv_columns(): "s" for t, "" where the spec gives none.
std::vector<std::string> csv_column_units(const gen::LawInfo& law);

// Simulates one request, writing its trajectory as CSV to `csv` unless that is nullptr.
RunOutcome execute(const RunRequest& request, std::FILE* csv);

// Where a run starts: `ic` in the coordinates of `plant`; `owner` names the scenario or region
// in messages.
struct RunStart {
  std::string owner;
  const gen::PlantInfo* plant = nullptr;
  std::vector<double> ic;
};

// The unperturbed request for `law` from `start` at `point` by `method` for `duration`, the
// law's parameter vector changed as `law_model` says (nullopt: the plant's values). Throws
// InputError when the design maps between the plants disagree at the initial condition.
RunRequest make_base_request(const ScenarioFile& file, const RunStart& start, const gen::LawInfo& law,
                             const SweepPoint& point, const MethodSpec& method, double duration,
                             const std::optional<LawScale>& law_model, const Registry& registry);

// The request for `law` of `scenario` at `point` by `method` with `law_model`, under the
// scenario's disturbance and input bias.
RunRequest make_request(const ScenarioFile& file, const Scenario& scenario, const gen::LawInfo& law,
                        const SweepPoint& point, const MethodSpec& method, const std::optional<LawScale>& law_model,
                        const Registry& registry);

struct PlannedRun {
  const Scenario* scenario = nullptr;
  const gen::LawInfo* law = nullptr;
  SweepPoint point;
  MethodSpec method;
  std::optional<LawScale> law_model;  // nullopt: the law's model of the plant is exact
  RunRequest request;
  // "runs/<scenario>/<point>/<law>__<method>[__<law model>]", relative to the output folder.
  std::string stem;
};

// Every run of the file: scenario by scenario, then sweep point, law, method, law model.
std::vector<PlannedRun> plan_runs(const ScenarioFile& file, const Registry& registry);

// Calls work(i) for every i < count, `jobs` at a time. Rethrows the first failure (by index)
// after all have ended.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work);

// Runs runs[i] for each i of `selected`, `jobs` at a time, writing out_dir/<stem>.csv for each
// (folders are created) and advancing `progress` (if any) by one per run. The outcomes are parallel
// to `selected`. Rethrows the first failure (I/O) after all have ended.
std::vector<RunOutcome> execute_selected(const std::vector<PlannedRun>& runs, const std::vector<std::size_t>& selected,
                                         const std::string& out_dir, int jobs, Progress* progress = nullptr);
// The same for every run; the outcomes are in the order of `runs`.
std::vector<RunOutcome> execute_all(const std::vector<PlannedRun>& runs, const std::string& out_dir, int jobs,
                                    Progress* progress = nullptr);

}  // namespace lawrun

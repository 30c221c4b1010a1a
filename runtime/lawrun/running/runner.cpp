#include "lawrun/running/runner.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <filesystem>
#include <thread>

#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_bias.hpp"
#include "simulation/parameters.hpp"

namespace lawrun {

namespace {

Eigen::VectorXd vector_of(const double* values, int count) {
  return count > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values, count)) : Eigen::VectorXd();
}

// A parameter vector's defaults with the point's values set wherever the names match.
Eigen::VectorXd swept(const char* const* names, const double* defaults, int count, const SweepPoint& point) {
  Eigen::VectorXd params = vector_of(defaults, count);
  for (int i = 0; i < count; ++i) {
    for (const auto& [name, value] : point.values) {
      if (name == names[i]) params[i] = value;
    }
  }
  return params;
}

Eigen::VectorXd swept_plant_params(const gen::PlantInfo& plant, const SweepPoint& point) {
  return swept(plant.param_names, plant.param_defaults, plant.num_params, point);
}

using lawsim::BoundLaw;
using lawsim::BoundPlant;

// The position of `name` among a generated list of names (parsing has checked that it is there).
Eigen::Index index_of(const char* const* names, int count, const std::string& name) {
  return static_cast<Eigen::Index>(std::find(names, names + count, name) - names);
}

// The initial condition of `start` in the coordinates of `to`.
Eigen::VectorXd carry_over(const RunStart& start, const gen::PlantInfo& to, const SweepPoint& point,
                           const Registry& registry) {
  const gen::PlantInfo& from = *start.plant;
  const Eigen::Map<const Eigen::VectorXd> ic(start.ic.data(), static_cast<Eigen::Index>(start.ic.size()));
  if (&from == &to) return ic;

  std::optional<Eigen::VectorXd> result;
  const gen::DesignMapInfo* first = nullptr;
  for (const auto* map : registry.design_maps) {
    Eigen::VectorXd state(to.num_states);
    if (map->law->plant == &from && map->true_plant == &to) {
      map->plant_from_design(ic.data(), swept_plant_params(to, point).data(), state.data());
    } else if (map->law->plant == &to && map->true_plant == &from) {
      map->design_from_plant(ic.data(), swept_plant_params(from, point).data(), state.data());
    } else {
      continue;
    }
    if (!result) {
      result = state;
      first = map;
    } else if ((state - *result).norm() > 1e-12 * (1.0 + result->norm())) {
      throw InputError(fmt::format("{}: the design maps of '{}' and '{}' disagree at its initial condition ({})",
                                   start.owner, first->law->name, map->law->name, point.text()));
    }
  }
  // Parsing has checked that a map connects the plants.
  if (!result) throw std::logic_error(fmt::format("no design map from '{}' to '{}'", from.name, to.name));
  return *result;
}

// A loop that forwards everything to `loop` and adds up the total variation of the law's
// samples: in sampled mode simulate() calls sample() once per sample instant.
template <class Loop>
class SampleVariation {
 public:
  explicit SampleVariation(Loop& loop) : loop_(loop), variation_(loop.dims().inputs) {}

  const lawsim::LoopDims& dims() const { return loop_.dims(); }
  const lawsim::LoopCounters& counters() const { return loop_.counters(); }
  void operator()(double t, const Eigen::VectorXd& z, Eigen::VectorXd& z_dot) { loop_(t, z, z_dot); }
  void sample(const Eigen::VectorXd& z, Eigen::VectorXd& u, Eigen::VectorXd& c_dot) {
    loop_.sample(z, u, c_dot);
    variation_.add(u);
  }
  void held(double t, const Eigen::VectorXd& z, const Eigen::VectorXd& u, const Eigen::VectorXd& c_dot,
            Eigen::VectorXd& z_dot) {
    loop_.held(t, z, u, c_dot, z_dot);
  }
  void observe_input(const Eigen::VectorXd& z, Eigen::VectorXd& u) { loop_.observe_input(z, u); }

  const TotalVariation& variation() const { return variation_; }

 private:
  Loop& loop_;
  TotalVariation variation_;
};

template <class Loop>
RunOutcome run_loop(Loop& closed_loop, const RunRequest& r, std::FILE* csv_file) {
  const gen::LawInfo& law = *r.law;
  const auto columns = csv_columns(law);
  std::optional<lawsim::CsvWriter> csv;
  if (csv_file != nullptr) csv.emplace(csv_file, columns);

  SampleVariation<Loop> loop(closed_loop);
  TotalVariation row_variation(law.plant->num_inputs);
  RollWatch roll(r.roll_index);
  RunOutcome outcome;
  outcome.extents.resize(columns.size());
  Eigen::VectorXd monitors(law.num_monitors);
  double row_t = std::numeric_limits<double>::quiet_NaN();
  long row_evals = 0;
  using Row = Eigen::Ref<const Eigen::VectorXd>;
  const auto sink = [&](double t, const Row& x, const Row& u, const Row& c) {
    if (law.num_monitors > 0) law.monitors(x.data(), c.data(), r.law_params.data(), monitors.data());
    if (csv) csv->row(t, {x, u, c, monitors});
    row_variation.add(u);
    roll.observe(t, x);
    std::size_t column = 0;
    outcome.extents[column++].add(t);
    for (const auto* block : {&x, &u, &c}) {
      for (Eigen::Index i = 0; i < block->size(); ++i) outcome.extents[column++].add((*block)[i]);
    }
    for (Eigen::Index i = 0; i < monitors.size(); ++i) outcome.extents[column++].add(monitors[i]);
    // Dopri5 spends six plant evaluations per accepted step (more on rejections), so the
    // evaluations between two rows bound the mean step there from below.
    const long evals = loop.counters().plant_evals;
    if (t > row_t && evals > row_evals) outcome.last_step = 6.0 * (t - row_t) / static_cast<double>(evals - row_evals);
    row_t = t;
    row_evals = evals;
  };
  outcome.summary = lawsim::simulate(loop, r.sim, r.x0, r.c0, sink);
  outcome.verdict = lawsim::classify(outcome.summary);
  const bool sampled = r.sim.method == lawsim::Method::kSampled;
  outcome.variation_rate = per_unit_time((sampled ? loop.variation() : row_variation).value(),
                                         outcome.summary.final_time - r.sim.t0);
  outcome.max_abs_roll = std::max(roll.max_abs(), outcome.summary.max_abs_state[r.roll_index]);
  outcome.roll_left_band = outcome.max_abs_roll >= lawsim::kAttitudeBand;
  outcome.roll_exit_time = roll.exit_time();
  return outcome;
}

}  // namespace

std::vector<std::string> csv_columns(const gen::LawInfo& law) { return lawsim::law_trajectory_columns(law); }

std::vector<std::string> csv_column_units(const gen::LawInfo& law) { return lawsim::law_trajectory_units(law); }

namespace {

template <class Plant>
RunOutcome execute_on(const RunRequest& r, const Plant& plant, std::FILE* csv) {
  const gen::LawInfo& law = *r.law;
  const lawsim::LoopDims dims{law.plant->num_states, law.plant->num_inputs, law.num_ctrl_states};
  const BoundLaw bound_law{law.eval, r.law_params.data()};
  if (r.disturbance) {
    lawsim::ClosedLoop loop(dims, plant, bound_law, *r.disturbance);
    return run_loop(loop, r, csv);
  }
  lawsim::ClosedLoop loop(dims, plant, bound_law);
  return run_loop(loop, r, csv);
}

}  // namespace

RunOutcome execute(const RunRequest& r, std::FILE* csv) {
  const gen::PlantInfo& plant = *r.law->plant;
  const BoundPlant bound{plant.rhs, r.plant_params.data()};
  if (r.input_bias) {
    return execute_on(r, lawsim::BiasedPlant(bound, plant.num_inputs, r.input_bias->input, r.input_bias->value), csv);
  }
  return execute_on(r, bound, csv);
}

RunRequest make_base_request(const ScenarioFile& file, const RunStart& start, const gen::LawInfo& law,
                             const SweepPoint& point, const MethodSpec& method, double duration,
                             const std::optional<LawScale>& law_model, const Registry& registry) {
  const gen::PlantInfo& plant = *law.plant;
  RunRequest r;
  r.law = &law;
  r.plant_params = swept_plant_params(plant, point);
  r.law_params = swept(law.param_names, law.param_defaults, law.num_params, point);
  if (law_model) {
    const std::string& name = law_model->parameter;
    r.law_params[index_of(law.param_names, law.num_params, name)] =
        law_model->factor * r.plant_params[index_of(plant.param_names, plant.num_params, name)];
  }
  if (auto violation = lawsim::check_constraints(law, r.plant_params, r.law_params)) {
    throw InputError(fmt::format("{}: {}, {}: {}", file.path, start.owner, point.text(), *violation));
  }
  r.x0 = carry_over(start, plant, point, registry);
  // The law's own initial state for its parameters (a thrust starts at the law's g).
  r.c0 = Eigen::VectorXd::Zero(law.num_ctrl_states);
  if (law.ctrl_init) law.ctrl_init(r.law_params.data(), r.c0.data());

  r.sim.method = method.method;
  r.sim.sample_rate = method.sample_rate;
  r.sim.t_end = duration;
  r.sim.rtol = file.run.rtol;
  r.sim.atol = file.run.atol;
  r.sim.output_dt = file.run.output_dt;
  r.sim.max_steps = file.run.max_steps;
  r.sim.settle_threshold = file.run.settle_threshold;
  r.sim.divergence_bound = file.run.divergence_bound;
  r.sim.angle_states.assign(plant.angle_states, plant.angle_states + plant.num_angle_states);
  r.roll_index = file.roles(plant).roll[0];
  return r;
}

RunRequest make_request(const ScenarioFile& file, const Scenario& scenario, const gen::LawInfo& law,
                        const SweepPoint& point, const MethodSpec& method, const std::optional<LawScale>& law_model,
                        const Registry& registry) {
  const RunStart start{fmt::format("scenario '{}'", scenario.name), scenario.ic_plant, scenario.ic};
  RunRequest r = make_base_request(file, start, law, point, method, scenario.duration, law_model, registry);
  const gen::PlantInfo& plant = *law.plant;
  if (scenario.disturbance) {
    r.disturbance = SineDisturbance{index_of(plant.state_names, plant.num_states, scenario.disturbance->state),
                                    plant.num_states, scenario.disturbance->amplitude, scenario.disturbance->frequency};
  }
  if (scenario.input_bias) {
    r.input_bias = InputBias{index_of(plant.input_names, plant.num_inputs, scenario.input_bias->input),
                             scenario.input_bias->value};
  }
  return r;
}

std::vector<PlannedRun> plan_runs(const ScenarioFile& file, const Registry& registry) {
  std::vector<PlannedRun> runs;
  const auto points = file.sweep_points();
  for (const auto& scenario : file.scenarios) {
    for (const auto& point : points) {
      for (const auto* law : scenario.laws) {
        for (const auto& method : scenario.methods) {
          for (const auto& model : scenario.law_models()) {
            std::string stem = fmt::format("runs/{}/{}/{}__{}", scenario.name, point.label(), law->name, method.token());
            if (model) stem += "__" + model->token();
            runs.push_back({&scenario, law, point, method, model,
                            make_request(file, scenario, *law, point, method, model, registry), std::move(stem)});
          }
        }
      }
    }
  }
  return runs;
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work) {
  std::vector<std::exception_ptr> failures(count);
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        work(i);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> threads;
  const auto wanted = static_cast<std::size_t>(std::max(1, jobs));
  for (std::size_t w = 0; w < std::min(wanted, count); ++w) threads.emplace_back(worker);
  for (auto& thread : threads) thread.join();
  for (const auto& failure : failures) {
    if (failure) std::rethrow_exception(failure);
  }
}

std::vector<RunOutcome> execute_selected(const std::vector<PlannedRun>& runs, const std::vector<std::size_t>& selected,
                                         const std::string& out_dir, int jobs, Progress* progress) {
  namespace fs = std::filesystem;
  for (const auto i : selected) fs::create_directories(fs::path(out_dir) / fs::path(runs[i].stem).parent_path());
  std::vector<RunOutcome> outcomes(selected.size());
  parallel_for(selected.size(), jobs, [&](std::size_t k) {
    const PlannedRun& run = runs[selected[k]];
    lawsim::AtomicFile csv((fs::path(out_dir) / (run.stem + ".csv")).string());
    outcomes[k] = execute(run.request, csv.stream());
    csv.commit();
    if (progress != nullptr) progress->advance();
  });
  return outcomes;
}

std::vector<RunOutcome> execute_all(const std::vector<PlannedRun>& runs, const std::string& out_dir, int jobs,
                                    Progress* progress) {
  std::vector<std::size_t> all(runs.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return execute_selected(runs, all, out_dir, jobs, progress);
}

}  // namespace lawrun

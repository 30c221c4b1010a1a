// lawsim: simulates one generated control law in closed loop with its plant, and reports how the
// run went (a CSV trajectory, a JSON or text summary, wall time per run).
//
// The laws come from the `registry.hpp` that lawgen generates, found on the include path, so the
// same source builds against any registry; the tests build it against a fixture project that the
// build generates with lawgen.
// Every input is checked before anything runs or any file is touched: bad input is one line on
// stderr and exit status 2.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fmt/format.h>

#include "output/atomic_file.hpp"
#include "output/csv.hpp"
#include "output/json.hpp"
#include "output/summary_json.hpp"
#include "registry.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/parameters.hpp"
#include "simulation/simulate.hpp"
#include "simulation/summary.hpp"

namespace {

namespace gen = lawgen_generated;

constexpr const char* kFooter = R"(Parameters:
  A law's parameters are its plant's parameters, in the plant's order, followed by the law's own
  (gains). The plant is simulated with the plant's vector and the law evaluated with its own; both
  start from the generated defaults. --set NAME=VALUE sets NAME in both vectors (it must exist in
  at least one); --set plant.NAME=VALUE and --set law.NAME=VALUE set it in one only, e.g. to
  simulate a law whose model of the plant is wrong. A parameter the spec or recipe declares
  positive (or nonzero) must stay so in both vectors: --set eps=0 for a nonzero eps is bad input.

Methods:
  rk4         classic Runge-Kutta with the fixed step --h
  dopri5      adaptive Dormand-Prince 5(4) (as ode45) with --rtol and --atol
  sampled:HZ  the law is evaluated HZ times per second and its outputs (u and the controller-state
              derivative) are held in between, as on hardware; the plant is integrated between
              samples with dopri5. Use it for discontinuous (sliding-mode) laws.

Summary:
  |x| is the Euclidean norm of the plant state. settled: |x| < 1e-3 at the end; settling_time: the
  earliest time after which |x| stays below 1e-3. Counts: accepted steps, plant right-hand-side
  and law evaluations. Extremes are taken over the integrator's step points. termination says how
  the run ended:
    completed            it reached --t-end
    diverged             a state or input became non-finite (NaN, inf) or |x| exceeded 1e6
    step_size_too_small  dopri5's step collapsed (the loop is not smooth or not finite there)
    step_limit           --max-steps accepted steps were used up
  A run that ends early stops where it ended: the summary and the CSV (every row up to that
  time, and a last row there) are written in full. The CSV may have at most {max_rows} rows
  (--t-end / --output-dt).

Exit status (the same convention for lawgen, lawsim and lawrun):
  0 the run completed; 1 it ended early (diverged, step_size_too_small or step_limit; the output
  is written); 2 bad input (nothing is run and no file is created or changed); 4 the output could
  not be written.)";

// A run that ended before --t-end (see kFooter).
constexpr int kExitEndedEarly = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitWriteFailed = 4;

// Bad input: one line on stderr and exit status 2. Any other exception (a failed write) is
// reported the same way with exit status 4.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class... Args>
[[noreturn]] void usage_error(fmt::format_string<Args...> format, Args&&... args) {
  throw UsageError(fmt::format(format, std::forward<Args>(args)...));
}

// The command line as given, before checking.
struct CommandLine {
  std::string law;
  bool list_laws = false;
  std::string ic;        // the lists and paths count only if given (see *_given)
  std::string ctrl_ic;
  std::vector<std::string> sets;
  std::string t_end = "10";
  std::string method = "dopri5";
  std::string h = "1e-3";
  std::string rtol = "1e-8";
  std::string atol = "1e-10";
  std::string output_dt = "0.01";
  std::string max_steps = "10000000";
  std::string repeat;
  std::string csv;
  bool json = false;
  bool ic_given = false;
  bool ctrl_ic_given = false;
  bool repeat_given = false;
  bool csv_given = false;
};

// A checked request.
// The law's initial state for its (possibly overridden) parameters.
Eigen::VectorXd initial_ctrl(const gen::LawInfo& law, const Eigen::VectorXd& law_params) {
  Eigen::VectorXd c = Eigen::VectorXd::Zero(law.num_ctrl_states);
  if (law.ctrl_init) law.ctrl_init(law_params.data(), c.data());
  return c;
}

struct Request {
  const gen::LawInfo* law = nullptr;
  Eigen::VectorXd plant_params;
  Eigen::VectorXd law_params;
  Eigen::VectorXd x0;
  Eigen::VectorXd c0;
  lawsim::SimOptions sim;
  std::optional<int> repeat;
  std::optional<std::string> csv;
  bool json = false;
};

std::vector<std::string> names_of(const char* const* names, int count) {
  return count > 0 ? std::vector<std::string>(names, names + count) : std::vector<std::string>();
}

std::string join(const std::vector<std::string>& items) {
  return items.empty() ? std::string("none") : fmt::format("{}", fmt::join(items, ", "));
}

// A finite number, all of `text` (strtod's syntax, in the C locale).
double parse_number(std::string_view option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double value = std::strtod(begin, &end);
  if (end == begin || *end != '\0') usage_error("{}: '{}' is not a number", option, text);
  if (!std::isfinite(value)) usage_error("{}: '{}' is not a finite number", option, text);
  return value;
}

double parse_positive(std::string_view option, const std::string& text) {
  const double value = parse_number(option, text);
  if (value <= 0.0) usage_error("{}: must be positive, got '{}'", option, text);
  return value;
}

long parse_count(std::string_view option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE || value < 1) {
    usage_error("{}: expected a whole number of at least 1, got '{}'", option, text);
  }
  return value;
}

// Comma-separated numbers, one per name; `what` says whose they are in the message.
Eigen::VectorXd parse_vector(std::string_view option, const std::string& text, const std::vector<std::string>& names,
                             std::string_view what) {
  std::vector<double> values;
  if (!text.empty()) {
    std::size_t begin = 0;
    for (;;) {
      const std::size_t comma = text.find(',', begin);
      values.push_back(parse_number(option, text.substr(begin, comma - begin)));
      if (comma == std::string::npos) break;
      begin = comma + 1;
    }
  }
  if (values.size() != names.size()) {
    usage_error("{}: expected {} values for {} ({}), got {}", option, names.size(), what, join(names), values.size());
  }
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

// A copy of a generated array of defaults (nullptr when count is 0).
Eigen::VectorXd defaults(const double* values, int count) {
  return count > 0 ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(values, count)) : Eigen::VectorXd();
}

const gen::LawInfo* find_law(const std::string& name) {
  if (name.empty()) usage_error("--law: a law is required (see --list-laws)");
  for (const gen::LawInfo* law : gen::kLaws) {
    if (name == law->name) return law;
  }
  usage_error("--law: unknown law '{}' (see --list-laws)", name);
}

// Applies one --set; the key is NAME, plant.NAME or law.NAME.
void apply_set(const std::string& assignment, const gen::LawInfo& law, Eigen::VectorXd& plant_params,
               Eigen::VectorXd& law_params) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) usage_error("--set: expected NAME=VALUE, got '{}'", assignment);
  std::string name = assignment.substr(0, eq);
  const double value = parse_number(fmt::format("--set {}", name), assignment.substr(eq + 1));

  bool to_plant = true;
  bool to_law = true;
  if (name.rfind("plant.", 0) == 0) {
    name.erase(0, 6);
    to_law = false;
  } else if (name.rfind("law.", 0) == 0) {
    name.erase(0, 4);
    to_plant = false;
  }
  const auto plant_names = names_of(law.plant->param_names, law.plant->num_params);
  const auto law_names = names_of(law.param_names, law.num_params);
  const auto assign = [&](const std::vector<std::string>& names, Eigen::VectorXd& params) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) return false;
    params[it - names.begin()] = value;
    return true;
  };
  const bool in_plant = to_plant && assign(plant_names, plant_params);
  const bool in_law = to_law && assign(law_names, law_params);
  if (in_plant || in_law) return;
  if (!to_law) usage_error("--set: plant '{}' has no parameter '{}' (it has: {})", law.plant->name, name, join(plant_names));
  if (!to_plant) usage_error("--set: law '{}' has no parameter '{}' (it has: {})", law.name, name, join(law_names));
  usage_error("--set: no parameter '{}' in plant '{}' or law '{}' (they have: {})", name, law.plant->name, law.name,
              join(law_names));
}

void parse_method(const std::string& text, lawsim::SimOptions& sim) {
  constexpr std::string_view kSampled = "sampled:";
  if (text == "rk4") {
    sim.method = lawsim::Method::kRk4;
  } else if (text == "dopri5") {
    sim.method = lawsim::Method::kDopri5;
  } else if (text.rfind(kSampled, 0) == 0) {
    sim.method = lawsim::Method::kSampled;
    const std::string rate = text.substr(kSampled.size());
    if (rate.empty()) usage_error("--method: sampled:HZ needs a sampling rate, got '{}'", text);
    sim.sample_rate = parse_number("--method", rate);
    if (sim.sample_rate <= 0.0) usage_error("--method: the sampling rate must be positive, got '{}'", text);
  } else {
    usage_error("--method: expected rk4, dopri5 or sampled:HZ, got '{}'", text);
  }
}

std::string method_name(const lawsim::SimOptions& sim) {
  switch (sim.method) {
    case lawsim::Method::kRk4: return "rk4";
    case lawsim::Method::kDopri5: return "dopri5";
    case lawsim::Method::kSampled: return fmt::format("sampled:{}", sim.sample_rate);
  }
  return "unknown";
}

Request check(const CommandLine& cl) {
  Request r;
  r.law = find_law(cl.law);
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;

  r.plant_params = defaults(plant.param_defaults, plant.num_params);
  r.law_params = defaults(law.param_defaults, law.num_params);
  for (const auto& assignment : cl.sets) apply_set(assignment, law, r.plant_params, r.law_params);
  if (auto violation = lawsim::check_constraints(law, r.plant_params, r.law_params)) usage_error("--set: {}", *violation);

  const auto state_names = names_of(plant.state_names, plant.num_states);
  const auto ctrl_names = names_of(law.ctrl_state_names, law.num_ctrl_states);
  r.x0 = cl.ic_given ? parse_vector("--ic", cl.ic, state_names, fmt::format("the states of plant '{}'", plant.name))
                     : Eigen::VectorXd::Zero(plant.num_states);
  r.c0 = cl.ctrl_ic_given ? parse_vector("--ctrl-ic", cl.ctrl_ic, ctrl_names,
                                         fmt::format("the controller states of law '{}'", law.name))
                          : initial_ctrl(law, r.law_params);

  r.sim.t_end = parse_positive("--t-end", cl.t_end);
  parse_method(cl.method, r.sim);
  r.sim.step = parse_positive("--h", cl.h);
  r.sim.rtol = parse_positive("--rtol", cl.rtol);
  r.sim.atol = parse_positive("--atol", cl.atol);
  r.sim.output_dt = parse_positive("--output-dt", cl.output_dt);
  r.sim.max_steps = parse_count("--max-steps", cl.max_steps);
  if (cl.repeat_given) {
    const long repeat = parse_count("--repeat", cl.repeat);
    if (repeat > 1'000'000) usage_error("--repeat: at most 1000000 runs, got '{}'", cl.repeat);
    r.repeat = static_cast<int>(repeat);
  }
  if (cl.csv_given) {
    if (lawsim::exceeds_row_cap(r.sim.t_end - r.sim.t0, r.sim.output_dt)) {
      usage_error("--output-dt: --t-end {} / --output-dt {} gives more than {} CSV rows", r.sim.t_end,
                  r.sim.output_dt, lawsim::kMaxTrajectoryRows);
    }
    r.csv = cl.csv;
  }
  r.json = cl.json;
  return r;
}

using lawsim::BoundLaw;
using lawsim::BoundPlant;

// One run; output rows go to `sink` (see lawsim::simulate) when one is given.
template <class... Sink>
lawsim::Summary run_once(const Request& r, Sink&&... sink) {
  const gen::LawInfo& law = *r.law;
  const lawsim::LoopDims dims{law.plant->num_states, law.plant->num_inputs, law.num_ctrl_states};
  lawsim::ClosedLoop loop(dims, BoundPlant{law.plant->rhs, r.plant_params.data()}, BoundLaw{law.eval, r.law_params.data()});
  return lawsim::simulate(loop, r.sim, r.x0, r.c0, std::forward<Sink>(sink)...);
}

// Runs with the trajectory written to r.csv, which appears only if the whole run was written.
lawsim::Summary run_recorded(const Request& r) {
  std::optional<lawsim::AtomicFile> file;
  try {
    file.emplace(*r.csv);
  } catch (const std::system_error& e) {
    usage_error("--csv: cannot write '{}': {}", *r.csv, e.code().message());
  }
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;
  lawsim::CsvWriter csv(file->stream(), lawsim::trajectory_columns(names_of(plant.state_names, plant.num_states),
                                                                  names_of(plant.input_names, plant.num_inputs),
                                                                  names_of(law.ctrl_state_names, law.num_ctrl_states),
                                                                  names_of(law.monitor_names, law.num_monitors)));
  Eigen::VectorXd monitors(law.num_monitors);
  const auto sink = [&](double t, const auto& x, const auto& u, const auto& c) {
    if (law.num_monitors > 0) law.monitors(x.data(), c.data(), r.law_params.data(), monitors.data());
    csv.row(t, {x, u, c, monitors});
  };
  lawsim::Summary summary = run_once(r, sink);
  file->commit();
  return summary;
}

struct WallTime {
  int runs;
  double mean_s;
  double min_s;
};

// Times `runs` runs into `wall` and returns the first one's summary (the runs are deterministic).
lawsim::Summary time_runs(const Request& r, int runs, WallTime& wall) {
  lawsim::Summary first;
  double total = 0.0;
  double fastest = 0.0;
  for (int i = 0; i < runs; ++i) {
    const auto start = std::chrono::steady_clock::now();
    lawsim::Summary summary = run_once(r);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    total += seconds;
    fastest = i == 0 ? seconds : std::min(fastest, seconds);
    if (i == 0) first = std::move(summary);
  }
  wall = {runs, total / runs, fastest};
  return first;
}

void print_json(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall) {
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;
  const auto state_names = names_of(plant.state_names, plant.num_states);
  lawsim::JsonWriter j;
  j.begin_object();
  j.key("law").string(law.name);
  j.key("plant").string(plant.name);
  j.key("method").string(method_name(r.sim));
  if (r.sim.method == lawsim::Method::kRk4) {
    j.key("h").number(r.sim.step);
  } else {
    j.key("rtol").number(r.sim.rtol);
    j.key("atol").number(r.sim.atol);
  }
  j.key("t_end").number(r.sim.t_end);
  j.key("parameters").begin_object();
  j.key("plant");
  lawsim::write_named_values(j, names_of(plant.param_names, plant.num_params), r.plant_params);
  j.key("law");
  lawsim::write_named_values(j, names_of(law.param_names, law.num_params), r.law_params);
  j.end_object();
  j.key("initial_state");
  lawsim::write_named_values(j, state_names, r.x0);
  j.key("initial_ctrl_state");
  lawsim::write_named_values(j, names_of(law.ctrl_state_names, law.num_ctrl_states), r.c0);
  j.key("summary");
  lawsim::write_summary(j, s, state_names, names_of(plant.input_names, plant.num_inputs));
  if (wall) {
    j.key("wall_time").begin_object();
    j.key("runs").integer(wall->runs);
    j.key("mean_s").number(wall->mean_s);
    j.key("min_s").number(wall->min_s);
    j.end_object();
  }
  j.end_object();
  fmt::print("{}\n", j.str());
}

std::string named_list(const std::vector<std::string>& names, const Eigen::VectorXd& values) {
  std::vector<std::string> items;
  for (std::size_t i = 0; i < names.size(); ++i) items.push_back(fmt::format("{} {:.6g}", names[i], values[static_cast<Eigen::Index>(i)]));
  return join(items);
}

void print_text(const Request& r, const lawsim::Summary& s, const std::optional<WallTime>& wall) {
  const gen::LawInfo& law = *r.law;
  const gen::PlantInfo& plant = *law.plant;
  fmt::print("{} on {}, {}, t = 0 .. {}: {}\n", law.name, plant.name, method_name(r.sim), r.sim.t_end,
             lawsim::to_string(s.termination));
  fmt::print("  final |x| = {:.6g} at t = {:.6g}", s.final_state_norm, s.final_time);
  if (s.settling_time) fmt::print(", settled from t = {:.6g}", *s.settling_time);
  if (s.divergence_time) fmt::print(", diverged at t = {:.6g}", *s.divergence_time);
  fmt::print("\n  peak |u|: {}\n", named_list(names_of(plant.input_names, plant.num_inputs), s.peak_abs_input));
  fmt::print("  max |x|: {}\n", named_list(names_of(plant.state_names, plant.num_states), s.max_abs_state));
  fmt::print("  {} steps ({} rejected), {} plant evaluations, {} law evaluations\n", s.accepted_steps, s.rejected_steps,
             s.rhs_evals, s.law_evals);
  if (wall) fmt::print("  wall time per run over {} runs: mean {:.3g} s, min {:.3g} s\n", wall->runs, wall->mean_s, wall->min_s);
}

void list_laws() {
  std::size_t name_width = 0;
  std::size_t plant_width = 0;
  for (const gen::LawInfo* law : gen::kLaws) {
    name_width = std::max(name_width, std::string_view(law->name).size());
    plant_width = std::max(plant_width, std::string_view(law->plant->name).size());
  }
  for (const gen::LawInfo* law : gen::kLaws) {
    const auto dims = fmt::format("{} states, {} inputs, {} ctrl states", law->plant->num_states,
                                  law->plant->num_inputs, law->num_ctrl_states);
    fmt::print("{:<{}}  {:<{}}  {}  {}\n", law->name, name_width, law->plant->name, plant_width, dims, law->title);
  }
}

int run(int argc, char** argv) {
  CommandLine cl;
  CLI::App app("Simulates a generated control law in closed loop with its plant.", "lawsim");
  app.footer(fmt::format(kFooter, fmt::arg("max_rows", lawsim::kMaxTrajectoryRows)));
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.add_flag("--list-laws", cl.list_laws, "List the laws: name, plant, dimensions, title");
  app.add_option("--law", cl.law, "The law to simulate, as <plant>.<law>")->type_name("NAME");
  auto* ic = app.add_option("--ic", cl.ic, "Initial plant state, one value per state (default all 0)")
                 ->type_name("V1,V2,...");
  auto* ctrl_ic = app.add_option("--ctrl-ic", cl.ctrl_ic, "Initial controller state (default the law's)")
                      ->type_name("V1,V2,...");
  app.add_option("--set", cl.sets, "Set a parameter; repeatable, the last one wins (see Parameters)")
      ->type_name("[plant.|law.]NAME=VALUE")
      ->take_all();
  app.add_option("--t-end", cl.t_end, "End time, > 0 (the run starts at 0)")->type_name("T")->capture_default_str();
  app.add_option("--method", cl.method, "rk4, dopri5 or sampled:HZ (see Methods)")
      ->type_name("METHOD")
      ->capture_default_str();
  app.add_option("--h", cl.h, "Step of rk4")->type_name("H")->capture_default_str();
  app.add_option("--rtol", cl.rtol, "Relative tolerance of dopri5 (also between samples)")
      ->type_name("TOL")
      ->capture_default_str();
  app.add_option("--atol", cl.atol, "Absolute tolerance of dopri5")->type_name("TOL")->capture_default_str();
  app.add_option("--output-dt", cl.output_dt, "Spacing of the CSV rows")->type_name("DT")->capture_default_str();
  app.add_option("--max-steps", cl.max_steps, "Stop after this many accepted steps")
      ->type_name("N")
      ->capture_default_str();
  auto* csv = app.add_option("--csv", cl.csv, "Write the trajectory: t, states, inputs, controller states, monitors")
                  ->type_name("FILE");
  app.add_flag("--json", cl.json, "Print the summary as JSON instead of text");
  auto* repeat = app.add_option("--repeat", cl.repeat,
                                "Time N runs and report the wall time per run (with --csv, one more run records)")
                     ->type_name("N");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  cl.ic_given = ic->count() > 0;
  cl.ctrl_ic_given = ctrl_ic->count() > 0;
  cl.repeat_given = repeat->count() > 0;
  cl.csv_given = csv->count() > 0;

  if (cl.list_laws) {
    list_laws();
    return 0;
  }
  const Request r = check(cl);
  std::optional<lawsim::Summary> summary;
  if (r.csv) summary = run_recorded(r);
  std::optional<WallTime> wall;
  if (r.repeat) {
    wall.emplace();
    lawsim::Summary timed = time_runs(r, *r.repeat, *wall);
    if (!summary) summary = std::move(timed);
  }
  if (!summary) summary = run_once(r);
  if (r.json) {
    print_json(r, *summary, wall);
  } else {
    print_text(r, *summary, wall);
  }
  return summary->termination == lawsim::Termination::kCompleted ? 0 : kExitEndedEarly;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    fmt::print(stderr, "lawsim: error: {}\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    fmt::print(stderr, "lawsim: error: {}\n", e.what());
    return kExitWriteFailed;
  }
}

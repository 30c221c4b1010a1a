// lawsim: simulates one generated control law in closed loop with its plant, and reports how the
// run went (a CSV trajectory, a JSON or text summary, wall time per run).
//
// The laws come from the `registry.hpp` that lawgen generates, found on the include path, so the
// same source builds against any registry; the tests build it against a fixture project that the
// build generates with lawgen. With --spec they come from a spec instead, generated, compiled and
// loaded at run time (jit/loader.hpp), and run by the same code.
// Every input is checked before anything runs or any file is touched: bad input is one line on
// stderr and exit status 2.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <fmt/format.h>

#include "jit/loader.hpp"
#include "lawsim/report.hpp"
#include "lawsim/request.hpp"
#include "output/atomic_file.hpp"
#include "output/csv.hpp"
#include "registry.hpp"
#include "simulation/bound_functions.hpp"
#include "simulation/closed_loop.hpp"
#include "simulation/input_limits.hpp"
#include "simulation/simulate.hpp"
#include "simulation/summary.hpp"

#if !defined(LAWGEN_JIT_LAWGEN_FROM_BUILD) || !defined(LAWGEN_JIT_SOURCE_FROM_BUILD)
#error "LAWGEN_JIT_LAWGEN_FROM_BUILD and LAWGEN_JIT_SOURCE_FROM_BUILD must be defined by the build"
#endif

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
    diverged             a state or input became non-finite (NaN, inf) or |x| exceeded --divergence-bound
    step_size_too_small  dopri5's step collapsed (the loop is not smooth or not finite there)
    step_limit           --max-steps accepted steps were used up
    stalled              dopri5 made almost no progress, as on a sign-switching law: {stall_window} attempts
                         advanced less than {stall_fraction} of the run's duration (or sample period) each,
                         {collapse} of an earlier window's pace or less while the state's norm grew less than
                         {growth}-fold
  verdict: what became of the run, in the words lawrun uses too: converged, converged after a full
  roll (at rest with an angle state at a nonzero multiple of 2 pi), bounded without converging,
  tumbling (an angle off (-pi/2, pi/2) in the last quarter of the run, or turning a full turn
  there), diverged, integrator stalled (any of the last three terminations). Angle states are the
  plant's coordinates its dynamics see only through sin and cos (theta of pvtol).
  A run that ends early stops where it ended: the summary and the CSV (every row up to that
  time, and a last row there) are written in full. The CSV may have at most {max_rows} rows
  (--t-end / --output-dt). Its header row names the columns bare (t, p, v, ...); --json gives
  each column's unit ("columns": [{{"name": "t", "unit": "s"}}, ...]) and the parameters' units
  ("parameter_units"), as the spec declares them ("" where it gives none).

Laws from a spec (--spec FILE):
  lawsim runs lawgen on FILE, compiles the generated laws into a shared object with the C++
  compiler ($CXX, else {build_cxx} if it exists, else c++ from $PATH) and loads it; --law then
  names one of the spec's laws, and everything else is as for a built-in law. The result is
  cached in --cache-dir (default $XDG_CACHE_HOME/lawgen, else ~/.cache/lawgen), keyed by what
  lawgen generated and the compiler: lawgen runs every time, the compiler only when that changed.
  stderr says "compiled" or "cached". lawgen is the one beside lawsim (or --lawgen FILE). A cache
  folder or entry that is not yours or is writable by others is refused.

Exit status (the same convention for lawgen, lawsim and lawrun):
  0 the run completed; 1 it ended early (diverged, step_size_too_small, step_limit or stalled; the output
  is written); 2 bad input (nothing is run and no file is created or changed); 4 the output could
  not be written.)";

// A run that ended before --t-end (see kFooter).
constexpr int kExitEndedEarly = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitWriteFailed = 4;

using namespace lawsim_cli;

using lawsim::BoundLaw;
using lawsim::BoundPlant;

// One run; output rows go to `sink` (see lawsim::simulate) when one is given.
template <class... Sink>
lawsim::Summary run_once(const Request& r, Sink&&... sink) {
  const gen::LawInfo& law = *r.law;
  const lawsim::LoopDims dims{law.plant->num_states, law.plant->num_inputs, law.num_ctrl_states};
  lawsim::SaturatedPlant plant(BoundPlant{law.plant->rhs, r.plant_params.data()}, dims.inputs, r.sim.limits);
  lawsim::ClosedLoop loop(dims, plant, BoundLaw{law.eval, r.law_params.data()});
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
  lawsim::CsvWriter csv(file->stream(), lawsim::law_trajectory_columns(law));
  Eigen::VectorXd monitors(law.num_monitors);
  const auto sink = [&](double t, const auto& x, const auto& u, const auto& c) {
    if (law.num_monitors > 0) law.monitors(x.data(), c.data(), r.law_params.data(), monitors.data());
    csv.row(t, {x, u, c, monitors});
  };
  lawsim::Summary summary = run_once(r, sink);
  file->commit();
  return summary;
}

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

// The laws of --spec, generated, compiled (unless cached) and loaded, and the line that says which
// (printed once the rest of the command line is found good, so that bad input stays one line).
LawList load_spec_laws(const CommandLine& cl, const char* argv0, std::string& note) {
  lawgen_jit::LoadOptions options;
  options.spec = cl.spec;
  options.cache_dir = cl.cache_dir;
  options.lawgen = cl.lawgen;
  options.resources = lawgen_jit::find_jit_resources(lawsim::executable_path(argv0), LAWGEN_JIT_LAWGEN_FROM_BUILD,
                                                     LAWGEN_JIT_SOURCE_FROM_BUILD);
  lawgen_jit::LoadedRegistry loaded;
  try {
    loaded = lawgen_jit::load_spec(options);
  } catch (const lawgen_jit::JitError& e) {
    throw UsageError(e.what());
  }
  note = fmt::format("lawsim: {}\n", loaded.describe(cl.spec));
  return loaded.laws;
}

int run(int argc, char** argv) {
  CommandLine cl;
  CLI::App app("Simulates a generated control law in closed loop with its plant.", "lawsim");
  app.footer(fmt::format(kFooter, fmt::arg("build_cxx", lawgen_jit::build_compiler()), fmt::arg("max_rows", lawsim::kMaxTrajectoryRows),
                         fmt::arg("stall_window", lawsim::kStallWindow), fmt::arg("stall_fraction", lawsim::kStallStepFraction),
                         fmt::arg("collapse", lawsim::kStallCollapse), fmt::arg("growth", lawsim::kStallGrowth)));
  app.set_version_flag("--version", LAWGEN_VERSION);
  app.add_flag("--list-laws", cl.list_laws, "List the laws: name, plant, dimensions, title");
  app.add_option("--law", cl.law, "The law to simulate, as <plant>.<law>")->type_name("NAME");
  auto* spec = app.add_option("--spec", cl.spec, "Take the laws from this lawgen spec, compiled at run time (see Laws from a spec)")
                   ->type_name("FILE");
  app.add_option("--cache-dir", cl.cache_dir, "Where --spec caches its compiled laws")->type_name("DIR")->needs(spec);
  app.add_option("--lawgen", cl.lawgen, "The lawgen that --spec runs (default: the one beside lawsim)")
      ->type_name("FILE")
      ->needs(spec);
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
  app.add_option("--divergence-bound", cl.divergence_bound,
                 "Diverged when |x| exceeds this (lawrun's scenarios.toml uses 1e4)")
      ->type_name("B")
      ->capture_default_str();
  auto* csv = app.add_option("--csv", cl.csv, "Write the trajectory: t, states, inputs, controller states, monitors")
                  ->type_name("FILE");
  app.add_flag("--json", cl.json, "Print the summary as JSON instead of text");
  app.add_flag("--no-limits", cl.no_limits, "Do not saturate the plant's inputs to its actuator limits");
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

  std::string spec_note;
  const LawList laws =
      cl.spec.empty() ? LawList(gen::kLaws.begin(), gen::kLaws.end()) : load_spec_laws(cl, argv[0], spec_note);
  if (cl.list_laws) {
    fmt::print(stderr, "{}", spec_note);
    list_laws(laws);
    return 0;
  }
  const Request r = check(cl, laws);
  fmt::print(stderr, "{}", spec_note);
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

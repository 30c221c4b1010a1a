// lawrun's scenario file: which laws to run from which initial condition, over which parameter
// sweep, by which methods, under which perturbations (parameter mismatch, disturbance, input
// bias); which grids of initial states estimate a region of attraction; what the robustness
// section of the report compares (examples/pvtol/scenarios.toml documents the format).
//
// Parsing checks everything against the generated registry (with the laws of the spec the file
// may name, loaded first) before anything runs: unknown keys, unknown laws or plants, initial
// conditions of the wrong length, non-finite numbers, parameters no law has. Every problem is a
// ScenarioError naming the file, the line and the dotted key, so that a bad file is rejected with
// one clear message and no output.
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lawrun/scenario/limits.hpp"
#include "law_table.hpp"
#include "simulation/simulate.hpp"

namespace lawrun {

namespace gen = lawgen_generated;

// Bad input (scenario file, derivation report, templates): the message is complete and names
// its source; lawrun exits with status 2 before writing anything.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The whole of an input file, a regular file of at most `max_bytes`. Throws InputError "<path>:
// cannot read <what>".
std::string read_input_file(const std::string& path, const std::string& what,
                            std::uintmax_t max_bytes = limits::kMaxInputBytes);

// The plants, laws and design maps a scenario file may name: views of a generated registry's
// lists, so that the tests can pass the real registry or a smaller one.
struct Registry {
  std::vector<const gen::PlantInfo*> plants;
  std::vector<const gen::LawInfo*> laws;
  std::vector<const gen::DesignMapInfo*> design_maps;

  const gen::PlantInfo* find_plant(std::string_view name) const;
  const gen::LawInfo* find_law(std::string_view name) const;
  // Whether some design map has `plant` as its design model (rather than as the true plant).
  bool is_design_model(const gen::PlantInfo& plant) const;
};

// The laws of the spec a scenario file names (key `spec`), loaded by the caller: lawrun's JIT
// loader (runtime/jit/loader.hpp), which generates, compiles and loads them.
struct LoadedSpec {
  Registry registry;
  std::string derivation_report;  // the derivation.json lawgen wrote for the spec
  std::string note;               // what lawrun prints once the whole file is found good
};
// Loads the spec at `path` (already resolved against the scenario file's folder). Throws
// InputError with the problem alone: the parser puts the file, line and key before it.
using SpecLoader = std::function<LoadedSpec(const std::string& path)>;

// The spec's registry with the built-in one: a spec's plant shadows the built-in plant of its
// name, with the built-in laws on it and the design maps that touch it, so that a spec edited
// from a shipped example runs instead of the compiled-in version.
Registry with_spec(const Registry& built_in, const Registry& spec);

// A generated list of names as strings (none when count is 0, where the list may be nullptr).
std::vector<std::string> names_of(const char* const* names, int count);
// "a, b, c", or the items with another separator.
std::string join(const std::vector<std::string>& items, const std::string& separator = ", ");

// A simulation method as the file spells it: "dopri5" or "sampled:HZ".
struct MethodSpec {
  lawsim::Method method = lawsim::Method::kDopri5;  // kDopri5 or kSampled
  double sample_rate = 0.0;                         // kSampled: samples per second

  std::string label() const;  // for people: "dopri5", "sampled 100 Hz"
  std::string token() const;  // for file names: "dopri5", "sampled100hz"
  bool operator==(const MethodSpec& other) const {
    return method == other.method && sample_rate == other.sample_rate;
  }
};

// Which of a plant's states play the parts the thesis' figures show; indices into its state.
struct PlantRoles {
  const gen::PlantInfo* plant = nullptr;
  std::array<int, 2> horizontal{};  // displacement, velocity
  std::array<int, 2> vertical{};
  std::array<int, 2> roll{};        // angle, rate; the angle is checked against (-pi/2, pi/2)
};

struct SweepAxis {
  std::string name;  // a parameter name, set in the plant's and the law's vectors alike
  std::vector<double> values;
};

// One combination of sweep values, in the order of the axes.
struct SweepPoint {
  std::vector<std::pair<std::string, double>> values;

  std::string label() const;  // "eps0.1_g1", a folder name; "nominal" without a sweep
  std::string text() const;   // "eps = 0.1, g = 1"; "nominal parameters" without a sweep
  bool operator==(const SweepPoint& other) const { return values == other.values; }
};

// d(t) = amplitude sin(frequency t), added to the derivative of one plant state.
struct DisturbanceSpec {
  std::string state;
  double amplitude = 0.0;
  double frequency = 0.0;  // rad per unit of time
  std::string description;
};

// A modelling error the law does not know of: the law's value of a plant parameter is `factor`
// times the plant's at each sweep point (law_scale = { eps = [0.8, 1.2] }). Each factor is one
// run beside the nominal one, in which the law's model is exact.
struct LawScale {
  std::string parameter;
  double factor = 1.0;

  std::string label() const;  // for people: "law eps = 0.8 × plant's"
  std::string token() const;  // for file names: "law-eps-x0.8"
  bool operator==(const LawScale& other) const { return parameter == other.parameter && factor == other.factor; }
};

// An unknown constant actuator offset: the plant receives u + value on input `input`, while the
// law and the recorded input are the law's command.
struct InputBiasSpec {
  std::string input;
  double value = 0.0;
  std::string description;
};

struct Scenario {
  std::string name;     // [A-Za-z0-9_-]+, a folder name
  std::string title;
  // Both optional: a scenario of one's own plant reproduces no figure and needs no derivation report.
  std::optional<std::string> figures;  // the thesis' figures it reproduces, e.g. "4.16-4.17"
  std::optional<std::string> design;   // the thesis' section, e.g. "3.3"; keys the derivation report's summary
  std::string notes;    // how the initial condition was read, what the thesis leaves open
  const gen::PlantInfo* ic_plant = nullptr;  // the plant in whose coordinates `ic` is given
  std::vector<double> ic;
  std::vector<const gen::LawInfo*> laws;
  std::vector<std::string> absent_laws;  // optional laws this registry does not have
  std::vector<MethodSpec> methods;
  MethodSpec plot_method;
  double duration = 0.0;
  std::optional<DisturbanceSpec> disturbance;
  std::optional<InputBiasSpec> input_bias;
  std::vector<LawScale> law_scales;  // in file order; each is a run beside the nominal one

  // The law models of each (law, method, point): nullopt (exact) first, then law_scales.
  std::vector<std::optional<LawScale>> law_models() const;
};

// One state of a region's grid: `count` equally spaced values from `from` to `to`.
struct GridAxis {
  std::string state;
  int index = 0;  // into the state of the region's ic plant
  double from = 0.0;
  double to = 0.0;
  int count = 1;

  std::vector<double> values() const;
};

// A region-of-attraction estimate ([[region]]): every law started from every point of a grid
// over three initial states (the others as in `ic`), by one method, at the listed sweep points.
struct Region {
  std::string name;  // [A-Za-z0-9_-]+, a folder name
  std::string title;
  std::string notes;
  const gen::PlantInfo* ic_plant = nullptr;
  std::vector<double> ic;          // the states off the grid; all 0 unless given
  std::array<GridAxis, 3> axes{};  // the first varies slowest; the picture has a panel per value of the third
  std::vector<const gen::LawInfo*> laws;
  std::vector<std::string> absent_laws;
  MethodSpec method;
  double duration = 0.0;
  std::vector<SweepPoint> points;

  std::size_t grid_size() const;
};

// What the report's robustness section compares: the runs of these scenarios, per law, at these
// sweep points ([robustness]).
struct RobustnessSpec {
  std::vector<std::string> scenarios;  // names of the file's scenarios
  std::vector<SweepPoint> points;
};

struct RunSettings {
  double duration = 20.0;
  double output_dt = 0.01;
  double rtol = 1e-8;
  double atol = 1e-10;
  long max_steps = 1'000'000;
  double settle_threshold = 1e-3;
  double divergence_bound = 1e4;
};

struct ScenarioFile {
  std::string path;
  // Key `spec`: the spec whose laws the file's names are resolved against, beside the built-in ones
  // (path as resolved: relative to the file's folder), and what loading it gave.
  std::optional<std::string> spec;
  std::optional<LoadedSpec> spec_laws;
  Registry registry;  // what the file's names were resolved against (and plan_runs must be given)
  RunSettings run;
  std::vector<SweepAxis> sweep;
  std::vector<SweepPoint> plot_points;
  std::vector<PlantRoles> plants;
  std::vector<Scenario> scenarios;
  std::vector<Region> regions;
  std::optional<RobustnessSpec> robustness;

  // Every combination of the sweep's values, the first axis varying slowest.
  std::vector<SweepPoint> sweep_points() const;
  // Whether some scenario names a design, whose derivation summary the report then quotes.
  bool names_designs() const;
  // The roles of a plant that some scenario's or region's law runs on (parsing guarantees they
  // exist).
  const PlantRoles& roles(const gen::PlantInfo& plant) const;
};

// Reads and checks a scenario file against `registry`, or with a `spec` key against what
// `load_spec` loads with_spec() it (without a loader, a `spec` key is an error). Throws InputError.
ScenarioFile parse_scenario_file(const std::string& path, const Registry& registry, const SpecLoader& load_spec = {});
// The same for text already read; `path` is used in messages and to resolve `spec`.
ScenarioFile parse_scenario_text(std::string_view text, const std::string& path, const Registry& registry,
                                 const SpecLoader& load_spec = {});

}  // namespace lawrun

#include "lawrun/scenario/scenario.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <set>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "lawrun/scenario/scenario_parse.hpp"
#include "output/csv.hpp"

namespace lawrun {

namespace fs = std::filesystem;

std::string read_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; regular files ignore it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(fmt::format("{}: cannot read {}: {}", path, what, std::strerror(errno)));
  const auto fail = [&](const std::string& problem) {
    ::close(fd);
    throw InputError(fmt::format("{}: cannot read {}: {}", path, what, problem));
  };
  struct stat info {};
  if (::fstat(fd, &info) != 0) fail(std::strerror(errno));
  // A folder, a device (/dev/zero, a terminal) or a pipe has no size to check, or none at all.
  if (!S_ISREG(info.st_mode)) fail("not a regular file");
  if (static_cast<std::uintmax_t>(info.st_size) > max_bytes) {
    fail(fmt::format("{} bytes, more than the {} an input may have", info.st_size, max_bytes));
  }
  // The file may grow while it is read: never more than the limit.
  std::string text(static_cast<std::size_t>(info.st_size) + 1, '\0');
  std::size_t size = 0;
  while (size < text.size()) {
    const ssize_t got = ::read(fd, text.data() + size, text.size() - size);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) fail(std::strerror(errno));
    if (got == 0) break;
    size += static_cast<std::size_t>(got);
    if (size == text.size() && size <= max_bytes) text.resize(std::min<std::uintmax_t>(2 * size, max_bytes + 1));
  }
  if (size > max_bytes) fail(fmt::format("more than the {} bytes an input may have", max_bytes));
  ::close(fd);
  text.resize(size);
  return text;
}

std::vector<std::string> names_of(const char* const* names, int count) {
  return count > 0 ? std::vector<std::string>(names, names + count) : std::vector<std::string>();
}

std::string join(const std::vector<std::string>& items, const std::string& separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i == 0 ? "" : separator) + items[i];
  return text;
}

const gen::PlantInfo* Registry::find_plant(std::string_view name) const {
  for (const auto* plant : plants) {
    if (name == plant->name) return plant;
  }
  return nullptr;
}

const gen::LawInfo* Registry::find_law(std::string_view name) const {
  for (const auto* law : laws) {
    if (name == law->name) return law;
  }
  return nullptr;
}

bool Registry::is_design_model(const gen::PlantInfo& plant) const {
  return std::any_of(design_maps.begin(), design_maps.end(),
                     [&](const gen::DesignMapInfo* map) { return map->law->plant == &plant; });
}

Registry with_spec(const Registry& built_in, const Registry& spec) {
  const auto kept = [&](const gen::PlantInfo* plant) { return spec.find_plant(plant->name) == nullptr; };
  Registry both = spec;
  std::copy_if(built_in.plants.begin(), built_in.plants.end(), std::back_inserter(both.plants), kept);
  std::copy_if(built_in.laws.begin(), built_in.laws.end(), std::back_inserter(both.laws),
               [&](const gen::LawInfo* law) { return kept(law->plant); });
  std::copy_if(built_in.design_maps.begin(), built_in.design_maps.end(), std::back_inserter(both.design_maps),
               [&](const gen::DesignMapInfo* map) { return kept(map->law->plant) && kept(map->true_plant); });
  return both;
}

std::string MethodSpec::label() const {
  return method == lawsim::Method::kSampled ? fmt::format("sampled {} Hz", sample_rate) : "dopri5";
}

std::string MethodSpec::token() const {
  return method == lawsim::Method::kSampled ? fmt::format("sampled{}hz", sample_rate) : "dopri5";
}

std::string SweepPoint::label() const {
  std::string label;
  for (const auto& [name, value] : values) label += fmt::format("{}{}{}", label.empty() ? "" : "_", name, value);
  return label.empty() ? "nominal" : label;
}

std::string SweepPoint::text() const {
  std::string text;
  for (const auto& [name, value] : values) text += fmt::format("{}{} = {}", text.empty() ? "" : ", ", name, value);
  return text.empty() ? "nominal parameters" : text;
}

std::vector<SweepPoint> ScenarioFile::sweep_points() const {
  std::vector<SweepPoint> points{SweepPoint{}};
  for (const auto& axis : sweep) {
    std::vector<SweepPoint> next;
    for (const auto& point : points) {
      for (const double value : axis.values) {
        SweepPoint extended = point;
        extended.values.emplace_back(axis.name, value);
        next.push_back(std::move(extended));
      }
    }
    points = std::move(next);
  }
  return points;
}

std::string LawScale::label() const { return fmt::format("law {} = {} × plant's", parameter, factor); }

std::string LawScale::token() const { return fmt::format("law-{}-x{}", parameter, factor); }

std::vector<std::optional<LawScale>> Scenario::law_models() const {
  std::vector<std::optional<LawScale>> models{std::nullopt};
  models.insert(models.end(), law_scales.begin(), law_scales.end());
  return models;
}

std::vector<double> GridAxis::values() const {
  std::vector<double> values;
  for (int i = 0; i < count; ++i) {
    // The ends exactly as written; count == 1 is the single value `from` (== to).
    values.push_back(count == 1 || i == 0 ? from : i == count - 1 ? to : from + (to - from) * i / (count - 1));
  }
  return values;
}

std::size_t Region::grid_size() const {
  std::size_t size = 1;
  for (const auto& axis : axes) size *= static_cast<std::size_t>(axis.count);
  return size;
}

bool ScenarioFile::names_designs() const {
  return std::any_of(scenarios.begin(), scenarios.end(), [](const Scenario& s) { return s.design.has_value(); });
}

const PlantRoles& ScenarioFile::roles(const gen::PlantInfo& plant) const {
  const auto it = std::find_if(plants.begin(), plants.end(), [&](const PlantRoles& r) { return r.plant == &plant; });
  if (it == plants.end()) throw std::logic_error(fmt::format("no roles for plant '{}'", plant.name));
  return *it;
}

namespace {

RunSettings parse_run(Table& t) {
  RunSettings run;
  const auto positive = [&](const std::string& key, double fallback) {
    const double value = t.number_or(key, fallback);
    if (!(value > 0.0)) t.fail(key, fmt::format("must be positive, got {}", value));
    return value;
  };
  run.duration = positive("duration", run.duration);
  run.output_dt = positive("output_dt", run.output_dt);
  run.rtol = positive("rtol", run.rtol);
  run.atol = positive("atol", run.atol);
  run.max_steps = t.integer_or("max_steps", run.max_steps);
  if (run.max_steps <= 0 || run.max_steps > limits::kMaxStepsPerRun) {
    t.fail("max_steps", fmt::format("expected 1 to {}, got {}", limits::kMaxStepsPerRun, run.max_steps));
  }
  run.settle_threshold = positive("settle_threshold", run.settle_threshold);
  run.divergence_bound = positive("divergence_bound", run.divergence_bound);
  t.finish();
  return run;
}

PlantRoles parse_roles(Table& t, const gen::PlantInfo& plant) {
  const auto states = names_of(plant.state_names, plant.num_states);
  const auto pair = [&](const std::string& key) {
    const auto names = t.strings(key);
    if (names.size() != 2) t.fail(key, fmt::format("expected 2 state names (position and rate), got {}", names.size()));
    std::array<int, 2> indices{};
    for (std::size_t i = 0; i < 2; ++i) {
      const auto it = std::find(states.begin(), states.end(), names[i]);
      if (it == states.end()) {
        t.fail(key, fmt::format("plant '{}' has no state '{}' (it has: {})", plant.name, names[i], join(states)));
      }
      indices[i] = static_cast<int>(it - states.begin());
    }
    return indices;
  };
  PlantRoles roles{&plant, pair("horizontal"), pair("vertical"), pair("roll")};
  t.finish();
  return roles;
}

// Checks that the plant of every law has a state or input (`what`) called `name`.
void require_in_every_plant(Table& t, const std::string& key, const std::string& name, const Scenario& s,
                            const std::string& what) {
  for (const auto* law : s.laws) {
    const gen::PlantInfo& plant = *law->plant;
    const auto names = what == "state" ? names_of(plant.state_names, plant.num_states)
                                       : names_of(plant.input_names, plant.num_inputs);
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      t.fail(key, fmt::format("plant '{}' of law '{}' has no {} '{}' (it has: {})", plant.name, law->name, what,
                              name, join(names)));
    }
  }
}

DisturbanceSpec parse_disturbance(Table& t, const Scenario& s) {
  DisturbanceSpec d;
  d.state = t.string("state");
  d.amplitude = t.number("amplitude");
  d.frequency = t.number("frequency");
  d.description = t.string("description");
  require_in_every_plant(t, "state", d.state, s, "state");
  t.finish();
  return d;
}

InputBiasSpec parse_input_bias(Table& t, const Scenario& s) {
  InputBiasSpec b;
  b.input = t.string("input");
  b.value = t.number("value");
  b.description = t.string("description");
  require_in_every_plant(t, "input", b.input, s, "input");
  t.finish();
  return b;
}

// law_scale = { eps = [0.8, 1.2] }: every law must have the parameter, and so must its plant,
// whose value at the sweep point the factor multiplies.
std::vector<LawScale> parse_law_scale(Table& t, const Scenario& s) {
  std::vector<LawScale> scales;
  for (const auto& name : t.keys()) {
    const bool known = std::any_of(s.laws.begin(), s.laws.end(), [&](const gen::LawInfo* law) {
      const auto params = names_of(law->param_names, law->num_params);
      return std::count(params.begin(), params.end(), name) > 0;
    });
    if (!known) t.fail(name, fmt::format("unknown parameter '{}': no law of the scenario has it", name));
    for (const auto* law : s.laws) {
      const auto params = names_of(law->param_names, law->num_params);
      const auto plant_params = names_of(law->plant->param_names, law->plant->num_params);
      if (std::count(params.begin(), params.end(), name) == 0 ||
          std::count(plant_params.begin(), plant_params.end(), name) == 0) {
        t.fail(name, fmt::format("law '{}' has no parameter '{}' of its plant '{}' to scale (the plant's "
                                 "parameters: {})",
                                 law->name, name, law->plant->name,
                                 plant_params.empty() ? std::string("none") : join(plant_params)));
      }
    }
    const auto factors = t.numbers(name);
    if (factors.empty()) t.fail(name, "expected a non-empty array of factors");
    for (const double factor : factors) {
      if (!(factor > 0.0)) t.fail(name, fmt::format("a factor must be positive, got {}", factor));
      // Factor 1 is the nominal run, which every scenario has anyway.
      if (factor == 1.0) t.fail(name, "factor 1 is the nominal run, which always runs");
      const LawScale scale{name, factor};
      if (std::find(scales.begin(), scales.end(), scale) != scales.end()) {
        t.fail(name, fmt::format("factor {} is listed twice", factor));
      }
      scales.push_back(scale);
    }
  }
  if (scales.empty()) t.fail("expected at least one parameter");
  t.finish();
  return scales;
}

class Parser {
 public:
  Parser(const std::string& path, const Registry& registry, const SpecLoader& load_spec)
      : registry_(registry), load_spec_(load_spec) {
    file_.path = path;
  }

  ScenarioFile parse(const toml::table& root) {
    Table top(root, file_.path, "");
    // First: every name below is resolved against the spec's laws too.
    if (top.has("spec")) parse_spec(top);
    if (auto run = top.optional_table("run")) file_.run = parse_run(*run);
    if (auto sweep = top.optional_table("sweep")) parse_sweep(*sweep);
    Table plants = top.table("plants");
    for (const auto& name : plants.keys()) {
      const gen::PlantInfo* plant = registry_.find_plant(name);
      if (plant == nullptr) plants.fail(name, fmt::format("unknown plant '{}'", name));
      Table roles = plants.table(name);
      file_.plants.push_back(parse_roles(roles, *plant));
    }
    for (auto& scenario : top.tables("scenario")) parse_scenario(scenario);
    if (file_.scenarios.empty()) top.fail("scenario", "expected at least one scenario");
    if (top.has("region")) {
      for (auto& region : top.tables("region")) file_.regions.push_back(parse_region(region, file_, registry_));
    }
    check_sweep_names(top);
    check_totals(top);
    parse_plots(top);
    if (auto robustness = top.optional_table("robustness")) parse_robustness(*robustness);
    top.finish();
    file_.registry = registry_;
    return std::move(file_);
  }

 private:
  // Key `spec`: a path relative to the scenario file's folder, like any key that names a file.
  void parse_spec(Table& top) {
    const fs::path written = top.string("spec");
    if (written.empty()) top.fail("spec", "expected the path of a lawgen spec");
    if (!load_spec_) top.fail("spec", "this program cannot load specs (lawrun can)");
    const std::string path = (written.is_absolute() ? written : fs::path(file_.path).parent_path() / written).string();
    try {
      file_.spec_laws = load_spec_(path);
    } catch (const InputError& e) {
      top.fail("spec", e.what());
    }
    file_.spec = path;
    registry_ = with_spec(registry_, file_.spec_laws->registry);
  }

  void parse_sweep(Table& t) {
    std::size_t points = 1;
    for (const auto& name : t.keys()) {
      SweepAxis axis{name, t.numbers(name)};
      const std::set<double> distinct(axis.values.begin(), axis.values.end());
      if (axis.values.empty() || distinct.size() != axis.values.size()) {
        t.fail(name, "expected a non-empty array of distinct numbers");
      }
      // Checked axis by axis, before sweep_points() builds them all.
      points *= axis.values.size();
      if (points > limits::kMaxSweepPoints) {
        t.fail(name, fmt::format("the sweep has more than {} points", limits::kMaxSweepPoints));
      }
      file_.sweep.push_back(std::move(axis));
    }
    for (const auto& point : file_.sweep_points()) {
      if (point.label().size() > limits::kMaxPointLabelLength) {
        t.fail(fmt::format("the folder name of sweep point {} would be longer than {} characters", point.text(),
                           limits::kMaxPointLabelLength));
      }
    }
    t.finish();
  }

  // What the whole file asks for, before plan_runs() and plan_regions() build it: the
  // simulations, and the output rows of the scenarios' runs.
  void check_totals(Table& top) const {
    const double points = static_cast<double>(file_.sweep_points().size());
    double runs = 0.0;
    double rows = 0.0;
    for (const auto& s : file_.scenarios) {
      const double n = points * static_cast<double>(s.laws.size() * s.methods.size() * s.law_models().size());
      runs += n;
      rows += n * (std::floor(s.duration / file_.run.output_dt) + 1.0);
    }
    for (const auto& r : file_.regions) {
      runs += static_cast<double>(r.points.size() * r.laws.size() * r.grid_size());
    }
    if (runs > static_cast<double>(limits::kMaxRuns)) {
      top.fail(fmt::format("{:.0f} simulations (runs and region grid points), more than {}", runs, limits::kMaxRuns));
    }
    if (rows > limits::kMaxRowsTotal) {
      top.fail(fmt::format("{:.0f} output rows in all (durations / [run] output_dt), more than {:.0f}", rows,
                           limits::kMaxRowsTotal));
    }
  }

  // Every swept parameter must exist in the plant or the law of some run, or the sweep would
  // silently repeat identical runs.
  void check_sweep_names(Table& top) {
    std::vector<const gen::LawInfo*> laws;
    for (const auto& scenario : file_.scenarios) laws.insert(laws.end(), scenario.laws.begin(), scenario.laws.end());
    for (const auto& region : file_.regions) laws.insert(laws.end(), region.laws.begin(), region.laws.end());
    for (const auto& axis : file_.sweep) {
      const bool found = std::any_of(laws.begin(), laws.end(), [&](const gen::LawInfo* law) {
        const auto params = names_of(law->param_names, law->num_params);
        const auto plant_params = names_of(law->plant->param_names, law->plant->num_params);
        return std::count(params.begin(), params.end(), axis.name) > 0 ||
               std::count(plant_params.begin(), plant_params.end(), axis.name) > 0;
      });
      if (!found) {
        Table sweep = top.table("sweep");
        sweep.fail(axis.name, fmt::format("no plant or law of the scenarios has a parameter '{}'", axis.name));
      }
    }
  }

  void parse_plots(Table& top) {
    auto plots = top.optional_table("plots");
    if (!plots) {
      file_.plot_points.push_back(file_.sweep_points().front());
      return;
    }
    file_.plot_points = parse_points(*plots, "points", file_);
    plots->finish();
  }

  void parse_robustness(Table& t) {
    RobustnessSpec spec;
    for (const auto& name : t.strings("scenarios")) {
      const bool defined = std::any_of(file_.scenarios.begin(), file_.scenarios.end(),
                                       [&](const Scenario& s) { return s.name == name; });
      if (!defined) t.fail("scenarios", fmt::format("no scenario is named '{}'", name));
      if (std::count(spec.scenarios.begin(), spec.scenarios.end(), name) > 0) {
        t.fail("scenarios", fmt::format("scenario '{}' is listed twice", name));
      }
      spec.scenarios.push_back(name);
    }
    if (spec.scenarios.empty()) t.fail("scenarios", "expected at least one scenario");
    spec.points = t.has("points") ? parse_points(t, "points", file_) : file_.sweep_points();
    t.finish();
    file_.robustness = std::move(spec);
  }

  void parse_scenario(Table& t) {
    Scenario s;
    std::vector<std::string> taken;
    for (const auto& other : file_.scenarios) taken.push_back(other.name);
    s.name = parse_name(t, taken, "scenario");
    s.title = t.string("title");
    s.figures = t.optional_string("figures");
    s.design = t.optional_string("design");
    s.notes = t.optional_string("notes").value_or("");
    s.ic_plant = &parse_ic_plant(t, registry_);
    s.ic = parse_ic(t, *s.ic_plant);

    auto laws = parse_laws(t, file_, registry_, *s.ic_plant);
    s.laws = std::move(laws.laws);
    s.absent_laws = std::move(laws.absent);
    const auto method_texts = t.has("methods") ? t.strings("methods") : std::vector<std::string>{"dopri5"};
    for (const auto& text : method_texts) {
      const MethodSpec method = parse_method(t, "methods", text);
      if (std::find(s.methods.begin(), s.methods.end(), method) != s.methods.end()) {
        t.fail("methods", fmt::format("\"{}\" is listed twice", text));
      }
      s.methods.push_back(method);
    }
    if (s.methods.empty()) t.fail("methods", "expected at least one method");
    s.plot_method = t.has("plot_method") ? parse_method(t, "plot_method", t.string("plot_method")) : s.methods.front();
    if (std::find(s.methods.begin(), s.methods.end(), s.plot_method) == s.methods.end()) {
      t.fail("plot_method", "must be one of the scenario's methods");
    }

    s.duration = parse_duration(t, file_.run);
    // Output rows are spaced output_dt apart; this bounds each CSV file (lawsim's cap, shared).
    if (lawsim::exceeds_row_cap(s.duration, file_.run.output_dt)) {
      const std::string problem = fmt::format("duration {} / [run] output_dt {} gives more than {} rows per run",
                                              s.duration, file_.run.output_dt, lawsim::kMaxTrajectoryRows);
      if (t.has("duration")) t.fail("duration", problem);
      t.fail(problem);
    }
    if (auto d = t.optional_table("disturbance")) s.disturbance = parse_disturbance(*d, s);
    if (auto b = t.optional_table("input_bias")) s.input_bias = parse_input_bias(*b, s);
    if (auto scale = t.optional_table("law_scale")) s.law_scales = parse_law_scale(*scale, s);
    t.finish();
    file_.scenarios.push_back(std::move(s));
  }

  Registry registry_;  // the caller's, with the spec's once `spec` is read
  const SpecLoader& load_spec_;
  ScenarioFile file_;
};

}  // namespace

ScenarioFile parse_scenario_text(std::string_view text, const std::string& path, const Registry& registry,
                                 const SpecLoader& load_spec) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}:{}: {}", path, e.source().begin.line, e.source().begin.column, e.description()));
  }
  return Parser(path, registry, load_spec).parse(root);
}

ScenarioFile parse_scenario_file(const std::string& path, const Registry& registry, const SpecLoader& load_spec) {
  return parse_scenario_text(read_input_file(path, "the scenario file"), path, registry, load_spec);
}

}  // namespace lawrun

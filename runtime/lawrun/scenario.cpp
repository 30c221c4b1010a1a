#include "lawrun/scenario.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace lawrun {

std::string read_input_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot read {}", path, what));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> names_of(const char* const* names, int count) {
  return count > 0 ? std::vector<std::string>(names, names + count) : std::vector<std::string>();
}

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const auto& item : items) text += (text.empty() ? "" : ", ") + item;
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

const PlantRoles& ScenarioFile::roles(const gen::PlantInfo& plant) const {
  const auto it = std::find_if(plants.begin(), plants.end(), [&](const PlantRoles& r) { return r.plant == &plant; });
  if (it == plants.end()) throw std::logic_error(fmt::format("no roles for plant '{}'", plant.name));
  return *it;
}

namespace {

// A checked view of one TOML table: every accessor marks its key as understood, and finish()
// rejects any other key, so that a misspelt key is an error rather than silently ignored.
class Table {
 public:
  Table(const toml::table& table, const std::string& file, std::string path)
      : table_(&table), file_(&file), path_(std::move(path)) {}

  bool has(const std::string& key) const { return table_->contains(key); }

  std::string string(const std::string& key) {
    const auto value = require(key).value<std::string>();
    if (!value) fail(key, "expected a string");
    return *value;
  }

  std::optional<std::string> optional_string(const std::string& key) {
    return has(key) ? std::optional<std::string>(string(key)) : std::nullopt;
  }

  double number(const std::string& key) { return finite_number(require(key), path(key)); }

  double number_or(const std::string& key, double fallback) { return has(key) ? number(key) : fallback; }

  long integer_or(const std::string& key, long fallback) {
    if (!has(key)) return fallback;
    const toml::node& node = require(key);
    if (!node.is_integer()) fail(key, "expected an integer");
    return static_cast<long>(*node.value<int64_t>());
  }

  std::vector<double> numbers(const std::string& key) {
    std::vector<double> values;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      values.push_back(finite_number(*items.get(i), fmt::format("{}[{}]", path(key), i)));
    }
    return values;
  }

  std::vector<std::string> strings(const std::string& key) {
    std::vector<std::string> values;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto value = items.get(i)->value<std::string>();
      if (!value) fail_at(*items.get(i), fmt::format("{}[{}]", path(key), i), "expected a string");
      values.push_back(*value);
    }
    return values;
  }

  Table table(const std::string& key) {
    const toml::node& node = require(key);
    if (!node.is_table()) fail(key, "expected a table");
    return Table(*node.as_table(), *file_, path(key));
  }

  std::optional<Table> optional_table(const std::string& key) {
    return has(key) ? std::optional<Table>(table(key)) : std::nullopt;
  }

  // An array of tables, [[key]] or [{...}, ...].
  std::vector<Table> tables(const std::string& key) {
    std::vector<Table> result;
    const toml::array& items = array(key);
    for (std::size_t i = 0; i < items.size(); ++i) {
      const std::string item_path = fmt::format("{}[{}]", path(key), i);
      if (!items.get(i)->is_table()) fail_at(*items.get(i), item_path, "expected a table");
      result.emplace_back(*items.get(i)->as_table(), *file_, item_path);
    }
    return result;
  }

  // The keys in the order they appear in the file (toml++ keeps them sorted by name); all are
  // marked as understood.
  std::vector<std::string> keys() {
    std::vector<std::pair<toml::source_position, std::string>> keyed;
    for (const auto& [key, node] : *table_) keyed.emplace_back(key.source().begin, std::string(key.str()));
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::string> names;
    for (auto& entry : keyed) {
      seen_.insert(entry.second);
      names.push_back(std::move(entry.second));
    }
    return names;
  }

  void finish() const {
    for (const auto& [key, node] : *table_) {
      if (seen_.count(std::string(key.str())) == 0) fail_at(node, path(std::string(key.str())), "unknown key");
    }
  }

  // At the key's value, or at the table when the key is absent.
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    const toml::node* node = table_->get(key);
    fail_at(node != nullptr ? *node : *table_, path(key), problem);
  }

  [[noreturn]] void fail(const std::string& problem) const { fail_at(*table_, path_, problem); }

  std::string path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  const toml::node& require(const std::string& key) {
    const toml::node* node = table_->get(key);
    if (node == nullptr) fail(fmt::format("missing key '{}'", path(key)));
    seen_.insert(key);
    return *node;
  }

  const toml::array& array(const std::string& key) {
    const toml::node& node = require(key);
    if (!node.is_array()) fail(key, "expected an array");
    return *node.as_array();
  }

  double finite_number(const toml::node& node, const std::string& where) const {
    const auto value = node.is_number() ? node.value<double>() : std::nullopt;
    if (!value) fail_at(node, where, "expected a number");
    if (!std::isfinite(*value)) fail_at(node, where, fmt::format("expected a finite number, got {}", *value));
    return *value;
  }

  [[noreturn]] void fail_at(const toml::node& node, const std::string& where, const std::string& problem) const {
    const auto line = node.source().begin.line;
    const std::string at = line > 0 ? fmt::format("{}:{}", *file_, line) : *file_;
    throw InputError(where.empty() ? fmt::format("{}: {}", at, problem) : fmt::format("{}: {}: {}", at, where, problem));
  }

  const toml::table* table_;
  const std::string* file_;
  std::string path_;
  std::set<std::string> seen_;
};

MethodSpec parse_method(Table& t, const std::string& key, const std::string& text) {
  constexpr std::string_view kSampled = "sampled:";
  if (text == "dopri5") return MethodSpec{};
  if (text.rfind(kSampled, 0) == 0) {
    const std::string rate = text.substr(kSampled.size());
    char* end = nullptr;
    const double hz = std::strtod(rate.c_str(), &end);
    if (!rate.empty() && end == rate.c_str() + rate.size() && std::isfinite(hz) && hz > 0.0) {
      return MethodSpec{lawsim::Method::kSampled, hz};
    }
  }
  t.fail(key, fmt::format("expected \"dopri5\" or \"sampled:HZ\" with HZ > 0, got \"{}\"", text));
}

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
  if (run.max_steps <= 0) t.fail("max_steps", fmt::format("must be positive, got {}", run.max_steps));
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

// Whether a design map connects the two plants (either way round).
bool connected(const Registry& registry, const gen::PlantInfo& a, const gen::PlantInfo& b) {
  return std::any_of(registry.design_maps.begin(), registry.design_maps.end(), [&](const gen::DesignMapInfo* map) {
    return (map->law->plant == &a && map->true_plant == &b) || (map->law->plant == &b && map->true_plant == &a);
  });
}

class Parser {
 public:
  Parser(const std::string& path, const Registry& registry) : registry_(registry) { file_.path = path; }

  ScenarioFile parse(const toml::table& root) {
    Table top(root, file_.path, "");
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
    check_sweep_names(top);
    parse_plots(top);
    top.finish();
    return std::move(file_);
  }

 private:
  void parse_sweep(Table& t) {
    for (const auto& name : t.keys()) {
      SweepAxis axis{name, t.numbers(name)};
      const std::set<double> distinct(axis.values.begin(), axis.values.end());
      if (axis.values.empty() || distinct.size() != axis.values.size()) {
        t.fail(name, "expected a non-empty array of distinct numbers");
      }
      file_.sweep.push_back(std::move(axis));
    }
    t.finish();
  }

  // Every swept parameter must exist in the plant or the law of some run, or the sweep would
  // silently repeat identical runs.
  void check_sweep_names(Table& top) {
    for (const auto& axis : file_.sweep) {
      bool found = false;
      for (const auto& scenario : file_.scenarios) {
        for (const auto* law : scenario.laws) {
          const auto params = names_of(law->param_names, law->num_params);
          const auto plant_params = names_of(law->plant->param_names, law->plant->num_params);
          found = found || std::count(params.begin(), params.end(), axis.name) > 0 ||
                  std::count(plant_params.begin(), plant_params.end(), axis.name) > 0;
        }
      }
      if (!found) {
        Table sweep = top.table("sweep");
        sweep.fail(axis.name, fmt::format("no plant or law of the scenarios has a parameter '{}'", axis.name));
      }
    }
  }

  void parse_plots(Table& top) {
    const auto points = file_.sweep_points();
    auto plots = top.optional_table("plots");
    if (!plots) {
      file_.plot_points.push_back(points.front());
      return;
    }
    for (auto& entry : plots->tables("points")) {
      SweepPoint point;
      for (const auto& axis : file_.sweep) point.values.emplace_back(axis.name, entry.number(axis.name));
      entry.finish();
      if (std::find(points.begin(), points.end(), point) == points.end()) {
        entry.fail(fmt::format("{} is not a point of the sweep", point.text()));
      }
      file_.plot_points.push_back(std::move(point));
    }
    plots->finish();
  }

  void parse_scenario(Table& t) {
    Scenario s;
    s.name = t.string("name");
    const bool valid_name = !s.name.empty() && std::all_of(s.name.begin(), s.name.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
    });
    if (!valid_name) t.fail("name", fmt::format("'{}' is not a folder name ([A-Za-z0-9_-]+)", s.name));
    for (const auto& other : file_.scenarios) {
      if (other.name == s.name) t.fail("name", fmt::format("scenario '{}' is defined twice", s.name));
    }
    s.title = t.string("title");
    s.figures = t.string("figures");
    s.design = t.string("design");
    s.notes = t.optional_string("notes").value_or("");

    const std::string ic_plant = t.string("ic_coordinates");
    s.ic_plant = registry_.find_plant(ic_plant);
    if (s.ic_plant == nullptr) t.fail("ic_coordinates", fmt::format("unknown plant '{}'", ic_plant));
    s.ic = t.numbers("ic");
    if (static_cast<int>(s.ic.size()) != s.ic_plant->num_states) {
      t.fail("ic", fmt::format("expected {} values (the states of plant '{}': {}), got {}", s.ic_plant->num_states,
                               ic_plant, join(names_of(s.ic_plant->state_names, s.ic_plant->num_states)),
                               s.ic.size()));
    }

    parse_laws(t, s);
    s.methods.clear();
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

    s.duration = t.number_or("duration", file_.run.duration);
    if (!(s.duration > 0.0)) t.fail("duration", fmt::format("must be positive, got {}", s.duration));
    // Output rows are spaced output_dt apart; this bounds each CSV file at about 100 000 rows.
    if (s.duration / file_.run.output_dt > 1e5) {
      t.fail(t.has("duration") ? "duration" : "name",
             fmt::format("duration {} / output_dt {} gives more than 100000 rows per run", s.duration,
                         file_.run.output_dt));
    }
    if (auto d = t.optional_table("disturbance")) s.disturbance = parse_disturbance(*d, s);
    t.finish();
    file_.scenarios.push_back(std::move(s));
  }

  void parse_laws(Table& t, Scenario& s) {
    const auto add = [&](const std::string& key, const std::string& name) {
      const gen::LawInfo* law = registry_.find_law(name);
      if (law == nullptr) {
        std::vector<std::string> known;
        for (const auto* l : registry_.laws) known.emplace_back(l->name);
        t.fail(key, fmt::format("unknown law '{}' (known: {})", name, join(known)));
      }
      if (std::find(s.laws.begin(), s.laws.end(), law) != s.laws.end()) {
        t.fail(key, fmt::format("law '{}' is listed twice", name));
      }
      if (law->plant != s.ic_plant && !connected(registry_, *law->plant, *s.ic_plant)) {
        t.fail(key, fmt::format("law '{}' runs on plant '{}', and no design map connects it to plant '{}' of "
                                "the initial condition",
                                name, law->plant->name, s.ic_plant->name));
      }
      const bool has_roles = std::any_of(file_.plants.begin(), file_.plants.end(),
                                         [&](const PlantRoles& r) { return r.plant == law->plant; });
      if (!has_roles) t.fail(key, fmt::format("plant '{}' of law '{}' has no [plants.{}] table", law->plant->name, name, law->plant->name));
      s.laws.push_back(law);
    };
    for (const auto& name : t.strings("laws")) add("laws", name);
    if (t.has("optional_laws")) {
      for (const auto& name : t.strings("optional_laws")) {
        if (registry_.find_law(name) != nullptr) {
          add("optional_laws", name);
        } else {
          s.absent_laws.push_back(name);
        }
      }
    }
    if (s.laws.empty()) t.fail("laws", "expected at least one law");
  }

  DisturbanceSpec parse_disturbance(Table& t, const Scenario& s) {
    DisturbanceSpec d;
    d.state = t.string("state");
    d.amplitude = t.number("amplitude");
    d.frequency = t.number("frequency");
    d.description = t.string("description");
    for (const auto* law : s.laws) {
      const auto states = names_of(law->plant->state_names, law->plant->num_states);
      if (std::find(states.begin(), states.end(), d.state) == states.end()) {
        t.fail("state", fmt::format("plant '{}' of law '{}' has no state '{}' (it has: {})", law->plant->name,
                                    law->name, d.state, join(states)));
      }
    }
    t.finish();
    return d;
  }

  const Registry& registry_;
  ScenarioFile file_;
};

}  // namespace

ScenarioFile parse_scenario_text(std::string_view text, const std::string& path, const Registry& registry) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", path, e.source().begin.line, e.description()));
  }
  return Parser(path, registry).parse(root);
}

ScenarioFile parse_scenario_file(const std::string& path, const Registry& registry) {
  return parse_scenario_text(read_input_file(path, "the scenario file"), path, registry);
}

}  // namespace lawrun

#include "lawrun/scenario/scenario_parse.hpp"

#include <cstdlib>

namespace lawrun {

MethodSpec parse_method(Table& t, const std::string& key, const std::string& text) {
  constexpr std::string_view kSampled = "sampled:";
  if (text == "dopri5") return MethodSpec{};
  if (text.rfind(kSampled, 0) == 0) {
    const std::string rate = text.substr(kSampled.size());
    char* end = nullptr;
    const double hz = std::strtod(rate.c_str(), &end);
    if (!rate.empty() && end == rate.c_str() + rate.size() && hz > 0.0 && hz <= limits::kMaxSampleRate) {
      return MethodSpec{lawsim::Method::kSampled, hz};
    }
  }
  t.fail(key, fmt::format("expected \"dopri5\" or \"sampled:HZ\" with 0 < HZ <= {:g}, got \"{}\"",
                          limits::kMaxSampleRate, text));
}

std::string parse_name(Table& t, const std::vector<std::string>& taken, const std::string& what) {
  const std::string name = t.string("name");
  // Plain ASCII letters and digits: std::isalnum would follow the locale.
  const bool valid = !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_' || ch == '-';
  });
  if (name.size() > limits::kMaxNameLength) {
    t.fail("name", fmt::format("a name of {} characters; at most {}", name.size(), limits::kMaxNameLength));
  }
  // The name is not quoted back: it may hold anything (control characters, say).
  if (!valid) t.fail("name", "not a folder name: expected letters, digits, '_' and '-' only ([A-Za-z0-9_-]+)");
  if (std::count(taken.begin(), taken.end(), name) > 0) {
    t.fail("name", fmt::format("{} '{}' is defined twice", what, name));
  }
  return name;
}

const gen::PlantInfo& parse_ic_plant(Table& t, const Registry& registry) {
  const std::string name = t.string("ic_coordinates");
  const gen::PlantInfo* plant = registry.find_plant(name);
  if (plant == nullptr) t.fail("ic_coordinates", fmt::format("unknown plant '{}'", name));
  return *plant;
}

std::vector<double> parse_ic(Table& t, const gen::PlantInfo& plant) {
  auto ic = t.numbers("ic");
  if (static_cast<int>(ic.size()) != plant.num_states) {
    t.fail("ic", fmt::format("expected {} values (the states of plant '{}': {}), got {}", plant.num_states, plant.name,
                             join(names_of(plant.state_names, plant.num_states)), ic.size()));
  }
  return ic;
}

namespace {

// Whether a design map connects the two plants (either way round).
bool connected(const Registry& registry, const gen::PlantInfo& a, const gen::PlantInfo& b) {
  return std::any_of(registry.design_maps.begin(), registry.design_maps.end(), [&](const gen::DesignMapInfo* map) {
    return (map->law->plant == &a && map->true_plant == &b) || (map->law->plant == &b && map->true_plant == &a);
  });
}

}  // namespace

LawList parse_laws(Table& t, const ScenarioFile& file, const Registry& registry, const gen::PlantInfo& ic_plant) {
  LawList list;
  const auto add = [&](const std::string& key, const std::string& name) {
    const gen::LawInfo* law = registry.find_law(name);
    if (law == nullptr) {
      std::vector<std::string> known;
      for (const auto* l : registry.laws) known.emplace_back(l->name);
      t.fail(key, fmt::format("unknown law '{}' (known: {})", name, join(known)));
    }
    if (std::find(list.laws.begin(), list.laws.end(), law) != list.laws.end()) {
      t.fail(key, fmt::format("law '{}' is listed twice", name));
    }
    if (law->plant != &ic_plant && !connected(registry, *law->plant, ic_plant)) {
      t.fail(key, fmt::format("law '{}' runs on plant '{}', and no design map connects it to plant '{}' of "
                              "the initial condition",
                              name, law->plant->name, ic_plant.name));
    }
    const bool has_roles = std::any_of(file.plants.begin(), file.plants.end(),
                                       [&](const PlantRoles& r) { return r.plant == law->plant; });
    if (!has_roles) t.fail(key, fmt::format("plant '{}' of law '{}' has no [plants.{}] table", law->plant->name, name, law->plant->name));
    list.laws.push_back(law);
  };
  for (const auto& name : t.strings("laws")) add("laws", name);
  if (t.has("optional_laws")) {
    for (const auto& name : t.strings("optional_laws")) {
      if (registry.find_law(name) != nullptr) {
        add("optional_laws", name);
      } else {
        list.absent.push_back(name);
      }
    }
  }
  if (list.laws.empty()) t.fail("laws", "expected at least one law");
  return list;
}

std::vector<SweepPoint> parse_points(Table& t, const std::string& key, const ScenarioFile& file) {
  const auto all = file.sweep_points();
  std::vector<SweepPoint> points;
  for (auto& entry : t.tables(key)) {
    SweepPoint point;
    for (const auto& axis : file.sweep) point.values.emplace_back(axis.name, entry.number(axis.name));
    entry.finish();
    if (std::find(all.begin(), all.end(), point) == all.end()) {
      entry.fail(fmt::format("{} is not a point of the sweep", point.text()));
    }
    if (std::find(points.begin(), points.end(), point) != points.end()) {
      entry.fail(fmt::format("{} is listed twice", point.text()));
    }
    points.push_back(std::move(point));
  }
  if (points.empty()) t.fail(key, "expected at least one sweep point");
  return points;
}

double parse_duration(Table& t, const RunSettings& run) {
  const double duration = t.number_or("duration", run.duration);
  if (!(duration > 0.0)) t.fail("duration", fmt::format("must be positive, got {}", duration));
  return duration;
}

}  // namespace lawrun

// [[region]]: a grid of initial states from which every listed law is run, for a
// region-of-attraction estimate (region.hpp runs it).
#include <algorithm>

#include <fmt/format.h>

#include "lawrun/scenario/scenario_parse.hpp"

namespace lawrun {

namespace {

// Each grid point is a simulation: this keeps one region of one law at one sweep point within
// a minute or so on one core (the flat laws take ~10-20 ms per 30 s run).
using limits::kMaxGridSize;
using limits::kMaxSlices;

GridAxis parse_axis(Table& t, const std::string& state, const gen::PlantInfo& plant) {
  const auto states = names_of(plant.state_names, plant.num_states);
  const auto it = std::find(states.begin(), states.end(), state);
  if (it == states.end()) {
    t.fail(fmt::format("plant '{}' has no state '{}' (it has: {})", plant.name, state, join(states)));
  }
  GridAxis axis;
  axis.state = state;
  axis.index = static_cast<int>(it - states.begin());
  axis.from = t.number("from");
  axis.to = t.number("to");
  const long count = t.integer("count");
  if (count < 1 || count > static_cast<long>(kMaxGridSize)) {
    t.fail("count", fmt::format("expected 1 to {} values, got {}", kMaxGridSize, count));
  }
  axis.count = static_cast<int>(count);
  if (axis.count == 1 && axis.from != axis.to) t.fail("to", "a single value (count = 1) needs from = to");
  if (axis.count > 1 && !(axis.from < axis.to)) {
    t.fail("to", fmt::format("expected from < to, got from = {}, to = {}", axis.from, axis.to));
  }
  t.finish();
  return axis;
}

}  // namespace

Region parse_region(Table& t, const ScenarioFile& file, const Registry& registry) {
  Region r;
  std::vector<std::string> taken;
  for (const auto& other : file.regions) taken.push_back(other.name);
  r.name = parse_name(t, taken, "region");
  r.title = t.string("title");
  r.notes = t.optional_string("notes").value_or("");
  r.ic_plant = &parse_ic_plant(t, registry);
  r.ic = t.has("ic") ? parse_ic(t, *r.ic_plant) : std::vector<double>(static_cast<std::size_t>(r.ic_plant->num_states), 0.0);

  Table grid = t.table("grid");
  const auto states = grid.keys();
  if (states.size() != r.axes.size()) {
    t.fail("grid", fmt::format("expected {} states (the picture's two axes and its slices), got {}", r.axes.size(),
                               states.size()));
  }
  for (std::size_t i = 0; i < r.axes.size(); ++i) {
    Table axis = grid.table(states[i]);
    r.axes[i] = parse_axis(axis, states[i], *r.ic_plant);
  }
  grid.finish();
  if (r.axes[2].count > kMaxSlices) {
    t.fail("grid", fmt::format("the third state, '{}', has {} values; the picture draws a panel for each, at most {}",
                               r.axes[2].state, r.axes[2].count, kMaxSlices));
  }
  if (r.grid_size() > kMaxGridSize) {
    t.fail("grid", fmt::format("{} points; at most {} per law and sweep point (each is a simulation)", r.grid_size(),
                               kMaxGridSize));
  }

  auto laws = parse_laws(t, file, registry, *r.ic_plant);
  r.laws = std::move(laws.laws);
  r.absent_laws = std::move(laws.absent);
  r.method = t.has("method") ? parse_method(t, "method", t.string("method")) : MethodSpec{};
  r.duration = parse_duration(t, file.run);
  r.points = t.has("points") ? parse_points(t, "points", file) : file.sweep_points();
  t.finish();
  return r;
}

}  // namespace lawrun

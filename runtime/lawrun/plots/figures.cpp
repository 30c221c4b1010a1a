// The scenarios' figures (plots.hpp): which panels a figure set has, the runs in each, the
// ranges, the wrapped runaway angles and the legend that says which runs coincide.
#include "lawrun/plots/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include <fmt/format.h>
#include <mstch/mstch.hpp>

#include "lawrun/plots/gnuplot.hpp"

namespace lawrun {

using plotting::Range;
using plotting::range_node;
using plotting::render_gnuplot;
using plotting::title_lines;
using plotting::wrapped_lines;
using plotting::kTitleCharPixels;

namespace {

struct Series {
  const PlannedRun* run = nullptr;
  const RunOutcome* outcome = nullptr;
  int x_column = 0;  // 1-based CSV columns, as gnuplot counts
  int y_column = 0;
};

struct Panel {
  std::string title;
  std::string xlabel;
  std::string ylabel;
  std::vector<Series> series;
  bool time_axis = true;  // x is t; otherwise x is a state (a phase portrait)
  // Which axis shows the roll angle (the scenario file's roll[0]), wrapped when it runs away.
  bool x_roll_angle = false;
  bool y_roll_angle = false;
};

// A roll angle beyond a full turn from upright has run away: its panels show it wrapped into
// (-pi, pi], or every other trace would be a flat line at 0.
constexpr double kRunawayAngle = lawsim::kFullTurn;

// Two traces closer than this fraction of their panel's span everywhere are drawn as one line
// (a panel is some 300 pixels high): the legend says they coincide.
constexpr double kCoincidence = 1e-3;

// Rough width of a character of the panel titles' font (pngcairo, sans, 10 pt), in pixels.
constexpr double kPanelCharPixels = 8.0;

// A run's CSV rows, header skipped, read back for the comparison of traces.
using Trajectory = std::vector<std::vector<double>>;
using Trajectories = std::map<const PlannedRun*, Trajectory>;

struct Figure {
  std::string name;  // in the image's file name
  std::string title;
  int columns = 2;
  std::vector<Panel> panels;
};

// CSV columns (1-based): t, states, inputs, controller states, monitors.
int state_column(int state) { return 2 + state; }
int input_column(const gen::LawInfo& law, int input) { return 2 + law.plant->num_states + input; }
int monitor_column(const gen::LawInfo& law, int monitor) {
  return 2 + law.plant->num_states + law.plant->num_inputs + law.num_ctrl_states + monitor;
}

// The union of the column's names and units across the panel's runs, for an axis label:
// "x1 / x [m]", "t [s]".
std::string label(const std::vector<Series>& series, bool x_axis) {
  std::vector<std::string> names;
  for (const auto& s : series) {
    const auto column = static_cast<std::size_t>((x_axis ? s.x_column : s.y_column) - 1);
    const std::string unit = csv_column_units(*s.run->law)[column];
    const std::string name = csv_columns(*s.run->law)[column] + (unit.empty() ? "" : " [" + unit + "]");
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : " / ") + name;
  return text;
}

// The range of the column over the runs that did not diverge, padded by 5 %.
std::optional<Range> fitted(const std::vector<Series>& series, bool x_axis) {
  Extent extent;
  for (const auto& s : series) {
    if (s.outcome->verdict.run_class == lawsim::RunClass::kDiverged) continue;
    const Extent& e = s.outcome->extents[static_cast<std::size_t>((x_axis ? s.x_column : s.y_column) - 1)];
    if (e.empty()) continue;
    extent.add(e.min);
    extent.add(e.max);
  }
  if (extent.empty()) return std::nullopt;
  const double pad = std::max(0.05 * (extent.max - extent.min), 1e-3 * std::max(1.0, std::abs(extent.max)));
  return Range{extent.min - pad, extent.max + pad};
}

// One run per law of the scenario at the point, by the scenario's plot method, with the exact law
// model.
std::vector<std::size_t> plotted_runs(const ReportInput& in, const Scenario& scenario, const SweepPoint& point) {
  std::vector<std::size_t> indices;
  for (std::size_t i = 0; i < in.runs->size(); ++i) {
    const PlannedRun& run = (*in.runs)[i];
    // The law models the law exactly in the figures; the scaled ones are in the tables.
    if (run.scenario == &scenario && run.point == point && run.method == scenario.plot_method && !run.law_model) {
      indices.push_back(i);
    }
  }
  return indices;
}

std::vector<Figure> figures(const ReportInput& in, const std::vector<std::size_t>& runs) {
  const auto series = [&](auto&& columns) {
    std::vector<Series> result;
    for (const auto i : runs) {
      const PlannedRun& run = (*in.runs)[i];
      if (const auto xy = columns(run)) result.push_back({&run, &(*in.outcomes)[i], xy->first, xy->second});
    }
    return result;
  };
  using Columns = std::optional<std::pair<int, int>>;
  const auto role = [&](std::array<int, 2> PlantRoles::*which, int k) {
    return [&in, which, k](const PlannedRun& run) -> Columns {
      return std::make_pair(1, state_column((in.file->roles(*run.law->plant).*which)[static_cast<std::size_t>(k)]));
    };
  };
  const auto phase = [&](std::array<int, 2> PlantRoles::*which) {
    return [&in, which](const PlannedRun& run) -> Columns {
      const auto& pair = in.file->roles(*run.law->plant).*which;
      return std::make_pair(state_column(pair[0]), state_column(pair[1]));
    };
  };

  Figure states{"states", "states", 2, {}};
  states.panels = {{"horizontal displacement", "", "", series(role(&PlantRoles::horizontal, 0))},
                   {"horizontal velocity", "", "", series(role(&PlantRoles::horizontal, 1))},
                   {"vertical displacement", "", "", series(role(&PlantRoles::vertical, 0))},
                   {"vertical velocity", "", "", series(role(&PlantRoles::vertical, 1))},
                   {"roll angle", "", "", series(role(&PlantRoles::roll, 0)), true, false, true},
                   {"roll rate", "", "", series(role(&PlantRoles::roll, 1))}};
  Figure portraits{"phase", "phase portraits", 2, {}};
  portraits.panels = {{"roll: angle against rate", "", "", series(phase(&PlantRoles::roll)), false, true},
                      {"horizontal: displacement against velocity", "", "", series(phase(&PlantRoles::horizontal)),
                       false}};

  // Monitors and inputs by name, in the order of the law with the most of them, then of first
  // appearance (u1, u2 rather than chain6's lone u2 first).
  const auto by_name = [&](const char* const* (*names)(const gen::LawInfo&), int (*count)(const gen::LawInfo&),
                           int (*column)(const gen::LawInfo&, int)) {
    std::vector<const gen::LawInfo*> laws;
    for (const auto i : runs) laws.push_back((*in.runs)[i].law);
    std::stable_sort(laws.begin(), laws.end(),
                     [&](const gen::LawInfo* a, const gen::LawInfo* b) { return count(*a) > count(*b); });
    std::vector<std::string> seen;
    for (const auto* law : laws) {
      for (const auto& name : names_of(names(*law), count(*law))) {
        if (std::find(seen.begin(), seen.end(), name) == seen.end()) seen.push_back(name);
      }
    }
    std::vector<Panel> panels;
    for (const auto& name : seen) {
      panels.push_back({name, "", "", series([&](const PlannedRun& run) -> Columns {
                          const auto all = names_of(names(*run.law), count(*run.law));
                          const auto it = std::find(all.begin(), all.end(), name);
                          if (it == all.end()) return std::nullopt;
                          return std::make_pair(1, column(*run.law, static_cast<int>(it - all.begin())));
                        })});
    }
    return panels;
  };
  Figure monitors{"surfaces", "sliding surfaces / error coordinates (the laws' monitors)", 2, {}};
  monitors.panels = by_name([](const gen::LawInfo& law) { return law.monitor_names; },
                            [](const gen::LawInfo& law) { return law.num_monitors; }, monitor_column);
  Figure inputs{"inputs", "control inputs", 2, {}};
  inputs.panels = by_name([](const gen::LawInfo& law) { return law.plant->input_names; },
                          [](const gen::LawInfo& law) { return law.plant->num_inputs; }, input_column);

  std::vector<Figure> result;
  for (auto* figure : {&states, &portraits, &monitors, &inputs}) {
    figure->panels.erase(std::remove_if(figure->panels.begin(), figure->panels.end(),
                                        [](const Panel& p) { return p.series.empty(); }),
                         figure->panels.end());
    if (figure->panels.empty()) continue;
    for (auto& panel : figure->panels) {
      panel.xlabel = label(panel.series, true);
      panel.ylabel = label(panel.series, false);
    }
    if (figure->panels.size() == 1) figure->columns = 1;
    result.push_back(std::move(*figure));
  }
  return result;
}

// The colour of a law (its position in the scenario) and the dash of its plant, so that a run
// looks the same in every panel and in the shared legend.
mstch::map style(const Series& s, const Scenario& scenario, const ReportInput& in) {
  const auto law_index = std::find(scenario.laws.begin(), scenario.laws.end(), s.run->law) - scenario.laws.begin();
  return mstch::map{{"color", std::to_string(law_index + 1)},
                    {"dash", std::string(in.registry->is_design_model(*s.run->law->plant) ? "2" : "1")}};
}

// `text` broken at spaces into lines of at most `max_chars` characters (a longer word gets a line
// of its own), for a title that must fit its image. Each break replaces one space: the lines
// joined by spaces are `text`.
// The largest |value| of a column of the panel's runs.
double max_abs(const std::vector<Series>& series, bool x_axis, const Series** where) {
  double most = 0.0;
  for (const auto& s : series) {
    const Extent& e = s.outcome->extents[static_cast<std::size_t>((x_axis ? s.x_column : s.y_column) - 1)];
    if (e.empty()) continue;
    const double m = std::max(std::abs(e.min), std::abs(e.max));
    if (m > most) {
      most = m;
      *where = &s;
    }
  }
  return most;
}

// Whether two series of a panel draw the same curve: the same number of rows, and every x and
// y value within kCoincidence of the two runs' span of that column.
bool coincide(const Series& a, const Series& b, const Trajectories& data) {
  const auto ta = data.find(a.run), tb = data.find(b.run);
  if (ta == data.end() || tb == data.end() || ta->second.empty() || ta->second.size() != tb->second.size()) return false;
  for (const bool x_axis : {true, false}) {
    const auto ca = static_cast<std::size_t>((x_axis ? a.x_column : a.y_column) - 1);
    const auto cb = static_cast<std::size_t>((x_axis ? b.x_column : b.y_column) - 1);
    Extent span = a.outcome->extents[ca];
    span.add(b.outcome->extents[cb].min);
    span.add(b.outcome->extents[cb].max);
    const double tolerance = span.empty() ? 0.0 : kCoincidence * (span.max - span.min);
    for (std::size_t row = 0; row < ta->second.size(); ++row) {
      const auto& ra = ta->second[row];
      const auto& rb = tb->second[row];
      if (ca >= ra.size() || cb >= rb.size()) return false;
      const double va = ra[ca], vb = rb[cb];
      if (va == vb || (std::isnan(va) && std::isnan(vb))) continue;
      if (!(std::abs(va - vb) <= tolerance)) return false;
    }
  }
  return true;
}

// The earlier run of `legend_runs` whose curves `run` draws over in every panel of the figure
// that shows both (and there is one), or nullptr.
const Series* covered_run(const Figure& figure, const std::vector<const Series*>& legend_runs, std::size_t run,
                          const Trajectories& data) {
  for (std::size_t other = 0; other < run; ++other) {
    bool shared = false, same = true;
    for (const auto& panel : figure.panels) {
      const auto find = [&](const PlannedRun* r) {
        return std::find_if(panel.series.begin(), panel.series.end(), [&](const Series& s) { return s.run == r; });
      };
      const auto a = find(legend_runs[other]->run), b = find(legend_runs[run]->run);
      if (a == panel.series.end() || b == panel.series.end()) continue;
      shared = true;
      if (!coincide(*a, *b, data)) {
        same = false;
        break;
      }
    }
    if (shared && same) return legend_runs[other];
  }
  return nullptr;
}

mstch::map figure_node(const Figure& figure, const Scenario& scenario, const SweepPoint& point,
                       const ReportInput& in, const std::string& image, const Trajectories& data) {
  const int columns = figure.columns;
  const int width = 700 * columns;
  const double panel_chars = (static_cast<double>(width - 100) / columns - 90) / kPanelCharPixels;
  mstch::array panels;
  std::size_t panel_title_lines = 1;
  std::vector<const Series*> legend_runs;  // every run drawn in the figure, once
  for (const auto& panel : figure.panels) {
    // A roll angle that ran away is drawn wrapped, as points (a wrapped line would jump across
    // the panel at every turn); the title says how far it went.
    const Series* runaway = nullptr;
    const double reach = panel.x_roll_angle || panel.y_roll_angle ? max_abs(panel.series, panel.x_roll_angle, &runaway) : 0.0;
    const bool wrap_x = reach > kRunawayAngle && panel.x_roll_angle;
    const bool wrap_y = reach > kRunawayAngle && panel.y_roll_angle;
    std::string title = panel.title;
    if (wrap_x || wrap_y) {
      const auto column = static_cast<std::size_t>((wrap_x ? runaway->x_column : runaway->y_column) - 1);
      const std::string unit = csv_column_units(*runaway->run->law)[column];
      title += fmt::format(", wrapped to (-π, π]: {} reaches |{}| = {:.4g}{}", runaway->run->law->name,
                           csv_columns(*runaway->run->law)[column], reach, unit.empty() ? "" : " " + unit);
    }
    mstch::array series;
    for (const auto& s : panel.series) {
      mstch::map node = style(s, scenario, in);
      node.insert({{"first", series.empty()},
                   {"file", s.run->stem + ".csv"},
                   {"x", std::to_string(s.x_column)},
                   {"y", std::to_string(s.y_column)},
                   {"wrap_x", wrap_x},
                   {"wrap_y", wrap_y},
                   {"points", wrap_x || wrap_y}});
      series.push_back(std::move(node));
      const bool listed = std::any_of(legend_runs.begin(), legend_runs.end(),
                                      [&](const Series* other) { return other->run == s.run; });
      if (!listed) legend_runs.push_back(&s);
    }
    const Range wrapped{-lawsim::kPi - 0.15, lawsim::kPi + 0.15};
    const std::optional<Range> xrange = panel.time_axis ? std::optional<Range>(Range{0.0, scenario.duration})
                                        : wrap_x        ? std::optional<Range>(wrapped)
                                                        : fitted(panel.series, true);
    const std::optional<Range> yrange = wrap_y ? std::optional<Range>(wrapped) : fitted(panel.series, false);
    const auto lines = wrapped_lines(title, panel_chars);
    panel_title_lines = std::max(panel_title_lines, lines.size());
    panels.push_back(mstch::map{{"title_lines", title_lines(lines)},
                                {"xlabel", panel.xlabel + (wrap_x ? ", wrapped" : "")},
                                {"ylabel", panel.ylabel + (wrap_y ? ", wrapped" : "")},
                                {"xrange", range_node(xrange)},
                                {"yrange", range_node(yrange)},
                                {"series", series}});
  }
  std::sort(legend_runs.begin(), legend_runs.end(), [&](const Series* a, const Series* b) {
    const auto position = [&](const Series* s) {
      return std::find(scenario.laws.begin(), scenario.laws.end(), s->run->law) - scenario.laws.begin();
    };
    return position(a) < position(b);
  });
  mstch::array legend;
  for (std::size_t i = 0; i < legend_runs.size(); ++i) {
    const Series* s = legend_runs[i];
    std::string text = fmt::format("{}: {}", s->run->law->name, s->outcome->verdict.text);
    // A later run is drawn over an earlier one: say so where it hides it.
    if (const Series* under = covered_run(figure, legend_runs, i, data)) {
      text += fmt::format("; coincides with {} (drawn over it)", under->run->law->name);
    }
    mstch::map node = style(*s, scenario, in);
    node.insert({{"first", legend.empty()}, {"title", text}});
    legend.push_back(std::move(node));
  }

  // Sizes in pixels; gnuplot's multiplot margins and spacing are fractions of the image. The
  // title's lines and the top row's panel titles get a strip above the panels, the legend, an
  // entry a line, a strip of its own under them.
  const int rows = static_cast<int>((figure.panels.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  const std::string title =
      fmt::format("{}{}, {}: {} — {}, {} runs", scenario.name,
                  scenario.figures ? fmt::format(" (thesis figs. {})", *scenario.figures) : "", figure.title,
                  scenario.title, point.text(), scenario.plot_method.label());
  const auto lines = wrapped_lines(title, (width - 40) / kTitleCharPixels);
  const int top = 25 + 19 * static_cast<int>(lines.size()) + 17 * static_cast<int>(panel_title_lines);
  const int legend_height = 20 + 17 * static_cast<int>(legend_runs.size());
  const int height = top + 360 * rows + legend_height + 5;
  const auto fraction = [](int pixels, int of) { return fmt::format("{:.4f}", static_cast<double>(pixels) / of); };
  return mstch::map{
      {"output", image},
      {"title_lines", title_lines(lines)},
      {"rows", std::to_string(rows)},
      {"columns", std::to_string(columns)},
      {"width", std::to_string(width)},
      {"height", std::to_string(height)},
      {"left", fraction(75, width)},
      {"right", fraction(width - 25, width)},
      {"bottom", fraction(legend_height + 50, height)},
      {"top", fraction(height - top, height)},
      {"xspacing", fraction(90, width)},
      {"yspacing", fraction(78 + 17 * static_cast<int>(panel_title_lines), height)},
      {"legend_bottom", fraction(8, height)},
      {"panels", panels},
      {"legend", legend},
  };
}

// The CSV rows of a run (header skipped), or none when the file cannot be read or parsed: then
// nothing is said to coincide with it.
Trajectory read_trajectory(const std::string& path) {
  std::ifstream file(path);
  Trajectory rows;
  std::string line;
  if (!std::getline(file, line)) return {};
  while (std::getline(file, line)) {
    std::vector<double> row;
    const char* at = line.c_str();
    for (;;) {
      char* end = nullptr;
      row.push_back(std::strtod(at, &end));
      if (end == at) return {};
      if (*end == '\0') break;
      if (*end != ',') return {};
      at = end + 1;
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

std::vector<PlotScript> build_plot_scripts(const ReportInput& in, const std::string& template_text,
                                           const std::string& out_dir) {
  std::vector<PlotScript> scripts;
  for (const auto& scenario : in.file->scenarios) {
    for (const auto& point : in.file->plot_points) {
      const std::string base = fmt::format("plots/{}_{}", scenario.name, point.label());
      PlotScript script{base + ".gp", "", PlotSet{&scenario, point, {}}};
      const auto runs = plotted_runs(in, scenario, point);
      Trajectories data;
      for (const auto i : runs) {
        const PlannedRun& run = (*in.runs)[i];
        data[&run] = read_trajectory(out_dir + "/" + run.stem + ".csv");
      }
      mstch::array nodes;
      for (const auto& figure : figures(in, runs)) {
        const std::string image = fmt::format("{}_{}.png", base, figure.name);
        script.set.images.push_back({fmt::format("{}, {}: {}", scenario.name, point.text(), figure.title), image});
        nodes.push_back(figure_node(figure, scenario, point, in, image, data));
      }
      script.text = render_gnuplot(template_text, mstch::map{{"script", script.path}, {"figures", nodes}});
      scripts.push_back(std::move(script));
    }
  }
  return scripts;
}

}  // namespace lawrun

#include "lawrun/plots/plots.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <mstch/mstch.hpp>

namespace lawrun {

namespace {

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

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

// Rough widths of a character of the figures' fonts (pngcairo, sans), in pixels: a title is
// broken into lines that fit its image.
constexpr double kTitleCharPixels = 9.5;  // 12 pt
constexpr double kPanelCharPixels = 8.0;  // 10 pt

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

mstch::node range_node(const std::optional<Range>& range) {
  if (!range) return false;
  return mstch::map{{"lo", fmt::format("{:.6g}", range->lo)}, {"hi", fmt::format("{:.6g}", range->hi)}};
}

// The colour of a law (its position in the scenario) and the dash of its plant, so that a run
// looks the same in every panel and in the shared legend.
mstch::map style(const Series& s, const Scenario& scenario, const ReportInput& in) {
  const auto law_index = std::find(scenario.laws.begin(), scenario.laws.end(), s.run->law) - scenario.laws.begin();
  return mstch::map{{"color", std::to_string(law_index + 1)},
                    {"dash", std::string(in.registry->is_design_model(*s.run->law->plant) ? "2" : "1")}};
}

// Characters as drawn: UTF-8 continuation bytes take no room of their own.
std::size_t drawn_length(const std::string& text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xc0) != 0x80; }));
}

// `text` broken at spaces into lines of at most `max_chars` characters (a longer word gets a line
// of its own), for a title that must fit its image. Each break replaces one space: the lines
// joined by spaces are `text`.
std::vector<std::string> wrapped_lines(const std::string& text, double max_chars) {
  std::vector<std::string> lines;
  std::string line;
  bool first_word = true;
  std::size_t from = 0;
  while (from <= text.size()) {
    std::size_t to = text.find(' ', from);
    if (to == std::string::npos) to = text.size();
    const std::string word = text.substr(from, to - from);
    if (!first_word && static_cast<double>(drawn_length(line) + 1 + drawn_length(word)) > max_chars) {
      lines.push_back(line);
      line = word;
    } else {
      line += (first_word ? "" : " ") + word;
    }
    first_word = false;
    from = to + 1;
  }
  lines.push_back(line);
  return lines;
}

// A title as the templates' title_lines: each line a single-quoted string, joined by newlines.
mstch::array title_lines(const std::vector<std::string>& lines) {
  mstch::array nodes;
  for (const auto& line : lines) nodes.push_back(mstch::map{{"first", nodes.empty()}, {"text", line}});
  return nodes;
}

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

std::string gnuplot_quoted(const std::string& text) {
  std::string escaped;
  for (const char ch : text) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '\'') {
      // gnuplot 5.4's scanner mis-reads a doubled quote at the start of a string or next to
      // another (print '''a' is '' then 'a'), so a quote is drawn as the typographic one.
      escaped += "\u2019";
    } else if (byte < 0x20 || byte == 0x7f) {
      // A newline or CR would end the command and start another; the other control characters
      // have no business in a label.
      escaped += ' ';
    } else {
      escaped += ch;
    }
  }
  return escaped;
}

namespace {

// Every {{value}} of the templates lands inside a single-quoted gnuplot string.
std::string render_gnuplot(const std::string& template_text, const mstch::map& context) {
  mstch::config::escape = gnuplot_quoted;
  return mstch::render(template_text, context);
}

// How a region picture draws each run class: the converged starts shaded by settling time in
// greens (the palette of region.gp.mustache; `colour` is the legend's), every other class in a
// colour and point type of its own.
struct ClassStyle {
  lawsim::RunClass run_class;
  const char* colour;
  int point_type;  // pngcairo: 5 filled square, 9 filled triangle, 7 filled circle, 2 cross, 11 filled
                   // triangle down, 6 open circle
};
constexpr ClassStyle kClassStyles[] = {
    {lawsim::RunClass::kConverged, "#238b45", 5},  {lawsim::RunClass::kConvergedAfterRoll, "#17becf", 9},
    {lawsim::RunClass::kBounded, "#e6ab02", 7},    {lawsim::RunClass::kTumbling, "#7b3294", 2},
    {lawsim::RunClass::kDiverged, "#d62728", 11}, {lawsim::RunClass::kStalled, "#7f7f7f", 6}};
static_assert(std::size(kClassStyles) == std::size(lawsim::kRunClasses), "a style for every run class");

// Region legends: entries this wide, rows this high (pixels).
constexpr int kClassLegendWidth = 270;
constexpr int kClassLegendRow = 22;

int class_legend_rows(int width) {
  const int per_row = std::max(1, (width - 40) / kClassLegendWidth);
  return (static_cast<int>(std::size(kClassStyles)) + per_row - 1) / per_row;
}

// The region template's `classes`: one legend entry (with the class' count) and one plot clause
// per class, the legend in rows of as many entries as fit the width, its first row
// `legend_top` pixels above the image's bottom.
mstch::array class_nodes(const RegionResult& result, int width, int height, int legend_top) {
  const int per_row = std::max(1, (width - 40) / kClassLegendWidth);
  mstch::array nodes;
  for (std::size_t i = 0; i < std::size(kClassStyles); ++i) {
    const ClassStyle& style = kClassStyles[i];
    const int row = static_cast<int>(i) / per_row, column = static_cast<int>(i) % per_row;
    nodes.push_back(mstch::map{
        {"first", i == 0},
        {"number", std::to_string(i + 1)},
        {"token", std::string(lawsim::to_string(style.run_class))},
        {"legend", fmt::format("{} ({})", lawsim::label(style.run_class), result.count(style.run_class))},
        {"colour", std::string(style.colour)},
        {"pt", std::to_string(style.point_type)},
        {"shaded", style.run_class == lawsim::RunClass::kConverged},
        {"legend_x", fmt::format("{:.4f}", (20.0 + kClassLegendWidth * column) / width)},
        {"legend_y", fmt::format("{:.4f}", static_cast<double>(legend_top - kClassLegendRow * row) / height)}});
  }
  return nodes;
}

// A grid axis' range padded by half a grid step (or by 1 for a single value), so that the
// outermost points are not drawn on the border.
mstch::node grid_range(const GridAxis& axis) {
  const double pad = axis.count > 1 ? 0.5 * (axis.to - axis.from) / (axis.count - 1) : 1.0;
  return range_node(Range{axis.from - pad, axis.to + pad});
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

std::vector<RegionPicture> build_region_pictures(const ReportInput& in, const std::string& template_text) {
  std::vector<RegionPicture> pictures;
  for (std::size_t i = 0; i < in.region_jobs->size(); ++i) {
    const RegionJob& job = (*in.region_jobs)[i];
    const RegionResult& result = (*in.region_results)[i];
    const Region& region = *job.region;
    const std::string base = fmt::format("plots/region_{}_{}_{}", region.name, job.point.label(), job.law->name);
    const std::string image = base + ".png";
    const GridAxis& slices = region.axes[2];
    // Values are compared with the CSV's within a millionth of the grid step.
    const double step = slices.count > 1 ? (slices.to - slices.from) / (slices.count - 1) : 1.0;
    mstch::array panels;
    for (const double value : slices.values()) {
      panels.push_back(mstch::map{{"title", fmt::format("{}0 = {:.4g}", slices.state, value)},
                                  {"value", fmt::format("{}", value)},
                                  {"tolerance", fmt::format("{:.3g}", 1e-6 * step)}});
    }
    // Panels of 420 pixels in at most four columns, the title's lines above them, a strip under
    // them for the legend and the colour box; a grid point is drawn about as wide as its cell (a
    // point size of 1 is about 6 pixels in pngcairo).
    const int columns = std::min(slices.count, 4);
    const int rows = (slices.count + columns - 1) / columns;
    const int width = 420 * columns;
    const std::string title =
        fmt::format("region {}: {} at {}, {} for {:.3g} s — {} of {} starts converged ({:.1f} %)", region.name,
                    job.law->name, job.point.text(), region.method.label(), region.duration,
                    result.count(lawsim::RunClass::kConverged), result.cells.size(), 100.0 * result.converged_fraction());
    const auto lines = wrapped_lines(title, (width - 40) / kTitleCharPixels);
    const int top = 41 + 19 * static_cast<int>(lines.size());
    const int colour_box = 75;  // the colour box and its label, at the bottom
    const int bottom = 70 + kClassLegendRow * class_legend_rows(width) + colour_box;
    const int height = top + 400 * rows - 40 + bottom;
    const int cell_pixels = 330 / std::max(region.axes[0].count, region.axes[1].count);
    const auto fraction = [](int pixels, int of) { return fmt::format("{:.4f}", static_cast<double>(pixels) / of); };
    // "x0 [m]": the grid's states in the ic plant's coordinates, with their units.
    const auto axis_label = [&](const GridAxis& axis) {
      const std::string unit = region.ic_plant->state_units[axis.index];
      return axis.state + "0" + (unit.empty() ? "" : " [" + unit + "]");
    };
    const mstch::map context{
        {"script", base + ".gp"},
        {"output", image},
        {"csv", job.stem + ".csv"},
        {"title_lines", title_lines(lines)},
        {"xlabel", axis_label(region.axes[0])},
        {"ylabel", axis_label(region.axes[1])},
        {"xrange", grid_range(region.axes[0])},
        {"yrange", grid_range(region.axes[1])},
        {"cbmax", fmt::format("{}", region.duration)},
        {"cblabel", std::string("settling time of the converged starts [s]")},
        {"pointsize", fmt::format("{:.2f}", std::clamp(cell_pixels / 6.0, 0.3, 3.0))},
        {"rows", std::to_string(rows)},
        {"columns", std::to_string(columns)},
        {"width", std::to_string(width)},
        {"height", std::to_string(height)},
        {"left", fraction(60, width)},
        {"right", fraction(width - 20, width)},
        {"bottom", fraction(bottom, height)},
        {"top", fraction(height - top, height)},
        {"xspacing", fraction(60, width)},
        {"yspacing", fraction(90, height)},
        {"classes", class_nodes(result, width, height, bottom - 75)},
        {"colorbox_bottom", fraction(colour_box - 20, height)},
        {"colorbox_height", fraction(12, height)},
        {"panels", panels},
    };
    pictures.push_back({base + ".gp", render_gnuplot(template_text, context),
                        PlotImage{fmt::format("region {}: {}, {}", region.name, job.law->name, job.point.text()), image}});
  }
  return pictures;
}

void run_gnuplot(const std::string& gnuplot, const std::string& script, const std::string& working_dir) {
  // The child reports a failed chdir or exec through a close-on-exec pipe, which a successful
  // exec closes empty.
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) throw PlotError(fmt::format("{}: pipe: {}", script, std::strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) {
    const int error = errno;
    ::close(report[0]);
    ::close(report[1]);
    throw PlotError(fmt::format("{}: fork: {}", script, std::strerror(error)));
  }
  if (pid == 0) {
    ::close(report[0]);
    int error = 0;
    if (::chdir(working_dir.c_str()) == 0) {
      char* const argv[] = {const_cast<char*>(gnuplot.c_str()), const_cast<char*>(script.c_str()), nullptr};
      ::execvp(gnuplot.c_str(), argv);
    }
    error = errno;
    [[maybe_unused]] const auto written = ::write(report[1], &error, sizeof error);
    ::_exit(127);
  }
  ::close(report[1]);
  int error = 0;
  const auto got = ::read(report[0], &error, sizeof error);
  ::close(report[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (got == static_cast<ssize_t>(sizeof error)) {
    if (error == ENOENT) {
      throw PlotError(fmt::format("cannot run '{}': not found (install gnuplot with the pngcairo terminal, or pass "
                                  "--gnuplot PATH)",
                                  gnuplot));
    }
    throw PlotError(fmt::format("cannot run '{}' in {}: {}", gnuplot, working_dir, std::strerror(error)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw PlotError(fmt::format("gnuplot failed on {} in {} ({})", script, working_dir,
                                WIFEXITED(status) ? fmt::format("exit status {}", WEXITSTATUS(status))
                                                  : std::string("killed by a signal")));
  }
}

}  // namespace lawrun

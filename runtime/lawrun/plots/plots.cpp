#include "lawrun/plots/plots.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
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
};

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

// The union of the column's names across the panel's runs, for an axis label: "x / x1".
std::string label(const std::vector<Series>& series, bool x_axis) {
  std::vector<std::string> names;
  for (const auto& s : series) {
    const auto columns = csv_columns(*s.run->law);
    const std::string& name = columns[static_cast<std::size_t>((x_axis ? s.x_column : s.y_column) - 1)];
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
                   {"roll angle", "", "", series(role(&PlantRoles::roll, 0))},
                   {"roll rate", "", "", series(role(&PlantRoles::roll, 1))}};
  Figure portraits{"phase", "phase portraits", 2, {}};
  portraits.panels = {{"roll: angle against rate", "", "", series(phase(&PlantRoles::roll)), false},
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
      panel.xlabel = panel.time_axis ? "t" : label(panel.series, true);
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

mstch::map figure_node(const Figure& figure, const Scenario& scenario, const SweepPoint& point,
                       const ReportInput& in, const std::string& image) {
  mstch::array panels;
  std::vector<const Series*> legend_runs;  // every run drawn in the figure, once
  for (const auto& panel : figure.panels) {
    mstch::array series;
    for (const auto& s : panel.series) {
      mstch::map node = style(s, scenario, in);
      node.insert({{"first", series.empty()},
                   {"file", s.run->stem + ".csv"},
                   {"x", std::to_string(s.x_column)},
                   {"y", std::to_string(s.y_column)}});
      series.push_back(std::move(node));
      const bool listed = std::any_of(legend_runs.begin(), legend_runs.end(),
                                      [&](const Series* other) { return other->run == s.run; });
      if (!listed) legend_runs.push_back(&s);
    }
    const std::optional<Range> xrange =
        panel.time_axis ? std::optional<Range>(Range{0.0, scenario.duration}) : fitted(panel.series, true);
    panels.push_back(mstch::map{{"title", panel.title},
                                {"xlabel", panel.xlabel},
                                {"ylabel", panel.ylabel},
                                {"xrange", range_node(xrange)},
                                {"yrange", range_node(fitted(panel.series, false))},
                                {"series", series}});
  }
  std::sort(legend_runs.begin(), legend_runs.end(), [&](const Series* a, const Series* b) {
    const auto position = [&](const Series* s) {
      return std::find(scenario.laws.begin(), scenario.laws.end(), s->run->law) - scenario.laws.begin();
    };
    return position(a) < position(b);
  });
  mstch::array legend;
  for (const Series* s : legend_runs) {
    mstch::map node = style(*s, scenario, in);
    node.insert({{"first", legend.empty()}, {"title", fmt::format("{}: {}", s->run->law->name, s->outcome->verdict.text)}});
    legend.push_back(std::move(node));
  }

  // Sizes in pixels; gnuplot's multiplot margins and spacing are fractions of the image. The
  // legend, an entry a line, gets a strip of its own under the panels.
  const int columns = figure.columns;
  const int rows = static_cast<int>((figure.panels.size() + static_cast<std::size_t>(columns) - 1) /
                                    static_cast<std::size_t>(columns));
  const int width = 700 * columns;
  const int legend_height = 20 + 17 * static_cast<int>(legend_runs.size());
  const int height = 60 + 360 * rows + legend_height;
  const auto fraction = [](int pixels, int of) { return fmt::format("{:.4f}", static_cast<double>(pixels) / of); };
  return mstch::map{
      {"output", image},
      {"title", fmt::format("{}{}, {}: {} — {}, {} runs", scenario.name,
                            scenario.figures ? fmt::format(" (thesis figs. {})", *scenario.figures) : "",
                            figure.title, scenario.title, point.text(), scenario.plot_method.label())},
      {"rows", std::to_string(rows)},
      {"columns", std::to_string(columns)},
      {"width", std::to_string(width)},
      {"height", std::to_string(height)},
      {"left", fraction(75, width)},
      {"right", fraction(width - 25, width)},
      {"bottom", fraction(legend_height + 50, height)},
      {"top", fraction(height - 55, height)},
      {"xspacing", fraction(90, width)},
      {"yspacing", fraction(95, height)},
      {"legend_bottom", fraction(8, height)},
      {"panels", panels},
      {"legend", legend},
  };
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

// A grid axis' range padded by half a grid step (or by 1 for a single value), so that the
// outermost points are not drawn on the border.
mstch::node grid_range(const GridAxis& axis) {
  const double pad = axis.count > 1 ? 0.5 * (axis.to - axis.from) / (axis.count - 1) : 1.0;
  return range_node(Range{axis.from - pad, axis.to + pad});
}

}  // namespace

std::vector<PlotScript> build_plot_scripts(const ReportInput& in, const std::string& template_text) {
  std::vector<PlotScript> scripts;
  for (const auto& scenario : in.file->scenarios) {
    for (const auto& point : in.file->plot_points) {
      const std::string base = fmt::format("plots/{}_{}", scenario.name, point.label());
      PlotScript script{base + ".gp", "", PlotSet{&scenario, point, {}}};
      mstch::array nodes;
      for (const auto& figure : figures(in, plotted_runs(in, scenario, point))) {
        const std::string image = fmt::format("{}_{}.png", base, figure.name);
        script.set.images.push_back({fmt::format("{}, {}: {}", scenario.name, point.text(), figure.title), image});
        nodes.push_back(figure_node(figure, scenario, point, in, image));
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
    // Panels of 420 pixels in at most four columns, a strip under them for the legend and the
    // colour box; a grid point is drawn about as wide as its cell (a point size of 1 is about 6
    // pixels in pngcairo).
    const int columns = std::min(slices.count, 4);
    const int rows = (slices.count + columns - 1) / columns;
    const int width = 420 * columns;
    const int height = 70 + 400 * rows + 130;
    const int cell_pixels = 330 / std::max(region.axes[0].count, region.axes[1].count);
    const auto fraction = [](int pixels, int of) { return fmt::format("{:.4f}", static_cast<double>(pixels) / of); };
    const std::string title =
        fmt::format("region {}: {} at {}, {} for {:.3g} s — {} of {} starts converged ({:.1f} %)", region.name,
                    job.law->name, job.point.text(), region.method.label(), region.duration,
                    result.count(lawsim::RunClass::kConverged), result.cells.size(), 100.0 * result.converged_fraction());
    const mstch::map context{
        {"script", base + ".gp"},
        {"output", image},
        {"csv", job.stem + ".csv"},
        {"title", title},
        {"xlabel", region.axes[0].state + "0"},
        {"ylabel", region.axes[1].state + "0"},
        {"xrange", grid_range(region.axes[0])},
        {"yrange", grid_range(region.axes[1])},
        {"cbmax", fmt::format("{}", region.duration)},
        {"pointsize", fmt::format("{:.2f}", std::clamp(cell_pixels / 6.0, 0.3, 3.0))},
        {"rows", std::to_string(rows)},
        {"columns", std::to_string(columns)},
        {"width", std::to_string(width)},
        {"height", std::to_string(height)},
        {"left", fraction(60, width)},
        {"right", fraction(width - 20, width)},
        {"bottom", fraction(180, height)},
        {"top", fraction(height - 60, height)},
        {"xspacing", fraction(60, width)},
        {"yspacing", fraction(90, height)},
        {"legend_bottom", fraction(110, height)},
        {"colorbox_bottom", fraction(55, height)},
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

// The regions of attraction's pictures (plots.hpp): a panel per value of the grid's third state,
// each start drawn in the colour and point type of its run class.
#include "lawrun/plots/plots.hpp"

#include <algorithm>
#include <iterator>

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

}  // namespace lawrun

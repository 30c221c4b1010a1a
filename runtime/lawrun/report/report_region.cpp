// The regions of attraction in the report and in summary.json: per region, law and sweep point,
// how many grid points converged, and the picture.
#include <iterator>

#include "lawrun/report/report_parts.hpp"

namespace lawrun {

namespace {

// "x0 ∈ [-20, 20] (9 values)".
std::string axis_text(const GridAxis& axis) {
  return axis.count == 1 ? fmt::format("{}0 = {}", axis.state, num(axis.from))
                         : fmt::format("{}0 ∈ [{}, {}] ({} values)", axis.state, num(axis.from), num(axis.to), axis.count);
}

// The median of the settling times of the converged starts; none when none converged.
std::optional<double> median_settling(const RegionResult& result) {
  std::vector<double> times;
  for (const auto& c : result.cells) {
    if (c.settling_time) times.push_back(*c.settling_time);
  }
  if (times.empty()) return std::nullopt;
  std::nth_element(times.begin(), times.begin() + static_cast<std::ptrdiff_t>(times.size() / 2), times.end());
  return times[times.size() / 2];
}

using lawsim::kRunClasses;

void write_region(std::string& md, const ReportInput& in, const Region& region) {
  auto out = std::back_inserter(md);
  const gen::PlantInfo& plant = *region.ic_plant;
  std::vector<std::string> axes;
  for (const auto& axis : region.axes) axes.push_back(axis_text(axis));
  std::vector<std::string> others;
  for (int i = 0; i < plant.num_states; ++i) {
    const bool on_grid = std::any_of(region.axes.begin(), region.axes.end(), [&](const GridAxis& a) { return a.index == i; });
    if (!on_grid) others.push_back(fmt::format("{} = {}", plant.state_names[i], num(region.ic[static_cast<std::size_t>(i)])));
  }
  fmt::format_to(out, "### `{}`: {}\n\n", region.name, md_text(region.title));
  fmt::format_to(out,
                 "Every law started from each of the {} points of the grid {} (the other states of `{}`: {}), "
                 "by {} for {} s. Each start is classified as every run is (see How the runs were made); the "
                 "last column counts the starts whose roll angle reached ±π/2 at some point, whatever came "
                 "after.",
                 region.grid_size(), join(axes), plant.name, others.empty() ? std::string("none") : join(others),
                 region.method.label(), num(region.duration));
  if (!region.notes.empty()) fmt::format_to(out, " {}", md_text(region.notes));
  md += "\n\n";
  if (!region.absent_laws.empty()) {
    std::vector<std::string> absent;
    for (const auto& name : region.absent_laws) absent.push_back(fmt::format("`{}`", name));
    fmt::format_to(out, "Optional laws not in this registry, skipped: {}.\n\n", join(absent));
  }
  md += "| law | sweep | converged | fraction |";
  for (std::size_t k = 1; k < std::size(kRunClasses); ++k) fmt::format_to(out, " {} |", lawsim::label(kRunClasses[k]));
  md += " median t_s | left (−π/2, π/2) | grid CSV |\n|";
  for (std::size_t k = 0; k < std::size(kRunClasses) + 6; ++k) md += "---|";
  md += '\n';
  std::vector<const PlotImage*> images;
  for (std::size_t i = 0; i < in.region_jobs->size(); ++i) {
    const RegionJob& job = (*in.region_jobs)[i];
    if (job.region != &region) continue;
    const RegionResult& result = (*in.region_results)[i];
    fmt::format_to(out, "| `{}` | {} | {} of {} | {:.1f} % |", job.law->name, job.point.text(),
                   result.count(lawsim::RunClass::kConverged), result.cells.size(), 100.0 * result.converged_fraction());
    for (std::size_t k = 1; k < std::size(kRunClasses); ++k) fmt::format_to(out, " {} |", result.count(kRunClasses[k]));
    fmt::format_to(out, " {} | {} | [{}]({}.csv) |\n", num(median_settling(result)), result.count_left_band(),
                   job.law->name, job.stem);
    if (!in.region_images->empty()) images.push_back(&(*in.region_images)[i]);
  }
  md += '\n';
  for (const auto* image : images) fmt::format_to(out, "![{}]({})\n", md_text(image->title), image->path);
  if (!images.empty()) md += '\n';
}

}  // namespace

void write_regions(std::string& md, const ReportInput& in) {
  if (in.file->regions.empty()) return;
  md += "## Regions of attraction\n\n"
        "An estimate, not a proof: each region is sampled on a grid of initial states, one run per grid point, and "
        "a converged point says nothing of the states between it and its neighbours, where the true region may "
        "have holes or end sooner; a start that converges more slowly than the run lasts is counted as not "
        "converged. The pictures draw one panel per value of the grid's third state: a filled square per "
        "converged start and a filled triangle per start converged after a full roll, coloured by the settling "
        "time, a black cross where the aircraft is tumbling, an open circle for any other start.\n\n";
  for (const auto& region : in.file->regions) write_region(md, in, region);
}

void write_regions_json(lawsim::JsonWriter& j, const ReportInput& in) {
  j.begin_array();
  for (std::size_t i = 0; i < in.region_jobs->size(); ++i) {
    const RegionJob& job = (*in.region_jobs)[i];
    const RegionResult& result = (*in.region_results)[i];
    j.begin_object();
    j.key("region").string(job.region->name);
    j.key("law").string(job.law->name);
    j.key("sweep").begin_object();
    for (const auto& [name, value] : job.point.values) j.key(name).number(value);
    j.end_object();
    j.key("method").string(job.region->method.label());
    j.key("duration").number(job.region->duration);
    j.key("grid").begin_array();
    for (const auto& axis : job.region->axes) {
      j.begin_object();
      j.key("state").string(axis.state);
      j.key("from").number(axis.from);
      j.key("to").number(axis.to);
      j.key("count").integer(axis.count);
      j.end_object();
    }
    j.end_array();
    j.key("starts").integer(static_cast<long long>(result.cells.size()));  // grid points
    for (const auto verdict : kRunClasses) j.key(lawsim::to_string(verdict)).integer(static_cast<long long>(result.count(verdict)));
    j.key("roll_left_band").integer(static_cast<long long>(result.count_left_band()));
    j.key("converged_fraction").number(result.converged_fraction());
    j.key("median_settling_time").number(median_settling(result));
    j.key("csv").string(job.stem + ".csv");
    j.key("image");
    if (in.region_images->empty()) {
      j.null();
    } else {
      j.string((*in.region_images)[i].path);
    }
    j.end_object();
  }
  j.end_array();
}

}  // namespace lawrun

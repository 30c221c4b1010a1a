// The figure sets of the report: per scenario and plot point, the panels the thesis shows
// (horizontal and vertical displacement and velocity, roll angle and rate, phase portraits, the
// laws' monitors — sliding surfaces or error coordinates — and the inputs), each law's run by
// the scenario's plot method overlaid: the true plant's runs solid, the design model's dashed.
//
// The regions of attraction get a picture per law and sweep point (build_region_pictures).
//
// The gnuplot text lives in Mustache templates (templates/plots/figures.gp.mustache and
// region.gp.mustache); the code only decides what goes in them: figures.cpp for the scenarios,
// region_pictures.cpp for the regions, gnuplot.cpp for what both share and for running gnuplot. Scripts refer to the CSV files
// and write the PNGs relative to the output folder, and are run there by gnuplot as a child
// process.
//
// Axis ranges: a diverging run would squash every other trace into a flat line, so each panel's
// range is fitted to the runs that did not diverge (the diverging ones leave the frame, and say
// so in the legend); only when all of them diverged is gnuplot left to autoscale. A roll angle
// beyond a full turn is drawn wrapped into (-pi, pi], the panel title saying how far it went.
// Axes carry the spec's units ("x [m]", "t [s]"); a run whose curves coincide with an earlier
// one's in every panel of a figure says so in the legend (it hides them).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "lawrun/report/report.hpp"

namespace lawrun {

// `text` for the inside of a single-quoted gnuplot string, where gnuplot substitutes nothing (no
// backquotes, no @macros, no backslash escapes: all of these work in double quotes) and only the
// quote itself is special: it becomes the typographic ’ (a doubled quote, gnuplot's escape, is
// not scanned reliably), and line breaks and other control characters, which would end the
// command, become spaces. The
// templates insert every value ({{value}}) so; a template must not use {{{value}}} or {{&value}},
// nor a value outside quotes. The terminals are noenhanced, so that {, }, ^, _, @, & and ~ in a
// label are drawn as written.
std::string gnuplot_quoted(const std::string& text);

// gnuplot could not be started or failed.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PlotScript {
  std::string path;  // relative to the output folder, e.g. "plots/fig4_1_eps0.1_g1.gp"
  std::string text;
  PlotSet set;       // the images it draws
};

// The scripts for every scenario at every plot point of the file, rendered from `template_text`
// (ReportInput's plots member is not used). The runs' CSVs are read back from `out_dir` to find
// traces that coincide (the legend says so: one would hide the other).
std::vector<PlotScript> build_plot_scripts(const ReportInput& in, const std::string& template_text,
                                           const std::string& out_dir);

// The picture of one region job: a panel per value of the grid's third state, each start a point
// at its first two states in the colour of its run class (converged ones in greens by settling
// time), a legend entry with the count per class.
struct RegionPicture {
  std::string script_path;  // relative to the output folder, e.g. "plots/region_roa_eps0.1_g1_pvtol.flat_bs.gp"
  std::string script;
  PlotImage image;
};

// One picture per job of ReportInput's region_jobs (parallel to it), rendered from
// `template_text` (templates/plots/region.gp.mustache).
std::vector<RegionPicture> build_region_pictures(const ReportInput& in, const std::string& template_text);

// Runs `gnuplot script` in `working_dir`. Throws PlotError naming the script if gnuplot cannot be
// started (not installed: the message says so) or exits unsuccessfully.
void run_gnuplot(const std::string& gnuplot, const std::string& script, const std::string& working_dir);

}  // namespace lawrun

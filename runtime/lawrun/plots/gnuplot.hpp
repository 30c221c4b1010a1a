// What the report's two kinds of picture share (figures.cpp: the scenarios' figures;
// region_pictures.cpp: the regions of attraction): a gnuplot template rendered with every value
// quoted, axis ranges, and titles broken into lines that fit the image. gnuplot_quoted and
// run_gnuplot, the public part, are declared in plots.hpp.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <mstch/mstch.hpp>

namespace lawrun::plotting {

struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

// A template's range: {lo, hi}, or false when gnuplot is to autoscale.
mstch::node range_node(const std::optional<Range>& range);

// Rough width of a character of the titles' font (pngcairo, sans, 12 pt), in pixels: a title is
// broken into lines that fit its image.
constexpr double kTitleCharPixels = 9.5;

// `text` broken at spaces into lines of at most `max_chars` characters (a longer word gets a line
// of its own), for a title that must fit its image. Each break replaces one space: the lines
// joined by spaces are `text`. Characters are counted as drawn (UTF-8 aware).
std::vector<std::string> wrapped_lines(const std::string& text, double max_chars);

// A title as the templates' title_lines: each line a single-quoted string, joined by newlines.
mstch::array title_lines(const std::vector<std::string>& lines);

// Every {{value}} of the templates lands inside a single-quoted gnuplot string (gnuplot_quoted).
std::string render_gnuplot(const std::string& template_text, const mstch::map& context);

}  // namespace lawrun::plotting

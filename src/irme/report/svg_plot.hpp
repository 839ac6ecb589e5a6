// irme/report/svg_plot.hpp — small, dependency-free SVG charts for irme's reports.
//
// A Plot is one panel with axes (linear or log10), a title, axis labels, a legend and any
// number of series drawn as lines, markers, or both. render_svg() returns a complete SVG
// document; render_svg_panels() lays several panels out in a grid in one document (e.g. one
// panel per MDD depth). Text is at least 12 px at the default 640×420 panel size so that a plot
// is readable without zooming. Non-finite points (and non-positive ones on a log axis) are
// skipped, never drawn as garbage.
//
// Example:
//   irme::report::Plot p;
//   p.title = "Master curve"; p.x_label = "reduced time (s)"; p.y_label = "modulus (MPa)";
//   p.log_x = p.log_y = true;
//   p.series.emplace_back("fit", xs, ys, irme::report::SeriesStyle::line);
//   irme::io::write_file_atomically("mc.svg", irme::report::render_svg(p));
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace irme::report {

enum class SeriesStyle { line, markers, line_and_markers, dashed_line };

struct Series {
  Series() = default;
  Series(std::string label_, std::vector<double> x_, std::vector<double> y_,
         SeriesStyle style_ = SeriesStyle::line, int color_index_ = -1)
      : label(std::move(label_)), x(std::move(x_)), y(std::move(y_)), style(style_), color_index(color_index_) {}

  std::string label;          // legend text; empty = not in the legend
  std::vector<double> x;      // same length as y
  std::vector<double> y;
  SeriesStyle style = SeriesStyle::line;
  std::string color;          // CSS colour; empty = next colour of the palette
  int color_index = -1;       // >= 0 picks palette entry explicitly (pair a line with its markers)
};

struct Plot {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = false;
  bool log_y = false;
  // Optional fixed axis ranges (in data units); NaN = automatic.
  double x_min = std::numeric_limits<double>::quiet_NaN();
  double x_max = std::numeric_limits<double>::quiet_NaN();
  double y_min = std::numeric_limits<double>::quiet_NaN();
  double y_max = std::numeric_limits<double>::quiet_NaN();
  std::vector<Series> series;
  int width_px = 640;
  int height_px = 420;
};

std::string render_svg(const Plot& plot);
std::string render_svg_panels(const std::vector<Plot>& panels, int columns, const std::string& title = "");

}  // namespace irme::report

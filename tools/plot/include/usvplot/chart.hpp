#pragma once
/// @file chart.hpp
/// Charts as plain data, and the functions that save them as SVG or PNG (chosen by the file
/// extension, ".svg" or ".png"). Every save validates its input first and throws
/// usv::InputError naming the chart, the series and the field; the file is written atomically,
/// so a failed save leaves whatever was at `path` untouched.

#include "usvplot/color.hpp"

#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace usv::plot {

/// Fixed axis limits; an unset end follows the data (with a 5 % margin, as matplotlib).
struct Limits {
  std::optional<double> min, max;
};

// ---- line charts -------------------------------------------------------------------------

/// One line; `lower`/`upper` (both empty or both of x's length) shade a band around it, e.g.
/// mean +- std or min-max over seeds. Non-finite y values leave a gap.
struct Series {
  std::string label;  // empty: not in the legend
  std::vector<double> x, y, lower, upper;
  std::optional<Color> color;  // unset: the next colour of the cycle
  double line_width = 1.5;
};

struct LineChart {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  Limits x_limits, y_limits;
};

// ---- grouped bar charts ------------------------------------------------------------------

/// One bar per category; `lower`/`upper` (both empty or one per category) draw error bars from
/// lower to upper (absolute values, not offsets). A non-finite value draws no bar.
struct BarSeries {
  std::string label;
  std::vector<double> values, lower, upper;
  std::optional<Color> color;
};

struct BarChart {
  std::string title, x_label, y_label;
  std::vector<std::string> categories;  // groups along x
  std::vector<BarSeries> series;        // bars within each group
  Limits y_limits;                      // unset min: 0 when every value is >= 0
};

// ---- heat maps ---------------------------------------------------------------------------

/// values[row][column], row 0 at the top (like a table). Non-finite cells are grey, unlabelled.
struct HeatMap {
  std::string title, x_label, y_label, colorbar_label;
  std::vector<std::string> row_labels, column_labels;
  std::vector<std::vector<double>> values;
  Limits value_limits;      // colour scale; unset ends follow the data
  bool cell_labels = true;  // print each value in its cell
  int decimals = 2;         // of the cell labels
};

// ---- top-down scenes ---------------------------------------------------------------------

/// Shapes in world coordinates (metres, x east, y north); the axes keep one metre the same
/// length on both. Items with the same non-empty label share one legend entry.
struct Circle {
  double x = 0, y = 0, radius = 1;
  std::string label;
  std::optional<Color> color;  // unset: grey
};

/// A rectangle centred at (x, y), `length` along its heading, heading in radians from +x
/// counter-clockwise (a hull seen from above).
struct RotatedRect {
  double x = 0, y = 0, length = 1, width = 0.5, heading = 0;
  std::string label;
  std::optional<Color> color;  // unset: the first colour of the cycle
};

struct Polyline {
  std::string label;
  std::vector<double> x, y;
  std::optional<Color> color;  // unset: the next colour of the cycle
  double line_width = 1.5;
  bool dashed = false;
};

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond, kStar, kCross };

struct Marker {
  std::string label;
  double x = 0, y = 0;
  MarkerShape shape = MarkerShape::kCircle;
  std::optional<Color> color;  // unset: the next colour of the cycle after the polylines
  double size = 9;             // points, across
};

struct Scene {
  std::string title, x_label = "x (m)", y_label = "y (m)";
  std::vector<Circle> circles;
  std::vector<RotatedRect> rects;
  std::vector<Polyline> paths;
  std::vector<Marker> markers;
  Limits x_limits, y_limits;  // the shorter side is widened to keep the aspect equal
};

// ---- figures -----------------------------------------------------------------------------

using Panel = std::variant<LineChart, BarChart, HeatMap, Scene>;

/// Panels on a grid, filled row by row. Sizes are in points (1/72 in); a PNG has
/// png_scale pixels per point.
struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 0;  // 0: all panels in one row
  double panel_width = 520, panel_height = 380;
  double png_scale = 2;
};

/// Saves `figure` to `path` (.svg or .png).
void save_figure(const Figure& figure, const std::string& path);

/// Saves one chart as a one-panel figure of the default size.
void save_chart(const LineChart& chart, const std::string& path);
void save_chart(const BarChart& chart, const std::string& path);
void save_chart(const HeatMap& chart, const std::string& path);
void save_chart(const Scene& chart, const std::string& path);

/// The encoded file save_figure would write for a path with extension `extension`
/// ("svg" or "png"), for callers that store it themselves.
std::string render_figure(const Figure& figure, const std::string& extension);

}  // namespace usv::plot

#pragma once
// Axes of a panel: limits and ticks, the layout of the plot area inside its panel, the
// data-to-page mapping, and the furniture (grid, frame, ticks, labels, title, legend).

#include "canvas.hpp"
#include "usvplot/chart.hpp"

#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace usv::plot::detail {

inline constexpr double kTickLength = 3.5;  // [pt] of a tick mark, on axes and colour bars
inline constexpr double kTickPad = 3.5;     // [pt] between a tick mark and its label

/// One axis: its view limits and labelled ticks.
struct AxisSpec {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  std::vector<std::string> labels;  // one per tick
  bool grid = true;                 // grid lines at the ticks
};

/// The extent of the finite values seen.
struct DataRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (v == v && v - v == 0) {  // finite
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  bool empty() const { return lo > hi; }
};

/// Limits around `data` with matplotlib's 5 % margins, ends in `fixed` taking precedence. With
/// `sticky_zero` a range starting at >= 0 starts at exactly 0 (bars stand on the axis).
AxisSpec auto_axis(DataRange data, const Limits& fixed, bool sticky_zero = false);

// Room per tick, in points, along x (labels such as "150k" side by side) and along y (one line
// of text each); about matplotlib's tick density. At most 10 ticks either way.
inline constexpr double kXTickSpacing = 55;
inline constexpr double kYTickSpacing = 30;

/// Fills axis.ticks and axis.labels with nice ticks for an axis `length` points long, at most
/// one per `spacing` points (3 to 10 ticks).
void set_nice_ticks(AxisSpec& axis, double length, double spacing);

/// Categories at 0, 1, ..., n - 1, limits -0.5 and n - 0.5, no grid.
AxisSpec categorical_axis(const std::vector<std::string>& names);

struct Titles {
  std::string title, x_label, y_label;
};

/// The plot area inside `area` that leaves room for the title, the axis labels and the tick
/// labels of x and y, and `right_reserve` points on the right (a colour bar).
Box layout(const Canvas& canvas, const Box& area, const Titles& titles, const AxisSpec& x,
           const AxisSpec& y, double right_reserve = 0);

enum class LegendKind { kLine, kPatch, kMarker };

struct LegendEntry {
  std::string label;
  Color color;
  LegendKind kind = LegendKind::kLine;
  bool band = false;  // a line drawn over its shaded band
  double line_width = 1.5;
  bool dashed = false;
  MarkerShape marker = MarkerShape::kCircle;
};

inline LegendEntry legend_entry(const std::string& label, const Color& color, LegendKind kind) {
  LegendEntry e;
  e.label = label;
  e.color = color;
  e.kind = kind;
  return e;
}

/// Draws a filled marker centred at (x, y), `size` points across.
void draw_marker(const Canvas& canvas, MarkerShape shape, double x, double y, double size,
                 const Color& color);

class Axes {
 public:
  Axes(const Canvas& canvas, const Box& plot, AxisSpec x, AxisSpec y);

  double px(double x) const { return plot_.x + (x - x_.lo) / (x_.hi - x_.lo) * plot_.w; }
  double py(double y) const { return plot_.y + (y_.hi - y) / (y_.hi - y_.lo) * plot_.h; }
  const Box& box() const { return plot_; }

  /// Light grid lines at the ticks (drawn first, under the data).
  void grid() const;
  /// Restricts drawing to the plot area until unclip().
  void clip() const;
  void unclip() const;
  /// Frame, outward ticks, tick labels, axis labels and title.
  void decorate(const Titles& titles) const;
  /// A legend in the corner covering the fewest of `points` (page coordinates), as
  /// matplotlib's loc="best". Nothing when `entries` is empty.
  void legend(const std::vector<LegendEntry>& entries,
              const std::vector<std::pair<double, double>>& points) const;

 private:
  const Canvas& canvas_;
  Box plot_;
  AxisSpec x_, y_;
};

}  // namespace usv::plot::detail

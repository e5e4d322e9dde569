// Grouped bar charts with error bars (usvplot/chart.hpp: BarChart).
#include "axes.hpp"
#include "panels.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>

namespace usv::plot::detail {
namespace {

// A group takes 80 % of its slot, as matplotlib's default bar width, split among the series.
constexpr double kGroupWidth = 0.8;

// Where the bars of a group stand: side by side in the group's share of its slot.
struct Slots {
  double width;  // of one bar, in category units
  double centre(std::size_t group, std::size_t series) const {
    return static_cast<double>(group) - kGroupWidth / 2 +
           (static_cast<double>(series) + 0.5) * width;
  }
};

// The values and error bars, and 0 when no value is negative (bars stand on the axis).
DataRange value_range(const BarChart& chart) {
  DataRange yr;
  bool all_positive = true;
  for (const BarSeries& s : chart.series) {
    for (const double v : s.values) {
      yr.add(v);
      all_positive &= !(v < 0);
    }
    for (const double v : s.lower) yr.add(v);
    for (const double v : s.upper) yr.add(v);
  }
  if (all_positive) yr.add(0);
  return yr;
}

// The bars, each noted in `points` along its edges so that the legend avoids all of it.
void draw_bars(const Canvas& canvas, const Axes& axes, const AxisSpec& y, const BarChart& chart,
               const Slots& slots, const std::vector<Color>& colors,
               std::vector<std::pair<double, double>>& points) {
  cairo_t* cr = canvas.cr();
  const double base = axes.py(std::clamp(0.0, y.lo, y.hi));
  for (std::size_t j = 0; j < chart.series.size(); ++j) {
    const BarSeries& s = chart.series[j];
    cairo_new_path(cr);
    for (std::size_t g = 0; g < chart.categories.size(); ++g) {
      if (!std::isfinite(s.values[g])) continue;
      const double left = axes.px(slots.centre(g, j) - slots.width / 2);
      const double right = axes.px(slots.centre(g, j) + slots.width / 2);
      const double top = axes.py(s.values[g]);
      cairo_rectangle(cr, left, std::min(top, base), right - left, std::abs(base - top));
      for (int k = 0; k <= 4; ++k) {  // the legend avoids the bars, not just their tops
        points.emplace_back(left + (right - left) * k / 4, top);
        points.emplace_back((left + right) / 2, top + (base - top) * k / 4);
      }
    }
    canvas.set_color(colors[j]);
    cairo_fill(cr);
  }
}

// Error bars on top of every bar, black with caps, as matplotlib's errorbar defaults.
void draw_error_bars(const Canvas& canvas, const Axes& axes, const BarChart& chart,
                     const Slots& slots, std::vector<std::pair<double, double>>& points) {
  cairo_t* cr = canvas.cr();
  cairo_set_line_width(cr, 1);
  canvas.set_color(Color{0.15, 0.15, 0.15, 1});
  const double cap = std::min(4.0, 0.25 * (axes.px(slots.width) - axes.px(0)));
  for (std::size_t j = 0; j < chart.series.size(); ++j) {
    const BarSeries& s = chart.series[j];
    for (std::size_t g = 0; g < s.lower.size(); ++g) {
      if (!std::isfinite(s.lower[g]) || !std::isfinite(s.upper[g])) continue;
      const double cx = axes.px(slots.centre(g, j));
      const double lo = axes.py(s.lower[g]);
      const double hi = axes.py(s.upper[g]);
      cairo_move_to(cr, cx, lo);
      cairo_line_to(cr, cx, hi);
      cairo_move_to(cr, cx - cap, lo);
      cairo_line_to(cr, cx + cap, lo);
      cairo_move_to(cr, cx - cap, hi);
      cairo_line_to(cr, cx + cap, hi);
      points.emplace_back(cx, hi);
    }
  }
  cairo_stroke(cr);
}

std::vector<LegendEntry> legend_entries(const BarChart& chart, const std::vector<Color>& colors) {
  std::vector<LegendEntry> entries;
  for (std::size_t j = 0; j < chart.series.size(); ++j) {
    if (chart.series[j].label.empty()) continue;
    LegendEntry e;
    e.label = chart.series[j].label;
    e.color = colors[j];
    e.kind = LegendKind::kPatch;
    entries.push_back(e);
  }
  return entries;
}

}  // namespace

void validate(const BarChart& chart) {
  const std::string name = describe("bar chart", chart.title);
  const std::string categories = std::to_string(chart.categories.size());
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const BarSeries& s = chart.series[i];
    const std::string where = name + ": series " + std::to_string(i) +
                              (s.label.empty() ? "" : " (\"" + s.label + "\")") + ": ";
    if (s.values.size() != chart.categories.size()) {
      throw InputError(where + "values has " + std::to_string(s.values.size()) + " entries, " +
                       categories + " categories");
    }
    if (s.lower.size() != s.upper.size()) {
      throw InputError(where + "lower and upper must both be given or both be empty");
    }
    if (!s.lower.empty() && s.lower.size() != chart.categories.size()) {
      throw InputError(where + "error bars have " + std::to_string(s.lower.size()) + " entries, " +
                       categories + " categories");
    }
  }
}

void draw(const Canvas& canvas, const Box& area, const BarChart& chart) {
  const std::size_t n = std::max<std::size_t>(chart.series.size(), 1);
  const Slots slots{kGroupWidth / static_cast<double>(n)};

  AxisSpec x = categorical_axis(chart.categories);
  AxisSpec y = auto_axis(value_range(chart), chart.y_limits, /*sticky_zero=*/true);
  const Titles titles{chart.title, chart.x_label, chart.y_label};
  Box plot = area;
  for (int pass = 0; pass < 2; ++pass) {
    set_nice_ticks(y, plot.h, kYTickSpacing);
    plot = layout(canvas, area, titles, x, y);
  }
  const Axes axes(canvas, plot, x, y);
  axes.grid();

  std::vector<Color> colors;
  std::size_t next = 0;
  for (const BarSeries& s : chart.series)
    colors.push_back(s.color ? *s.color : cycle_color(next++));
  std::vector<std::pair<double, double>> points;
  axes.clip();
  draw_bars(canvas, axes, y, chart, slots, colors, points);
  draw_error_bars(canvas, axes, chart, slots, points);
  axes.unclip();
  axes.decorate(titles);
  axes.legend(legend_entries(chart, colors), points);
}

}  // namespace usv::plot::detail

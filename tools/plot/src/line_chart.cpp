// Line charts with shaded bands (usvplot/chart.hpp: LineChart).
#include "axes.hpp"
#include "panels.hpp"

#include "usv/error.hpp"

#include <cmath>

namespace usv::plot::detail {
namespace {

// Traces y(x) with a new sub-path after every gap, so one series is one stroke (one SVG path).
void trace(cairo_t* cr, const Axes& axes, const std::vector<double>& x,
           const std::vector<double>& y) {
  bool drawing = false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      drawing = false;
      continue;
    }
    if (drawing) {
      cairo_line_to(cr, axes.px(x[i]), axes.py(y[i]));
    } else {
      cairo_move_to(cr, axes.px(x[i]), axes.py(y[i]));
      drawing = true;
    }
  }
}

// The band between lower and upper, one closed sub-path per run of finite points.
void trace_band(cairo_t* cr, const Axes& axes, const Series& s) {
  std::size_t i = 0;
  while (i < s.x.size()) {
    auto ok = [&](std::size_t k) {
      return std::isfinite(s.x[k]) && std::isfinite(s.lower[k]) && std::isfinite(s.upper[k]);
    };
    if (!ok(i)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < s.x.size() && ok(end)) ++end;
    cairo_move_to(cr, axes.px(s.x[i]), axes.py(s.upper[i]));
    for (std::size_t k = i + 1; k < end; ++k)
      cairo_line_to(cr, axes.px(s.x[k]), axes.py(s.upper[k]));
    for (std::size_t k = end; k-- > i;) cairo_line_to(cr, axes.px(s.x[k]), axes.py(s.lower[k]));
    cairo_close_path(cr);
    i = end;
  }
}

}  // namespace

void validate(const LineChart& chart) {
  const std::string name = describe("line chart", chart.title);
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const Series& s = chart.series[i];
    const std::string where = name + ": series " + std::to_string(i) +
                              (s.label.empty() ? "" : " (\"" + s.label + "\")") + ": ";
    auto count = [](const std::vector<double>& v) { return std::to_string(v.size()); };
    if (s.y.size() != s.x.size()) {
      throw InputError(where + "y has " + count(s.y) + " values, x has " + count(s.x));
    }
    if (s.lower.size() != s.upper.size()) {
      throw InputError(where + "lower has " + count(s.lower) + " values, upper has " +
                       count(s.upper) + " (a band needs both)");
    }
    if (!s.lower.empty() && s.lower.size() != s.x.size()) {
      throw InputError(where + "the band has " + count(s.lower) + " values, x has " + count(s.x));
    }
    if (!(s.line_width > 0)) throw InputError(where + "line_width must be > 0");
  }
}

void draw(const Canvas& canvas, const Box& area, const LineChart& chart) {
  DataRange xr, yr;
  for (const Series& s : chart.series) {
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.y[i])) continue;
      xr.add(s.x[i]);
      yr.add(s.y[i]);
    }
    for (const double v : s.lower) yr.add(v);
    for (const double v : s.upper) yr.add(v);
  }
  AxisSpec x = auto_axis(xr, chart.x_limits);
  AxisSpec y = auto_axis(yr, chart.y_limits);
  const Titles titles{chart.title, chart.x_label, chart.y_label};
  // Ticks depend on the plot size and the plot size on the tick labels: two passes settle it.
  Box plot = area;
  for (int pass = 0; pass < 2; ++pass) {
    set_nice_ticks(x, plot.w, kXTickSpacing);
    set_nice_ticks(y, plot.h, kYTickSpacing);
    plot = layout(canvas, area, titles, x, y);
  }
  const Axes axes(canvas, plot, x, y);
  axes.grid();

  cairo_t* cr = canvas.cr();
  std::vector<Color> colors;
  std::size_t next = 0;
  for (const Series& s : chart.series) colors.push_back(s.color ? *s.color : cycle_color(next++));
  axes.clip();
  // Bands first, all of them, so no band hides another series' line.
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const Series& s = chart.series[i];
    if (s.lower.empty()) continue;
    cairo_new_path(cr);
    trace_band(cr, axes, s);
    canvas.set_color(with_alpha(colors[i], 0.2 * colors[i].a));
    cairo_fill(cr);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const Series& s = chart.series[i];
    cairo_new_path(cr);
    trace(cr, axes, s.x, s.y);
    canvas.set_color(colors[i]);
    cairo_set_line_width(cr, s.line_width);
    cairo_stroke(cr);
  }
  axes.unclip();
  axes.decorate(titles);

  std::vector<LegendEntry> entries;
  std::vector<std::pair<double, double>> points;
  for (std::size_t i = 0; i < chart.series.size(); ++i) {
    const Series& s = chart.series[i];
    for (std::size_t k = 0; k < s.x.size(); ++k) {
      points.emplace_back(axes.px(s.x[k]), axes.py(s.y[k]));
      if (!s.lower.empty()) {
        points.emplace_back(axes.px(s.x[k]), axes.py(s.lower[k]));
        points.emplace_back(axes.px(s.x[k]), axes.py(s.upper[k]));
      }
    }
    if (s.label.empty()) continue;
    LegendEntry e;
    e.label = s.label;
    e.color = colors[i];
    e.band = !s.lower.empty();
    e.line_width = s.line_width;
    entries.push_back(e);
  }
  axes.legend(entries, points);
}

}  // namespace usv::plot::detail

// Top-down scenes with equal-aspect axes (usvplot/chart.hpp: Scene).
#include "axes.hpp"
#include "panels.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>

namespace usv::plot::detail {
namespace {

const Color kObstacle{0.45, 0.45, 0.45, 1};

// The corners of a rotated rectangle, counter-clockwise from the bow's port side.
std::array<std::pair<double, double>, 4> corners(const RotatedRect& r) {
  const double c = std::cos(r.heading), s = std::sin(r.heading);
  const double a = r.length / 2, b = r.width / 2;
  std::array<std::pair<double, double>, 4> out;
  const double local[4][2] = {{a, b}, {-a, b}, {-a, -b}, {a, -b}};
  for (int k = 0; k < 4; ++k) {
    out[k] = {r.x + c * local[k][0] - s * local[k][1], r.y + s * local[k][0] + c * local[k][1]};
  }
  return out;
}

// Widens the shorter of the two ranges about its centre so one metre is as long on x as on y.
void equalize(AxisSpec& x, AxisSpec& y, const Box& plot) {
  const double per_point = std::max((x.hi - x.lo) / plot.w, (y.hi - y.lo) / plot.h);
  const double xc = (x.lo + x.hi) / 2, yc = (y.lo + y.hi) / 2;
  x.lo = xc - per_point * plot.w / 2;
  x.hi = xc + per_point * plot.w / 2;
  y.lo = yc - per_point * plot.h / 2;
  y.hi = yc + per_point * plot.h / 2;
}

// The extent of the data: circles, rectangle corners, finite path points and markers.
void add_extent(const Scene& chart, DataRange& xr, DataRange& yr) {
  for (const Circle& c : chart.circles) {
    xr.add(c.x - c.radius);
    xr.add(c.x + c.radius);
    yr.add(c.y - c.radius);
    yr.add(c.y + c.radius);
  }
  for (const RotatedRect& r : chart.rects) {
    for (const auto& [px, py] : corners(r)) {
      xr.add(px);
      yr.add(py);
    }
  }
  for (const Polyline& p : chart.paths) {
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i])) continue;
      xr.add(p.x[i]);
      yr.add(p.y[i]);
    }
  }
  for (const Marker& m : chart.markers) {
    xr.add(m.x);
    yr.add(m.y);
  }
}

struct EqualAxes {
  AxisSpec x, y;
  Box plot;
};

// Equal aspect needs the plot size, which needs the tick labels of the widened ranges.
EqualAxes equal_axes(const Canvas& canvas, const Box& area, const Titles& titles,
                     const AxisSpec& x_data, const AxisSpec& y_data) {
  EqualAxes e{x_data, y_data, area};
  for (int pass = 0; pass < 3; ++pass) {
    e.x = x_data;
    e.y = y_data;
    equalize(e.x, e.y, e.plot);
    set_nice_ticks(e.x, e.plot.w, kXTickSpacing);
    set_nice_ticks(e.y, e.plot.h, kYTickSpacing);
    e.plot = layout(canvas, area, titles, e.x, e.y);
  }
  e.x = x_data;
  e.y = y_data;
  equalize(e.x, e.y, e.plot);
  set_nice_ticks(e.x, e.plot.w, kXTickSpacing);
  set_nice_ticks(e.y, e.plot.h, kYTickSpacing);
  return e;
}

// The legend's entries, each label once, and the points (page coordinates) it should not cover.
struct LegendList {
  std::vector<LegendEntry> entries;
  std::set<std::string> listed;
  std::vector<std::pair<double, double>> points;
  void list(const std::string& label, const LegendEntry& e) {
    if (!label.empty() && listed.insert(label).second) entries.push_back(e);
  }
};

void draw_circles(const Canvas& canvas, const Axes& axes, const Scene& chart, LegendList& legend) {
  cairo_t* cr = canvas.cr();
  for (const Circle& c : chart.circles) {
    const Color color = c.color ? *c.color : kObstacle;
    cairo_new_path(cr);
    cairo_arc(cr, axes.px(c.x), axes.py(c.y), axes.px(c.x + c.radius) - axes.px(c.x), 0,
              2 * std::numbers::pi);
    canvas.set_color(with_alpha(color, 0.55 * color.a));
    cairo_fill_preserve(cr);
    canvas.set_color(color);
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    legend.points.emplace_back(axes.px(c.x), axes.py(c.y));
    legend.list(c.label,
                legend_entry(c.label, with_alpha(color, 0.55 * color.a), LegendKind::kPatch));
  }
}

void draw_rects(const Canvas& canvas, const Axes& axes, const Scene& chart, LegendList& legend) {
  cairo_t* cr = canvas.cr();
  for (const RotatedRect& r : chart.rects) {
    const Color color = r.color ? *r.color : cycle_color(0);
    cairo_new_path(cr);
    for (const auto& [px, py] : corners(r)) cairo_line_to(cr, axes.px(px), axes.py(py));
    cairo_close_path(cr);
    canvas.set_color(with_alpha(color, 0.8 * color.a));
    cairo_fill_preserve(cr);
    canvas.set_color(Color{0, 0, 0, 0.7});
    cairo_set_line_width(cr, 0.6);
    cairo_stroke(cr);
    legend.points.emplace_back(axes.px(r.x), axes.py(r.y));
    legend.list(r.label,
                legend_entry(r.label, with_alpha(color, 0.8 * color.a), LegendKind::kPatch));
  }
}

// `next`: the colour cycle's next index, shared with the markers.
void draw_paths(const Canvas& canvas, const Axes& axes, const Scene& chart, std::size_t& next,
                LegendList& legend) {
  cairo_t* cr = canvas.cr();
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const Polyline& p : chart.paths) {
    const Color color = p.color ? *p.color : cycle_color(next++);
    cairo_new_path(cr);
    bool drawing = false;
    for (std::size_t i = 0; i < p.x.size(); ++i) {
      if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i])) {
        drawing = false;
        continue;
      }
      const double px = axes.px(p.x[i]), py = axes.py(p.y[i]);
      legend.points.emplace_back(px, py);
      if (drawing) {
        cairo_line_to(cr, px, py);
      } else {
        cairo_move_to(cr, px, py);
        drawing = true;
      }
    }
    canvas.set_color(color);
    cairo_set_line_width(cr, p.line_width);
    const double dashes[] = {3.7 * p.line_width, 1.6 * p.line_width};
    cairo_set_dash(cr, p.dashed ? dashes : nullptr, p.dashed ? 2 : 0, 0);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    LegendEntry e = legend_entry(p.label, color, LegendKind::kLine);
    e.line_width = p.line_width;
    e.dashed = p.dashed;
    legend.list(p.label, e);
  }
}

void draw_markers(const Canvas& canvas, const Axes& axes, const Scene& chart, std::size_t& next,
                  LegendList& legend) {
  for (const Marker& m : chart.markers) {
    const Color color = m.color ? *m.color : cycle_color(next++);
    draw_marker(canvas, m.shape, axes.px(m.x), axes.py(m.y), m.size, color);
    legend.points.emplace_back(axes.px(m.x), axes.py(m.y));
    LegendEntry e = legend_entry(m.label, color, LegendKind::kMarker);
    e.marker = m.shape;
    legend.list(m.label, e);
  }
}

}  // namespace

void validate(const Scene& chart) {
  const std::string name = describe("scene", chart.title);
  for (std::size_t i = 0; i < chart.circles.size(); ++i) {
    const Circle& c = chart.circles[i];
    if (!std::isfinite(c.x) || !std::isfinite(c.y) || !(c.radius > 0) || !std::isfinite(c.radius)) {
      throw InputError(name + ": circle " + std::to_string(i) +
                       ": needs a finite centre and a radius > 0");
    }
  }
  for (std::size_t i = 0; i < chart.rects.size(); ++i) {
    const RotatedRect& r = chart.rects[i];
    if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.heading) ||
        !(r.length > 0) || !(r.width > 0) || !std::isfinite(r.length) || !std::isfinite(r.width)) {
      throw InputError(name + ": rect " + std::to_string(i) +
                       ": needs a finite centre and heading, and length and width > 0");
    }
  }
  for (std::size_t i = 0; i < chart.paths.size(); ++i) {
    const Polyline& p = chart.paths[i];
    if (p.x.size() != p.y.size()) {
      throw InputError(name + ": path " + std::to_string(i) +
                       (p.label.empty() ? "" : " (\"" + p.label + "\")") + ": y has " +
                       std::to_string(p.y.size()) + " values, x has " + std::to_string(p.x.size()));
    }
    if (!(p.line_width > 0)) {
      throw InputError(name + ": path " + std::to_string(i) + ": line_width must be > 0");
    }
  }
  for (std::size_t i = 0; i < chart.markers.size(); ++i) {
    const Marker& m = chart.markers[i];
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !(m.size > 0)) {
      throw InputError(name + ": marker " + std::to_string(i) +
                       ": needs a finite position and a size > 0");
    }
  }
}

void draw(const Canvas& canvas, const Box& area, const Scene& chart) {
  DataRange xr, yr;
  add_extent(chart, xr, yr);
  const AxisSpec x_data = auto_axis(xr, chart.x_limits);
  const AxisSpec y_data = auto_axis(yr, chart.y_limits);
  const Titles titles{chart.title, chart.x_label, chart.y_label};
  const EqualAxes e = equal_axes(canvas, area, titles, x_data, y_data);
  const Axes axes(canvas, e.plot, e.x, e.y);
  axes.grid();

  LegendList legend;
  axes.clip();
  draw_circles(canvas, axes, chart, legend);
  draw_rects(canvas, axes, chart, legend);
  std::size_t next = 0;
  draw_paths(canvas, axes, chart, next, legend);
  draw_markers(canvas, axes, chart, next, legend);
  axes.unclip();
  axes.decorate(titles);
  axes.legend(legend.entries, legend.points);
}

}  // namespace usv::plot::detail

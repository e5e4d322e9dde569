// Heat maps with a colour bar and cell labels (usvplot/chart.hpp: HeatMap).
#include "axes.hpp"
#include "panels.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace usv::plot::detail {
namespace {

constexpr double kBarGap = 14;    // between the map and the colour bar
constexpr double kBarWidth = 14;  // of the colour bar

// Relative luminance (sRGB, without the gamma step: enough to pick black or white text).
double luminance(const Color& c) { return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b; }

std::string format_cell(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

// The colour scale's ends: the value limits where given, else the data's.
std::pair<double, double> value_range(const HeatMap& chart) {
  DataRange vr;
  for (const auto& row : chart.values) {
    for (const double v : row) vr.add(v);
  }
  if (vr.empty()) vr = DataRange{0, 1};
  double lo = chart.value_limits.min ? *chart.value_limits.min : vr.lo;
  double hi = chart.value_limits.max ? *chart.value_limits.max : vr.hi;
  if (!(hi > lo)) {  // a constant map: centre it in the scale
    lo -= 0.5;
    hi += 0.5;
  }
  return {lo, hi};
}

// The widest of the colour bar's tick labels [pt], measured in the tick font; the label font
// after.
double widest_label(const Canvas& canvas, const AxisSpec& bar) {
  canvas.set_font(kTickFont);
  double width = 0;
  for (const std::string& l : bar.labels) width = std::max(width, canvas.text_width(l));
  canvas.set_font(kLabelFont);
  return width;
}

void draw_cells(const Canvas& canvas, const Axes& axes, const HeatMap& chart, double lo,
                double hi) {
  cairo_t* cr = canvas.cr();
  const std::size_t rows = chart.row_labels.size();
  const double cell_w = axes.px(1) - axes.px(0);
  const double cell_h = axes.py(0) - axes.py(1);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < chart.column_labels.size(); ++c) {
      const double v = chart.values[r][c];
      const double yc = static_cast<double>(rows - 1 - r);
      const Color color =
          std::isfinite(v) ? viridis((v - lo) / (hi - lo)) : Color{0.85, 0.85, 0.85, 1};
      cairo_rectangle(cr, axes.px(static_cast<double>(c) - 0.5), axes.py(yc + 0.5), cell_w, cell_h);
      canvas.set_color(color);
      cairo_fill(cr);
    }
  }
}

// As large as the default font, smaller when the cells are too small for it.
void draw_cell_labels(const Canvas& canvas, const Axes& axes, const HeatMap& chart, double lo,
                      double hi) {
  const std::size_t rows = chart.row_labels.size();
  const double cell_w = axes.px(1) - axes.px(0);
  const double cell_h = axes.py(0) - axes.py(1);
  double widest = 0;
  canvas.set_font(kTickFont);
  for (const auto& row : chart.values) {
    for (const double v : row) {
      if (std::isfinite(v))
        widest = std::max(widest, canvas.text_width(format_cell(v, chart.decimals)));
    }
  }
  const double fit = widest > 0 ? kTickFont * 0.85 * cell_w / widest : kTickFont;
  canvas.set_font(std::min({kTickFont, fit, 0.45 * cell_h}));
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < chart.column_labels.size(); ++c) {
      const double v = chart.values[r][c];
      if (!std::isfinite(v)) continue;
      const bool dark = luminance(viridis((v - lo) / (hi - lo))) < 0.45;
      canvas.set_color(dark ? Color{1, 1, 1, 1} : Color{0, 0, 0, 1});
      canvas.text(format_cell(v, chart.decimals), axes.px(static_cast<double>(c)),
                  axes.py(static_cast<double>(rows - 1 - r)), HAlign::kCenter, VAlign::kMiddle);
    }
  }
}

// The colour bar: a gradient through the same stops, framed, with ticks on its right.
void draw_colour_bar(const Canvas& canvas, const Box& plot, const AxisSpec& bar, double label_width,
                     const std::string& title) {
  cairo_t* cr = canvas.cr();
  const double lo = bar.lo, hi = bar.hi;
  const Box b{plot.x + plot.w + kBarGap, plot.y, kBarWidth, plot.h};
  cairo_pattern_t* gradient = cairo_pattern_create_linear(0, b.y + b.h, 0, b.y);
  for (int k = 0; k <= 20; ++k) {
    const Color c = viridis(k / 20.0);
    cairo_pattern_add_color_stop_rgb(gradient, k / 20.0, c.r, c.g, c.b);
  }
  cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  cairo_set_source(cr, gradient);
  cairo_fill(cr);
  cairo_pattern_destroy(gradient);
  canvas.set_color(Color{0, 0, 0, 1});
  cairo_set_line_width(cr, 0.8);
  cairo_rectangle(cr, b.x, b.y, b.w, b.h);
  auto bar_y = [&](double v) { return b.y + (hi - v) / (hi - lo) * b.h; };
  for (const double t : bar.ticks) {
    cairo_move_to(cr, b.x + b.w, bar_y(t));
    cairo_line_to(cr, b.x + b.w + kTickLength, bar_y(t));
  }
  cairo_stroke(cr);
  canvas.set_font(kTickFont);
  for (std::size_t i = 0; i < bar.ticks.size(); ++i) {
    canvas.text(bar.labels[i], b.x + b.w + kTickLength + kTickPad, bar_y(bar.ticks[i]),
                HAlign::kLeft, VAlign::kMiddle);
  }
  canvas.set_font(kLabelFont);
  canvas.text(title, b.x + b.w + kTickLength + kTickPad + label_width + 4, b.y + b.h / 2,
              HAlign::kCenter, VAlign::kTop, std::numbers::pi / 2);
}

}  // namespace

void validate(const HeatMap& chart) {
  const std::string name = describe("heat map", chart.title);
  if (chart.values.size() != chart.row_labels.size()) {
    throw InputError(name + ": values has " + std::to_string(chart.values.size()) + " rows, " +
                     std::to_string(chart.row_labels.size()) + " row labels");
  }
  for (std::size_t r = 0; r < chart.values.size(); ++r) {
    if (chart.values[r].size() != chart.column_labels.size()) {
      throw InputError(name + ": row " + std::to_string(r) + " (\"" + chart.row_labels[r] +
                       "\") has " + std::to_string(chart.values[r].size()) + " values, " +
                       std::to_string(chart.column_labels.size()) + " column labels");
    }
  }
  if (chart.decimals < 0 || chart.decimals > 12) {
    throw InputError(name + ": decimals must be in [0, 12]");
  }
  if (chart.value_limits.min && chart.value_limits.max &&
      !(*chart.value_limits.min < *chart.value_limits.max)) {
    throw InputError(name + ": value_limits.min must be below value_limits.max");
  }
}

void draw(const Canvas& canvas, const Box& area, const HeatMap& chart) {
  const auto [lo, hi] = value_range(chart);
  AxisSpec bar;  // the colour bar is an axis of the values
  bar.lo = lo;
  bar.hi = hi;

  AxisSpec x = categorical_axis(chart.column_labels);
  // Row 0 at the top: rows are placed at y = rows - 1 - r, so the labels go in reverse.
  std::vector<std::string> reversed(chart.row_labels.rbegin(), chart.row_labels.rend());
  AxisSpec y = categorical_axis(reversed);
  const Titles titles{chart.title, chart.x_label, chart.y_label};

  set_nice_ticks(bar, area.h * 0.7, kYTickSpacing);
  const double bar_label_width = widest_label(canvas, bar);
  const double bar_title = chart.colorbar_label.empty() ? 0 : canvas.line_height() + 4;
  const double reserve = kBarGap + kBarWidth + kTickLength + kTickPad + bar_label_width + bar_title;
  const Box plot = layout(canvas, area, titles, x, y, reserve);
  const Axes axes(canvas, plot, x, y);

  draw_cells(canvas, axes, chart, lo, hi);
  if (chart.cell_labels) draw_cell_labels(canvas, axes, chart, lo, hi);
  axes.decorate(titles);
  draw_colour_bar(canvas, plot, bar, bar_label_width, chart.colorbar_label);
}

}  // namespace usv::plot::detail

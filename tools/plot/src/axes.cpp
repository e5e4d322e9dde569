// Axes: layout, mapping and furniture of a panel (axes.hpp). Sizes follow matplotlib's
// defaults: 0.8 pt frame and ticks, 3.5 pt outward ticks, 10 pt text, a 12 pt title.
#include "axes.hpp"

#include "usvplot/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace usv::plot::detail {
namespace {

constexpr double kLabelPad = 4;
constexpr double kTitlePad = 6;
constexpr double kOuterPad = 6;
constexpr double kFrameWidth = 0.8;
const Color kBlack{0, 0, 0, 1};
const Color kGrid{0.69, 0.69, 0.69, 0.45};

double widest(const Canvas& canvas, const std::vector<std::string>& labels) {
  double w = 0;
  for (const std::string& label : labels) w = std::max(w, canvas.text_width(label));
  return w;
}

}  // namespace

AxisSpec auto_axis(DataRange data, const Limits& fixed, bool sticky_zero) {
  if (data.empty()) data = DataRange{0, 1};
  if (fixed.min) data.add(*fixed.min);
  if (fixed.max) data.add(*fixed.max);
  double lo = data.lo;
  double hi = data.hi;
  if (!(hi > lo)) {  // a single value: a unit-sized window around it
    const double half = lo == 0 ? 0.5 : 0.05 * std::abs(lo);
    lo -= half;
    hi += half;
  }
  const double margin = 0.05 * (hi - lo);
  AxisSpec axis;
  axis.lo = fixed.min ? *fixed.min : (sticky_zero && lo >= 0 ? 0.0 : lo - margin);
  axis.hi = fixed.max ? *fixed.max : hi + margin;
  if (!(axis.hi > axis.lo)) axis.hi = axis.lo + 1;  // contradictory fixed ends
  return axis;
}

void set_nice_ticks(AxisSpec& axis, double length, double spacing) {
  const int max_ticks = std::clamp(static_cast<int>(length / spacing), 3, 10);
  axis.ticks = nice_ticks(axis.lo, axis.hi, max_ticks);
  const double step = axis.ticks.size() > 1 ? axis.ticks[1] - axis.ticks[0]
                                            : nice_step(axis.lo, axis.hi, max_ticks);
  axis.labels = format_ticks(axis.ticks, step);
}

AxisSpec categorical_axis(const std::vector<std::string>& names) {
  AxisSpec axis;
  axis.lo = -0.5;
  axis.hi = static_cast<double>(names.size()) - 0.5;
  for (std::size_t i = 0; i < names.size(); ++i) axis.ticks.push_back(static_cast<double>(i));
  axis.labels = names;
  axis.grid = false;
  return axis;
}

Box layout(const Canvas& canvas, const Box& area, const Titles& titles, const AxisSpec& x,
           const AxisSpec& y, double right_reserve) {
  canvas.set_font(kTickFont);
  const double tick_height = canvas.line_height();
  const double y_tick_width = widest(canvas, y.labels);
  const double last_x_label = x.labels.empty() ? 0 : canvas.text_width(x.labels.back()) / 2;
  canvas.set_font(kLabelFont);
  const double label_height = canvas.line_height();
  canvas.set_font(kTitleFont);
  const double title_height = canvas.line_height();

  const double left = kOuterPad + (titles.y_label.empty() ? 0 : label_height + kLabelPad) +
                      y_tick_width + kTickLength + kTickPad;
  const double bottom = kOuterPad + (titles.x_label.empty() ? 0 : label_height + kLabelPad) +
                        tick_height + kTickLength + kTickPad;
  const double top = kOuterPad + (titles.title.empty() ? 0 : title_height + kTitlePad);
  const double right = std::max(kOuterPad + 4, last_x_label + 2) + right_reserve;
  Box plot{area.x + left, area.y + top, area.w - left - right, area.h - top - bottom};
  plot.w = std::max(plot.w, 10.0);
  plot.h = std::max(plot.h, 10.0);
  return plot;
}

Axes::Axes(const Canvas& canvas, const Box& plot, AxisSpec x, AxisSpec y)
    : canvas_(canvas), plot_(plot), x_(std::move(x)), y_(std::move(y)) {}

void Axes::grid() const {
  cairo_t* cr = canvas_.cr();
  cairo_save(cr);
  canvas_.set_color(kGrid);
  cairo_set_line_width(cr, 0.8);
  if (x_.grid) {
    for (const double t : x_.ticks) {
      cairo_move_to(cr, px(t), plot_.y);
      cairo_line_to(cr, px(t), plot_.y + plot_.h);
    }
  }
  if (y_.grid) {
    for (const double t : y_.ticks) {
      cairo_move_to(cr, plot_.x, py(t));
      cairo_line_to(cr, plot_.x + plot_.w, py(t));
    }
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Axes::clip() const {
  cairo_save(canvas_.cr());
  cairo_rectangle(canvas_.cr(), plot_.x, plot_.y, plot_.w, plot_.h);
  cairo_clip(canvas_.cr());
}

void Axes::unclip() const { cairo_restore(canvas_.cr()); }

void Axes::decorate(const Titles& titles) const {
  cairo_t* cr = canvas_.cr();
  cairo_save(cr);
  canvas_.set_color(kBlack);
  cairo_set_line_width(cr, kFrameWidth);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_SQUARE);
  cairo_rectangle(cr, plot_.x, plot_.y, plot_.w, plot_.h);
  cairo_stroke(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  const double bottom = plot_.y + plot_.h;
  for (const double t : x_.ticks) {
    cairo_move_to(cr, px(t), bottom);
    cairo_line_to(cr, px(t), bottom + kTickLength);
  }
  for (const double t : y_.ticks) {
    cairo_move_to(cr, plot_.x, py(t));
    cairo_line_to(cr, plot_.x - kTickLength, py(t));
  }
  cairo_stroke(cr);

  canvas_.set_font(kTickFont);
  const double tick_height = canvas_.line_height();
  for (std::size_t i = 0; i < x_.ticks.size(); ++i) {
    canvas_.text(x_.labels[i], px(x_.ticks[i]), bottom + kTickLength + kTickPad, HAlign::kCenter,
                 VAlign::kTop);
  }
  for (std::size_t i = 0; i < y_.ticks.size(); ++i) {
    canvas_.text(y_.labels[i], plot_.x - kTickLength - kTickPad, py(y_.ticks[i]), HAlign::kRight,
                 VAlign::kMiddle);
  }
  const double y_tick_width = widest(canvas_, y_.labels);
  canvas_.set_font(kLabelFont);
  canvas_.text(titles.x_label, plot_.x + plot_.w / 2,
               bottom + kTickLength + kTickPad + tick_height + kLabelPad, HAlign::kCenter,
               VAlign::kTop);
  canvas_.text(titles.y_label, plot_.x - kTickLength - kTickPad - y_tick_width - kLabelPad,
               plot_.y + plot_.h / 2, HAlign::kCenter, VAlign::kBottom, std::numbers::pi / 2);
  canvas_.set_font(kTitleFont);
  canvas_.text(titles.title, plot_.x + plot_.w / 2, plot_.y - kTitlePad, HAlign::kCenter,
               VAlign::kBottom);
  cairo_restore(cr);
}

void draw_marker(const Canvas& canvas, MarkerShape shape, double x, double y, double size,
                 const Color& color) {
  cairo_t* cr = canvas.cr();
  const double r = size / 2;
  cairo_save(cr);
  cairo_new_path(cr);
  switch (shape) {
    case MarkerShape::kCircle:
      cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
      break;
    case MarkerShape::kSquare:
      cairo_rectangle(cr, x - 0.8 * r, y - 0.8 * r, 1.6 * r, 1.6 * r);
      break;
    case MarkerShape::kTriangle:
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + 0.866 * r, y + 0.5 * r);
      cairo_line_to(cr, x - 0.866 * r, y + 0.5 * r);
      cairo_close_path(cr);
      break;
    case MarkerShape::kDiamond:
      cairo_move_to(cr, x, y - r);
      cairo_line_to(cr, x + 0.7 * r, y);
      cairo_line_to(cr, x, y + r);
      cairo_line_to(cr, x - 0.7 * r, y);
      cairo_close_path(cr);
      break;
    case MarkerShape::kStar:
      for (int k = 0; k < 10; ++k) {
        const double a = -std::numbers::pi / 2 + k * std::numbers::pi / 5;
        const double rk = k % 2 == 0 ? 1.25 * r : 0.5 * r;
        cairo_line_to(cr, x + rk * std::cos(a), y + rk * std::sin(a));
      }
      cairo_close_path(cr);
      break;
    case MarkerShape::kCross:
      cairo_move_to(cr, x - 0.8 * r, y - 0.8 * r);
      cairo_line_to(cr, x + 0.8 * r, y + 0.8 * r);
      cairo_move_to(cr, x - 0.8 * r, y + 0.8 * r);
      cairo_line_to(cr, x + 0.8 * r, y - 0.8 * r);
      canvas.set_color(color);
      cairo_set_line_width(cr, 2);
      cairo_stroke(cr);
      cairo_restore(cr);
      return;
  }
  canvas.set_color(color);
  cairo_fill_preserve(cr);
  // A thin dark edge keeps light markers visible on water and on the grid.
  canvas.set_color(Color{0, 0, 0, 0.6});
  cairo_set_line_width(cr, 0.6);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void Axes::legend(const std::vector<LegendEntry>& entries,
                  const std::vector<std::pair<double, double>>& points) const {
  if (entries.empty()) return;
  cairo_t* cr = canvas_.cr();
  canvas_.set_font(kLegendFont);
  const double row = canvas_.line_height() * 1.3;
  const double pad = 5;
  const double swatch = 20;
  double label_width = 0;
  for (const LegendEntry& e : entries)
    label_width = std::max(label_width, canvas_.text_width(e.label));
  const double w = pad + swatch + 6 + label_width + pad;
  const double h = 2 * pad + row * static_cast<double>(entries.size());
  const double inset = 6;
  // matplotlib's order of preference: upper right, upper left, lower left, lower right.
  const Box candidates[] = {
      {plot_.x + plot_.w - inset - w, plot_.y + inset, w, h},
      {plot_.x + inset, plot_.y + inset, w, h},
      {plot_.x + inset, plot_.y + plot_.h - inset - h, w, h},
      {plot_.x + plot_.w - inset - w, plot_.y + plot_.h - inset - h, w, h},
  };
  Box best = candidates[0];
  std::size_t best_count = points.size() + 1;
  for (const Box& c : candidates) {
    std::size_t count = 0;
    for (const auto& [x, y] : points)
      count += x >= c.x && x <= c.x + c.w && y >= c.y && y <= c.y + c.h;
    if (count < best_count) {
      best = c;
      best_count = count;
    }
  }

  cairo_save(cr);
  const double radius = 3;
  cairo_new_sub_path(cr);
  cairo_arc(cr, best.x + best.w - radius, best.y + radius, radius, -std::numbers::pi / 2, 0);
  cairo_arc(cr, best.x + best.w - radius, best.y + best.h - radius, radius, 0,
            std::numbers::pi / 2);
  cairo_arc(cr, best.x + radius, best.y + best.h - radius, radius, std::numbers::pi / 2,
            std::numbers::pi);
  cairo_arc(cr, best.x + radius, best.y + radius, radius, std::numbers::pi,
            3 * std::numbers::pi / 2);
  cairo_close_path(cr);
  canvas_.set_color(Color{1, 1, 1, 0.8});
  cairo_fill_preserve(cr);
  canvas_.set_color(Color{0.8, 0.8, 0.8, 1});
  cairo_set_line_width(cr, 0.8);
  cairo_stroke(cr);

  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = best.y + pad + row * (static_cast<double>(i) + 0.5);
    const double x0 = best.x + pad;
    if (e.kind == LegendKind::kPatch || e.band) {
      canvas_.set_color(e.kind == LegendKind::kPatch ? e.color : with_alpha(e.color, 0.25));
      cairo_rectangle(cr, x0, cy - row * 0.3, swatch, row * 0.6);
      cairo_fill(cr);
    }
    if (e.kind == LegendKind::kLine) {
      canvas_.set_color(e.color);
      cairo_set_line_width(cr, e.line_width);
      if (e.dashed) {
        const double dashes[] = {3.7, 1.6};
        cairo_set_dash(cr, dashes, 2, 0);
      }
      cairo_move_to(cr, x0, cy);
      cairo_line_to(cr, x0 + swatch, cy);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    if (e.kind == LegendKind::kMarker) {
      draw_marker(canvas_, e.marker, x0 + swatch / 2, cy, 8, e.color);
    }
    canvas_.set_color(kBlack);
    canvas_.text(e.label, x0 + swatch + 6, cy, HAlign::kLeft, VAlign::kMiddle);
  }
  cairo_restore(cr);
}

}  // namespace usv::plot::detail

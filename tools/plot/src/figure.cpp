// Figures: panels on a grid, rendered to memory and saved atomically (usvplot/chart.hpp).
#include "canvas.hpp"
#include "panels.hpp"
#include "usvplot/chart.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <cmath>

namespace usv::plot {
namespace detail {

std::string describe(const char* kind, const std::string& title) {
  return std::string(kind) + (title.empty() ? " (untitled)" : " \"" + title + "\"");
}

}  // namespace detail

namespace {

void validate(const Figure& figure) {
  if (figure.panels.empty()) throw InputError("figure: no panels to draw");
  if (figure.columns < 0) throw InputError("figure: columns must be >= 0");
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(figure.panel_width) || !positive(figure.panel_height) ||
      figure.panel_width > 20000 || figure.panel_height > 20000) {
    throw InputError("figure: panel_width and panel_height must be in (0, 20000] points");
  }
  if (!positive(figure.png_scale) || figure.png_scale > 16) {
    throw InputError("figure: png_scale must be in (0, 16]");
  }
  for (const Panel& panel : figure.panels) {
    std::visit([](const auto& chart) { detail::validate(chart); }, panel);
  }
}

}  // namespace

std::string render_figure(const Figure& figure, const std::string& extension) {
  const detail::Format format = detail::format_of(extension);
  validate(figure);
  const int n = static_cast<int>(figure.panels.size());
  const int columns = figure.columns == 0 ? n : std::min(figure.columns, n);
  const int rows = (n + columns - 1) / columns;
  const double title_height = figure.title.empty() ? 0 : detail::kFigureTitleFont * 1.2 + 8;
  const double width = columns * figure.panel_width;
  const double height = rows * figure.panel_height + title_height;
  // cairo's image surfaces stop at 32767 pixels a side.
  if (format == detail::Format::kPng && std::max(width, height) * figure.png_scale > 32767) {
    throw InputError("figure: " + std::to_string(static_cast<long>(width * figure.png_scale)) +
                     " x " + std::to_string(static_cast<long>(height * figure.png_scale)) +
                     " pixels is beyond PNG's limit of 32767 a side; lower png_scale");
  }
  detail::Canvas canvas(format, width, height, figure.png_scale);
  if (!figure.title.empty()) {
    canvas.set_color(Color{0, 0, 0, 1});
    canvas.set_font(detail::kFigureTitleFont);
    canvas.text(figure.title, width / 2, 6, detail::HAlign::kCenter, detail::VAlign::kTop);
  }
  for (int i = 0; i < n; ++i) {
    const detail::Box area{(i % columns) * figure.panel_width,
                           title_height + (i / columns) * figure.panel_height, figure.panel_width,
                           figure.panel_height};
    std::visit([&](const auto& chart) { detail::draw(canvas, area, chart); }, figure.panels[i]);
  }
  return canvas.finish();
}

void save_figure(const Figure& figure, const std::string& path) {
  // Everything is rendered before the file is touched: a refused chart leaves `path` alone.
  write_file_atomic(path, render_figure(figure, path));
}

namespace {

Figure single(Panel panel) {
  Figure figure;
  figure.panels.push_back(std::move(panel));
  return figure;
}

}  // namespace

void save_chart(const LineChart& chart, const std::string& path) {
  save_figure(single(chart), path);
}
void save_chart(const BarChart& chart, const std::string& path) {
  save_figure(single(chart), path);
}
void save_chart(const HeatMap& chart, const std::string& path) { save_figure(single(chart), path); }
void save_chart(const Scene& chart, const std::string& path) { save_figure(single(chart), path); }

}  // namespace usv::plot

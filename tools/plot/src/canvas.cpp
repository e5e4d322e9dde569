// Canvas: cairo surfaces rendered to memory (canvas.hpp). Rendering to memory keeps the file
// write in one place (usv::write_file_atomic), so no failure can leave half a picture on disk.
#include "canvas.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cairo-svg.h>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace usv::plot::detail {
namespace {

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("plot: cairo ") + what + ": " +
                             cairo_status_to_string(status));
  }
}

}  // namespace

Format format_of(const std::string& path_or_extension) {
  const std::size_t dot = path_or_extension.find_last_of('.');
  std::string extension =
      dot == std::string::npos ? path_or_extension : path_or_extension.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == "svg") return Format::kSvg;
  if (extension == "png") return Format::kPng;
  throw InputError(path_or_extension + ": unknown picture format (expected .svg or .png)");
}

Canvas::Canvas(Format format, double width, double height, double png_scale) : format_(format) {
  if (format == Format::kSvg) {
    surface_ = cairo_svg_surface_create_for_stream(append_to_string, &svg_, width, height);
  } else {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32,
                                          static_cast<int>(std::ceil(width * png_scale)),
                                          static_cast<int>(std::ceil(height * png_scale)));
  }
  check(cairo_surface_status(surface_), "surface");
  cr_ = cairo_create(surface_);
  if (format == Format::kPng) cairo_scale(cr_, png_scale, png_scale);
  cairo_set_source_rgb(cr_, 1, 1, 1);
  cairo_paint(cr_);
}

Canvas::~Canvas() {
  if (cr_ != nullptr) cairo_destroy(cr_);
  if (surface_ != nullptr) cairo_surface_destroy(surface_);
}

std::string Canvas::finish() {
  check(cairo_status(cr_), "drawing");
  cairo_destroy(cr_);
  cr_ = nullptr;
  std::string bytes;
  if (format_ == Format::kSvg) {
    cairo_surface_finish(surface_);  // flushes the document into svg_
    check(cairo_surface_status(surface_), "SVG output");
    bytes.swap(svg_);
  } else {
    cairo_surface_flush(surface_);
    check(cairo_surface_write_to_png_stream(surface_, append_to_string, &bytes), "PNG output");
  }
  return bytes;
}

void Canvas::set_color(const Color& color) const {
  cairo_set_source_rgba(cr_, color.r, color.g, color.b, color.a);
}

void Canvas::set_font(double size, bool bold) const {
  // DejaVu Sans is matplotlib's default face and a dependency of fontconfig on Debian.
  cairo_select_font_face(cr_, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, size);
}

double Canvas::text_width(const std::string& text) const {
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  return extents.x_advance;
}

double Canvas::line_height() const {
  cairo_font_extents_t extents;
  cairo_font_extents(cr_, &extents);
  return extents.ascent + extents.descent;
}

void Canvas::text(const std::string& text, double x, double y, HAlign h, VAlign v,
                  double angle) const {
  if (text.empty()) return;
  cairo_font_extents_t font;
  cairo_font_extents(cr_, &font);
  const double width = text_width(text);
  double dx = 0;
  if (h == HAlign::kCenter) dx = -width / 2;
  if (h == HAlign::kRight) dx = -width;
  // Vertical placement from the font's extents, not the string's, so labels with and without
  // descenders line up.
  double dy = 0;
  if (v == VAlign::kTop) dy = font.ascent;
  if (v == VAlign::kMiddle) dy = (font.ascent - font.descent) / 2;
  if (v == VAlign::kBottom) dy = -font.descent;
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  cairo_rotate(cr_, -angle);
  cairo_move_to(cr_, dx, dy);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
}

}  // namespace usv::plot::detail

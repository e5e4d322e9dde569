#pragma once
// A cairo drawing surface in memory, SVG or PNG, with the text helpers every panel needs.

#include "usvplot/color.hpp"

#include <cairo.h>
#include <string>

namespace usv::plot::detail {

enum class Format { kSvg, kPng };

/// The format for a file name or bare extension ("svg", "png", "a/b.SVG"); InputError otherwise.
Format format_of(const std::string& path_or_extension);

/// A rectangle in device coordinates (points, y down).
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
};

enum class HAlign { kLeft, kCenter, kRight };
enum class VAlign { kTop, kMiddle, kBaseline, kBottom };

// Font sizes in points, matplotlib's defaults.
inline constexpr double kTickFont = 10;
inline constexpr double kLabelFont = 10;
inline constexpr double kTitleFont = 12;
inline constexpr double kLegendFont = 10;
inline constexpr double kFigureTitleFont = 13;

class Canvas {
 public:
  /// A white page of width x height points; a PNG gets png_scale pixels per point.
  Canvas(Format format, double width, double height, double png_scale);
  ~Canvas();
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }

  /// Ends drawing and returns the encoded file. The canvas cannot be drawn on afterwards.
  std::string finish();

  void set_color(const Color& color) const;
  void set_font(double size, bool bold = false) const;
  /// Advance width of `text` in the current font.
  double text_width(const std::string& text) const;
  /// Ascent + descent of the current font: the height a line of text takes.
  double line_height() const;
  /// Draws `text` anchored at (x, y); `angle` in radians, counter-clockwise on the page (the
  /// anchor and alignment apply in the rotated frame, so pi/2 gives a bottom-to-top y label).
  void text(const std::string& text, double x, double y, HAlign h, VAlign v,
            double angle = 0) const;

 private:
  Format format_;
  std::string svg_;  // the SVG surface streams here
  cairo_surface_t* surface_ = nullptr;
  cairo_t* cr_ = nullptr;
};

}  // namespace usv::plot::detail

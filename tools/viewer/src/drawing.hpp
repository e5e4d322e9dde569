#pragma once
// Drawing helpers shared by the viewer's scene (scene_drawing.cpp) and side panel
// (panel_drawing.cpp): colours, fonts, text and the world-to-pixel map.

#include "usvplot/color.hpp"
#include "usvviewer/frame.hpp"
#include "usvviewer/scene_renderer.hpp"

#include <cairo.h>
#include <cstdio>
#include <numbers>
#include <string>

namespace usv::viewer::draw {

using plot::Color;

using plot::Color;

// Obstacle colours as in `usv eval --picture` (tools/usv/eval_picture.cpp).
inline const Color kBuoy{0.5, 0.5, 0.5};
inline const Color kDrum{0.85, 0.45, 0.1};
inline const Color kReef{0.55, 0.35, 0.2};
inline const Color kWater{0.86, 0.92, 0.96};
inline const Color kPanel{0.97, 0.97, 0.97};
inline const Color kInk{0.1, 0.1, 0.1};
inline const Color kGoal{0.17, 0.63, 0.17};  // tab10 green
inline constexpr double kPi = std::numbers::pi;
inline constexpr int kSceneSize = kImageHeight;  // the scene is the square on the left
inline constexpr double kSceneMargin = 28;
inline constexpr double kFont = 13;

// The colour of lidar ring k: tab10 after the track's blue and the drums' orange.
inline Color ring_color(int ring) {
  static const int kCycle[] = {4, 2, 3, 6, 8, 9};
  return plot::cycle_color(kCycle[ring % 6]);
}

inline void set_color(cairo_t* cr, const Color& c) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
}

inline void set_font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

inline void text(cairo_t* cr, double x, double y, const std::string& s, bool right = false) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, right ? x - e.x_advance : x, y);
  cairo_show_text(cr, s.c_str());
}

inline std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// World metres to scene pixels: one scale on both axes, y up.
struct SceneMap {
  double scale = 1, left = 0, bottom = 0;
  double px(double x) const { return left + x * scale; }
  double py(double y) const { return bottom - y * scale; }
};

SceneMap scene_map(const Frame& f);

/// The scene from above: arena, goal, track, lidar, obstacles and hull (scene_drawing.cpp).
void draw_arena(cairo_t* cr, const Frame& f, const SceneMap& m);
void draw_goal(cairo_t* cr, const Frame& f, const SceneMap& m);
void draw_track(cairo_t* cr, const Frame& f, const SceneMap& m);
void draw_lidar(cairo_t* cr, const Frame& f, const SceneMap& m);
void draw_obstacles(cairo_t* cr, const Frame& f, const SceneMap& m);
void draw_hull(cairo_t* cr, const Frame& f, const SceneMap& m);

/// The side panel: title, status, the step's action and reward terms, the pooled features and
/// the key help (panel_drawing.cpp).
void draw_panel(cairo_t* cr, const Frame& f);

}  // namespace usv::viewer::draw

// The viewer's picture (usvviewer/scene_renderer.hpp): the scene from above and the side panel.
#include "usvviewer/scene_renderer.hpp"

#include "usvplot/color.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <cairo.h>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

namespace usv::viewer {
namespace {

using plot::Color;

// Obstacle colours as in `usv eval --picture` (tools/usv/eval_picture.cpp).
const Color kBuoy{0.5, 0.5, 0.5};
const Color kDrum{0.85, 0.45, 0.1};
const Color kReef{0.55, 0.35, 0.2};
const Color kWater{0.86, 0.92, 0.96};
const Color kPanel{0.97, 0.97, 0.97};
const Color kInk{0.1, 0.1, 0.1};
const Color kGoal{0.17, 0.63, 0.17};  // tab10 green
constexpr double kPi = std::numbers::pi;
constexpr int kSceneSize = kImageHeight;  // the scene is the square on the left
constexpr double kSceneMargin = 28;
constexpr double kFont = 13;

// The colour of lidar ring k: tab10 after the track's blue and the drums' orange.
Color ring_color(int ring) {
  static const int kCycle[] = {4, 2, 3, 6, 8, 9};
  return plot::cycle_color(kCycle[ring % 6]);
}

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

void set_font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

void text(cairo_t* cr, double x, double y, const std::string& s, bool right = false) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  cairo_move_to(cr, right ? x - e.x_advance : x, y);
  cairo_show_text(cr, s.c_str());
}

std::string format(const char* pattern, double value) {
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

SceneMap scene_map(const Frame& f) {
  const double room = kSceneSize - 2 * kSceneMargin;
  SceneMap m;
  m.scale = room / std::max(f.arena_width, f.arena_height);
  m.left = kSceneMargin + (room - f.arena_width * m.scale) / 2;
  m.bottom = kSceneSize - kSceneMargin - (room - f.arena_height * m.scale) / 2;
  return m;
}

void draw_arena(cairo_t* cr, const Frame& f, const SceneMap& m) {
  set_color(cr, Color{0.93, 0.93, 0.93});
  cairo_paint(cr);
  cairo_rectangle(cr, m.px(0), m.py(f.arena_height), f.arena_width * m.scale,
                  f.arena_height * m.scale);
  set_color(cr, kWater);
  cairo_fill_preserve(cr);
  set_color(cr, Color{0.3, 0.3, 0.3});
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  // a 1 m grid, labelled every 5 m
  cairo_set_line_width(cr, 0.5);
  set_color(cr, Color{1, 1, 1, 0.8});
  for (int x = 1; x < f.arena_width; ++x) {
    cairo_move_to(cr, m.px(x), m.py(0));
    cairo_line_to(cr, m.px(x), m.py(f.arena_height));
  }
  for (int y = 1; y < f.arena_height; ++y) {
    cairo_move_to(cr, m.px(0), m.py(y));
    cairo_line_to(cr, m.px(f.arena_width), m.py(y));
  }
  cairo_stroke(cr);
  set_font(cr, 10);
  set_color(cr, Color{0.35, 0.35, 0.35});
  for (int x = 0; x <= f.arena_width; x += 5)
    text(cr, m.px(x) - 3, m.py(0) + 14, std::to_string(x));
  for (int y = 5; y <= f.arena_height; y += 5) {
    text(cr, m.px(0) - 5, m.py(y) + 4, std::to_string(y), true);
  }
  text(cr, m.px(0) - 5, m.py(0) + 14, "m", true);
}

void draw_obstacles(cairo_t* cr, const Frame& f, const SceneMap& m) {
  for (const ObstacleSpec& o : f.obstacles) {
    cairo_new_path(cr);
    if (o.kind == ObstacleKind::kReef) {
      cairo_save(cr);
      cairo_translate(cr, m.px(o.x), m.py(o.y));
      cairo_rotate(cr, -o.yaw);  // y down on the page
      cairo_rectangle(cr, -o.length / 2 * m.scale, -o.width / 2 * m.scale, o.length * m.scale,
                      o.width * m.scale);
      cairo_restore(cr);
    } else {
      cairo_arc(cr, m.px(o.x), m.py(o.y), o.radius * m.scale, 0, 2 * kPi);
    }
    const Color c = o.kind == ObstacleKind::kReef   ? kReef
                    : o.kind == ObstacleKind::kDrum ? kDrum
                                                    : kBuoy;
    set_color(cr, plot::with_alpha(c, 0.8));
    cairo_fill_preserve(cr);
    set_color(cr, Color{0, 0, 0, 0.7});
    cairo_set_line_width(cr, 1);
    cairo_stroke(cr);
  }
}

void draw_goal(cairo_t* cr, const Frame& f, const SceneMap& m) {
  const double x = m.px(f.goal_x), y = m.py(f.goal_y);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, f.goal_radius * m.scale, 0, 2 * kPi);
  set_color(cr, plot::with_alpha(kGoal, 0.15));
  cairo_fill_preserve(cr);
  const double dashes[] = {6, 4};
  cairo_set_dash(cr, dashes, 2, 0);
  set_color(cr, kGoal);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0);
  // a five-pointed star at the goal
  cairo_new_path(cr);
  for (int k = 0; k < 10; ++k) {
    const double a = -kPi / 2 + k * kPi / 5, r = k % 2 == 0 ? 9 : 4;
    cairo_line_to(cr, x + r * std::cos(a), y + r * std::sin(a));
  }
  cairo_close_path(cr);
  cairo_fill(cr);
}

void draw_track(cairo_t* cr, const Frame& f, const SceneMap& m) {
  if (f.track_x.empty()) return;
  cairo_new_path(cr);
  for (std::size_t i = 0; i < f.track_x.size(); ++i) {
    cairo_line_to(cr, m.px(f.track_x[i]), m.py(f.track_y[i]));
  }
  cairo_line_to(cr, m.px(f.hull_x), m.py(f.hull_y));
  set_color(cr, plot::cycle_color(0));
  cairo_set_line_width(cr, 2);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_stroke(cr);
}

// Every beam with a return as a faint ray ending in a dot; each ring's reach as a dashed arc;
// the pooled features as one outline per ring, each sector an arc at its shortest range.
void draw_lidar(cairo_t* cr, const Frame& f, const SceneMap& m) {
  if (f.beams == 0 || f.sectors == 0) return;
  const double x0 = m.px(f.hull_x), y0 = m.py(f.hull_y);
  const double spacing = f.beams > 1 ? f.beam_angles[1] - f.beam_angles[0] : kPi;
  const int per_sector = f.beams / f.sectors;
  for (int ring = 0; ring < f.rings; ++ring) {
    const Color c = ring_color(ring);
    const double reach = f.ring_reach[ring];
    // the reach of the ring, across the fan (page angles are clockwise: negate)
    const double first = f.hull_psi + f.beam_angles.front() - spacing / 2;
    const double last = f.hull_psi + f.beam_angles.back() + spacing / 2;
    cairo_new_path(cr);
    cairo_arc(cr, x0, y0, reach * m.scale, -last, -first);
    const double dashes[] = {2, 4};
    cairo_set_dash(cr, dashes, 2, 0);
    set_color(cr, plot::with_alpha(c, 0.5));
    cairo_set_line_width(cr, 0.8);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0);
    // the beams that returned
    const float* ranges = f.beam_ranges.data() + static_cast<std::size_t>(ring) * f.beams;
    set_color(cr, plot::with_alpha(c, 0.35));
    cairo_set_line_width(cr, 0.7);
    for (int b = 0; b < f.beams; ++b) {
      if (ranges[b] >= reach - 1e-3) continue;
      const double a = f.hull_psi + f.beam_angles[b];
      cairo_move_to(cr, x0, y0);
      cairo_line_to(cr, x0 + ranges[b] * m.scale * std::cos(a),
                    y0 - ranges[b] * m.scale * std::sin(a));
    }
    cairo_stroke(cr);
    set_color(cr, c);
    for (int b = 0; b < f.beams; ++b) {
      if (ranges[b] >= reach - 1e-3) continue;
      const double a = f.hull_psi + f.beam_angles[b];
      cairo_new_path(cr);
      cairo_arc(cr, x0 + ranges[b] * m.scale * std::cos(a), y0 - ranges[b] * m.scale * std::sin(a),
                1.8, 0, 2 * kPi);
      cairo_fill(cr);
    }
    // pooled features: sector s spans beams [s * per_sector, (s + 1) * per_sector)
    cairo_new_path(cr);
    cairo_move_to(cr, x0, y0);
    for (int s = 0; s < f.sectors; ++s) {
      const double r = std::min<double>(f.features[ring * f.sectors + s], reach) * m.scale * 0.999;
      const double a0 = f.hull_psi + f.beam_angles[s * per_sector] - spacing / 2;
      const double a1 = a0 + per_sector * spacing;
      cairo_arc_negative(cr, x0, y0, r, -a0, -a1);
    }
    cairo_close_path(cr);
    set_color(cr, plot::with_alpha(c, 0.9));
    cairo_set_line_width(cr, 1.4);
    cairo_stroke(cr);
  }
}

void draw_hull(cairo_t* cr, const Frame& f, const SceneMap& m) {
  // a boat outline from above: a transom, parallel sides and a pointed bow
  const double l = f.hull_length * m.scale, b = f.hull_beam * m.scale;
  const double local[5][2] = {
      {-l / 2, -b / 2}, {l / 5, -b / 2}, {l / 2, 0}, {l / 5, b / 2}, {-l / 2, b / 2}};
  const double c = std::cos(f.hull_psi), s = std::sin(f.hull_psi);
  cairo_new_path(cr);
  for (const auto& p : local) {
    cairo_line_to(cr, m.px(f.hull_x) + c * p[0] - s * p[1], m.py(f.hull_y) - (s * p[0] + c * p[1]));
  }
  cairo_close_path(cr);
  set_color(cr, Color{0.95, 0.95, 0.95});
  cairo_fill_preserve(cr);
  set_color(cr, kInk);
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
  // the heading: an arrow one hull length ahead of the bow
  const double bow_x = m.px(f.hull_x) + c * l / 2, bow_y = m.py(f.hull_y) - s * l / 2;
  const double tip_x = bow_x + c * l, tip_y = bow_y - s * l;
  cairo_move_to(cr, bow_x, bow_y);
  cairo_line_to(cr, tip_x, tip_y);
  cairo_stroke(cr);
  for (const double side : {0.5, -0.5}) {
    cairo_move_to(cr, tip_x, tip_y);
    cairo_line_to(cr, tip_x - 8 * std::cos(f.hull_psi + side),
                  tip_y + 8 * std::sin(f.hull_psi + side));
  }
  cairo_stroke(cr);
}

// A horizontal bar of `value` in [lo, hi] from zero, `width` px wide, with its label.
void draw_bar(cairo_t* cr, double x, double y, double width, double value, double lo, double hi,
              const Color& color) {
  const double zero = x + width * (0 - lo) / (hi - lo);
  const double end = x + width * (std::clamp(value, lo, hi) - lo) / (hi - lo);
  cairo_rectangle(cr, x, y - 9, width, 11);
  set_color(cr, Color{0.88, 0.88, 0.88});
  cairo_fill(cr);
  cairo_rectangle(cr, std::min(zero, end), y - 9, std::abs(end - zero), 11);
  set_color(cr, color);
  cairo_fill(cr);
  cairo_move_to(cr, zero, y - 11);
  cairo_line_to(cr, zero, y + 4);
  set_color(cr, kInk);
  cairo_set_line_width(cr, 1);
  cairo_stroke(cr);
}

double draw_step_panel(cairo_t* cr, const Frame& f, double x, double y) {
  set_font(cr, kFont);
  set_color(cr, kInk);
  text(cr, x, y,
       "episode " + std::to_string(f.episode) + "   step " + std::to_string(f.step) + " / " +
           std::to_string(f.max_steps) + "   t " + format("%.1f s", f.sim_time));
  y += 26;
  text(cr, x, y, "push " + format("%.2f", f.push));
  draw_bar(cr, x + 95, y, 250, f.push, 0, 1, plot::cycle_color(0));
  y += 20;
  text(cr, x, y, "turn " + format("%+.2f", f.turn));
  draw_bar(cr, x + 95, y, 250, -f.turn, -1, 1, plot::cycle_color(0));  // port on the left
  set_font(cr, 10);
  text(cr, x + 95, y + 14, "port");
  text(cr, x + 345, y + 14, "starboard", true);
  y += 34;
  set_font(cr, kFont);
  text(cr, x, y,
       "u " + format("%.2f m/s", f.surge_speed) + "   r " + format("%+.2f rad/s", f.yaw_rate));
  y += 18;
  text(cr, x, y,
       "goal " + format("%.2f m", f.goal_distance) + " at " +
           format("%+.0f deg", f.goal_bearing * 180 / kPi));
  y += 28;
  set_font(cr, kFont, true);
  text(cr, x, y, "reward terms of the step (Eqs. 13-18)");
  y += 20;
  set_font(cr, kFont);
  for (int t = 0; t < kNumRewardTerms; ++t) {
    text(cr, x, y, kRewardTermNames[t]);
    text(cr, x + 150, y, format("%+.3f", f.terms[t]), true);
    draw_bar(cr, x + 170, y, 175, f.terms[t], -1, 1,
             f.terms[t] < 0 ? plot::cycle_color(3) : plot::cycle_color(2));
    y += 18;
  }
  set_font(cr, kFont, true);
  text(cr, x, y, "total");
  text(cr, x + 150, y, format("%+.3f", f.step_reward), true);
  set_font(cr, kFont);
  text(cr, x + 170, y, "return " + format("%+.2f", f.episode_return));
  return y + 28;
}

// The 90 pooled features: a row of bars per ring, taller for nearer returns.
double draw_features(cairo_t* cr, const Frame& f, double x, double y) {
  set_font(cr, kFont, true);
  set_color(cr, kInk);
  text(cr, x, y,
       "pooled lidar features (" + std::to_string(f.rings) + " x " + std::to_string(f.sectors) +
           ", starboard to port)");
  y += 10;
  const double row = 30, width = 290.0 / std::max(1, f.sectors);
  set_font(cr, 11);
  for (int ring = 0; ring < f.rings; ++ring) {
    const double top = y + ring * (row + 6);
    set_color(cr, kInk);
    text(cr, x, top + row - 8, format("%+.0f deg", f.ring_elevations[ring] * 180 / kPi));
    cairo_rectangle(cr, x + 55, top, width * f.sectors, row);
    set_color(cr, Color{0.9, 0.9, 0.9});
    cairo_fill(cr);
    set_color(cr, ring_color(ring));
    for (int s = 0; s < f.sectors; ++s) {
      const double nearness =
          1 - std::clamp<double>(f.features[ring * f.sectors + s] / f.max_range, 0, 1);
      cairo_rectangle(cr, x + 55 + s * width + 0.5, top + row * (1 - nearness), width - 1,
                      row * nearness);
    }
    cairo_fill(cr);
  }
  return y + f.rings * (row + 6) + 16;
}

void draw_panel(cairo_t* cr, const Frame& f) {
  const double x = kSceneSize + 12;
  cairo_rectangle(cr, kSceneSize, 0, kImageWidth - kSceneSize, kImageHeight);
  set_color(cr, kPanel);
  cairo_fill(cr);
  double y = 28;
  set_font(cr, 16, true);
  set_color(cr, kInk);
  text(cr, x, y, f.title);
  y += 22;
  set_font(cr, kFont);
  for (const std::string& line : f.status) {
    text(cr, x, y, line);
    y += 18;
  }
  y += 10;
  y = draw_step_panel(cr, f, x, y);
  y = draw_features(cr, f, x, y);
  // key help, one line per line, from the bottom up
  std::vector<std::string> help;
  std::istringstream lines(f.help);
  for (std::string line; std::getline(lines, line);) help.push_back(line);
  set_font(cr, 11);
  set_color(cr, Color{0.3, 0.3, 0.3});
  double bottom = kImageHeight - 12 - 15.0 * (help.size() > 0 ? help.size() - 1 : 0);
  for (const std::string& line : help) {
    text(cr, x, bottom, line);
    bottom += 15;
  }
}

}  // namespace

void render_frame(const Frame& frame, Image& image) {
  image.width = kImageWidth;
  image.height = kImageHeight;
  image.pixels.resize(static_cast<std::size_t>(kImageWidth) * kImageHeight);
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(image.pixels.data()), CAIRO_FORMAT_ARGB32, kImageWidth,
      kImageHeight, kImageWidth * 4);
  cairo_t* cr = cairo_create(surface);
  // the scene, clipped to its square; then the panel
  const SceneMap m = scene_map(frame);
  cairo_save(cr);
  cairo_rectangle(cr, 0, 0, kSceneSize, kSceneSize);
  cairo_clip(cr);
  draw_arena(cr, frame, m);
  draw_goal(cr, frame, m);
  draw_track(cr, frame, m);
  draw_lidar(cr, frame, m);
  draw_obstacles(cr, frame, m);
  draw_hull(cr, frame, m);
  cairo_restore(cr);
  draw_panel(cr, frame);
  cairo_destroy(cr);
  cairo_surface_flush(surface);
  cairo_surface_destroy(surface);
}

void save_png(const Image& image, const std::string& path) {
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".png") {
    throw InputError(path + ": a screenshot is a PNG file (extension .png)");
  }
  // cairo reads the pixels in place; nothing writes through the cast
  cairo_surface_t* surface = cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels.data())),
      CAIRO_FORMAT_ARGB32, image.width, image.height, image.width * 4);
  std::string bytes;
  const cairo_status_t status = cairo_surface_write_to_png_stream(
      surface,
      [](void* closure, const unsigned char* data, unsigned int length) {
        static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
        return CAIRO_STATUS_SUCCESS;
      },
      &bytes);
  cairo_surface_destroy(surface);
  if (status != CAIRO_STATUS_SUCCESS) {
    throw InputError(path + ": cannot encode the screenshot: " + cairo_status_to_string(status));
  }
  write_file_atomic(path, bytes);
}

}  // namespace usv::viewer

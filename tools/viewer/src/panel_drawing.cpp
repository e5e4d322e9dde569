// The viewer's side panel (drawing.hpp): title and status lines, the step's action and reward
// terms as bars, the pooled lidar features per ring and the key help.
#include "drawing.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace usv::viewer::draw {
namespace {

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
  text(cr, x, y, "reward terms of the step (Eqs. 13-18, COLREGs)");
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

}  // namespace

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

}  // namespace usv::viewer::draw

// A Frame of a chart scene around the boat (usvviewer/chart_frame.hpp).
#include "usvviewer/chart_frame.hpp"

#include <cmath>

namespace usv::viewer {
namespace {

// The corners of a box, counter-clockwise.
std::vector<polygon::Point> box_outline(const ChartObstacle& o) {
  const double c = std::cos(o.yaw), s = std::sin(o.yaw);
  std::vector<polygon::Point> corners;
  for (const auto& [a, b] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
    const double lx = 0.5 * a * o.length, ly = 0.5 * b * o.width;
    corners.push_back({o.x + c * lx - s * ly, o.y + s * lx + c * ly});
  }
  return corners;
}

bool touches(const std::vector<polygon::Point>& points, double x0, double y0, double x1,
             double y1) {
  double a = INFINITY, b = INFINITY, c = -INFINITY, d = -INFINITY;
  for (const polygon::Point& p : points) {
    a = std::min(a, p.x), b = std::min(b, p.y), c = std::max(c, p.x), d = std::max(d, p.y);
  }
  return c >= x0 && a <= x1 && d >= y0 && b <= y1;
}

}  // namespace

void capture_chart_frame(const BatchEnv& env, const std::vector<ChartObstacle>& obstacles,
                         const std::vector<polygon::Point>& planned,
                         const std::vector<polygon::Point>& track, double side, Frame& frame) {
  capture_boat(env, frame);
  const double ox = std::floor(frame.hull_x - side / 2), oy = std::floor(frame.hull_y - side / 2);
  const double x1 = ox + side, y1 = oy + side;
  frame.arena_width = frame.arena_height = side;
  frame.origin_x = ox;
  frame.origin_y = oy;
  frame.hull_x -= ox;
  frame.hull_y -= oy;
  frame.goal_x -= ox;
  frame.goal_y -= oy;
  frame.obstacles.clear();
  frame.outlines.clear();
  for (const ChartObstacle& o : obstacles) {
    const ChartShape shape = chart_shape(o.kind);
    if (shape == ChartShape::kCylinder) {
      if (o.x + o.radius < ox || o.x - o.radius > x1 || o.y + o.radius < oy ||
          o.y - o.radius > y1) {
        continue;
      }
      ObstacleSpec c;
      c.kind = o.kind == ChartKind::kDrum ? ObstacleKind::kDrum : ObstacleKind::kBuoy;
      c.x = o.x - ox;
      c.y = o.y - oy;
      c.radius = o.radius;
      c.height = o.height;
      frame.obstacles.push_back(c);
      continue;
    }
    std::vector<polygon::Point> outline = shape == ChartShape::kBox ? box_outline(o) : o.vertices;
    if (!touches(outline, ox, oy, x1, y1)) continue;
    for (polygon::Point& p : outline) p = {p.x - ox, p.y - oy};
    frame.outlines.push_back(std::move(outline));
  }
  frame.path_x.clear();
  frame.path_y.clear();
  for (const polygon::Point& p : planned) {
    frame.path_x.push_back(static_cast<float>(p.x - ox));
    frame.path_y.push_back(static_cast<float>(p.y - oy));
  }
  frame.track_x.clear();
  frame.track_y.clear();
  for (const polygon::Point& p : track) {
    frame.track_x.push_back(static_cast<float>(p.x - ox));
    frame.track_y.push_back(static_cast<float>(p.y - oy));
  }
}

}  // namespace usv::viewer

// Encounters with uncharted obstacles (usvrl/nav/encounters.hpp).
#include "usvrl/nav/encounters.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {
namespace {

constexpr double kReach = 30.0;    // [m] obstacles farther than this from the boat are skipped
constexpr double kSpacing = 0.05;  // [m] between the path's samples near an obstacle

// [m] a circle about the obstacle's centre that holds its footprint
double bound_radius(const ChartObstacle& o) {
  switch (chart_shape(o.kind)) {
    case ChartShape::kCylinder:
      return o.radius;
    case ChartShape::kBox:
      return 0.5 * std::hypot(o.length, o.width);
    case ChartShape::kPolygon:
      break;
  }
  double r = 0;
  for (const polygon::Point& p : o.vertices) r = std::max(r, std::hypot(p.x - o.x, p.y - o.y));
  return r;
}

}  // namespace

double path_gap(const ChartObstacle& o, const std::vector<polygon::Point>& path) {
  const double bound = bound_radius(o);
  double gap = INFINITY;
  if (path.size() == 1) return chart_footprint_gap(o, path[0].x, path[0].y);
  for (std::size_t k = 0; k + 1 < path.size(); ++k) {
    const polygon::Point a = path[k], b = path[k + 1];
    const double ex = b.x - a.x, ey = b.y - a.y, span = std::hypot(ex, ey);
    if (span <= 0) continue;
    const double along = ((o.x - a.x) * ex + (o.y - a.y) * ey) / span;
    const double across = std::fabs((o.x - a.x) * ey - (o.y - a.y) * ex) / span;
    if (across - bound > gap || along < -bound - gap || along > span + bound + gap) continue;
    // the footprint's gap at samples of the stretch of segment beside the bounding circle
    const double from = std::max(0.0, along - bound - 1), to = std::min(span, along + bound + 1);
    for (double s = from; s <= to + 1e-12; s += kSpacing) {
      gap = std::min(gap, chart_footprint_gap(o, a.x + ex * s / span, a.y + ey * s / span));
    }
  }
  return gap;
}

std::vector<ChartObstacle> obstacles_on_path(const std::vector<ChartObstacle>& obstacles,
                                             const std::vector<polygon::Point>& path, double gap) {
  std::vector<ChartObstacle> on_path;
  for (const ChartObstacle& o : obstacles) {
    if (path_gap(o, path) < gap) on_path.push_back(o);
  }
  return on_path;
}

void update_encounter(Encounter& e, const std::vector<ChartObstacle>& obstacles, double x, double y,
                      bool under_policy) {
  for (const ChartObstacle& o : obstacles) {
    if (std::fabs(o.x - x) > kReach || std::fabs(o.y - y) > kReach) continue;
    const double gap = chart_footprint_gap(o, x, y);
    if (gap < e.gap) e = Encounter{gap, {x, y}, o, under_policy};
  }
}

}  // namespace usv::rl::nav

// Placing generated obstacles (placement.hpp).
#include "chart/placement.hpp"

#include "usv/real.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {

double bound_radius(const ChartObstacle& o) {
  switch (chart_shape(o.kind)) {
    case ChartShape::kBox:
      return 0.5 * std::hypot(o.length, o.width);
    case ChartShape::kCylinder:
      return o.radius;
    case ChartShape::kPolygon:
      break;
  }
  double r = 0;
  for (const polygon::Point& p : o.vertices) r = std::max(r, std::hypot(p.x - o.x, p.y - o.y));
  return r;
}

bool keeps_clear(const ChartObstacle& o, const std::vector<ChartObstacle>& placed,
                 double clearance) {
  const bool o_polygon = chart_shape(o.kind) == ChartShape::kPolygon;
  const double o_bound = bound_radius(o);
  for (const ChartObstacle& other : placed) {
    const bool other_polygon = chart_shape(other.kind) == ChartShape::kPolygon;
    const double other_bound = bound_radius(other);
    double gap;
    if (o_polygon && other_polygon) {
      gap = std::hypot(o.x - other.x, o.y - other.y) - o_bound - other_bound;
    } else if (other_polygon) {
      gap = chart_footprint_gap(other, o.x, o.y) - o_bound;
    } else if (o_polygon) {
      gap = chart_footprint_gap(o, other.x, other.y) - other_bound;
    } else if (o_bound < other_bound) {
      gap = chart_footprint_gap(other, o.x, o.y) - o_bound;
    } else {
      gap = chart_footprint_gap(o, other.x, other.y) - other_bound;
    }
    if (gap < clearance) return false;
  }
  return true;
}

std::vector<polygon::Point> star_polygon(Rng& rng, double x, double y, double radius, int count) {
  std::vector<polygon::Point> vertices;
  const double spacing = 2 * kPi / count;
  for (int k = 0; k < count; ++k) {
    const double angle = (k + rng.uniform(-1.0 / 3, 1.0 / 3)) * spacing;
    const double r = radius * rng.uniform(0.6, 1.0);
    vertices.push_back(
        {centimetres(x + r * std::cos(angle)), centimetres(y + r * std::sin(angle))});
  }
  return vertices;
}

void sort_by_kind(std::vector<ChartObstacle>& obstacles) {
  std::stable_sort(obstacles.begin(), obstacles.end(),
                   [](const ChartObstacle& a, const ChartObstacle& b) { return a.kind < b.kind; });
}

double centimetres(double value) { return std::round(value * 100) / 100; }

}  // namespace usv::detail

// Chart obstacle kinds, shapes, counts and footprint gaps (usv/chart.hpp).
#include "usv/chart.hpp"
#include "usv/geometry.hpp"

#include <cmath>

namespace usv {

ChartShape chart_shape(ChartKind kind) {
  switch (kind) {
    case ChartKind::kCoastline:
    case ChartKind::kIsland:
    case ChartKind::kBreakwater:
      return ChartShape::kPolygon;
    case ChartKind::kPier:
    case ChartKind::kPontoon:
    case ChartKind::kReef:
    case ChartKind::kBoat:
      return ChartShape::kBox;
    default:
      return ChartShape::kCylinder;
  }
}

const char* chart_kind_name(ChartKind kind) {
  static constexpr const char* kNames[kChartKinds] = {
      "coastline", "island",  "breakwater", "pier", "pontoon", "reef",
      "boat",      "mooring", "marker",     "buoy", "drum"};
  return kNames[static_cast<int>(kind)];
}

int ChartCounts::total_charted() const {
  int sum = 0;
  for (int c : charted) sum += c;
  return sum;
}

int ChartCounts::total_uncharted() const {
  int sum = 0;
  for (int c : uncharted) sum += c;
  return sum;
}

ChartCounts count_obstacles(const std::vector<ChartObstacle>& obstacles) {
  ChartCounts counts;
  for (const ChartObstacle& o : obstacles) {
    ++(o.charted ? counts.charted : counts.uncharted)[static_cast<int>(o.kind)];
  }
  return counts;
}

double chart_footprint_gap(const ChartObstacle& o, double x, double y) {
  switch (chart_shape(o.kind)) {
    case ChartShape::kPolygon:
      return polygon::signed_distance(o.vertices, polygon::Point{x, y});
    case ChartShape::kBox:
      return geometry::footprint_gap<double>(ObstacleKind::kReef, 0.0, 0.5 * o.length,
                                             0.5 * o.width, std::cos(o.yaw), std::sin(o.yaw),
                                             x - o.x, y - o.y);
    case ChartShape::kCylinder:
      break;
  }
  return std::hypot(x - o.x, y - o.y) - o.radius;
}

}  // namespace usv

// When and from where a mission plans again (usvrl/nav/replanning.hpp).
#include "usvrl/nav/replanning.hpp"

#include <cmath>

namespace usv::rl::nav {

ReplanReason replan_reason(const TrackPoint& point, const OccupancyGrid& grid,
                           double replan_distance) {
  if (point.cross_track > replan_distance) return ReplanReason::kOffPath;
  if (grid.blocked_at(point.target.x, point.target.y)) return ReplanReason::kBlockedTarget;
  return ReplanReason::kNone;
}

Plan plan_from_boat(GlobalPlanner& planner, const OccupancyGrid& grid, double x, double y,
                    double goal_x, double goal_y, double reach) {
  Plan plan = planner.plan(x, y, goal_x, goal_y);
  if (plan.status != PlanStatus::kStartBlocked || grid.blocked_at(goal_x, goal_y)) return plan;
  // the nearest free cell centre of the goal's area, ring by ring of cells outward
  const double cell = grid.cell();
  const int ci = static_cast<int>(std::floor(x / cell)),
            cj = static_cast<int>(std::floor(y / cell));
  const int gi = static_cast<int>(std::floor(goal_x / cell));
  const int gj = static_cast<int>(std::floor(goal_y / cell));
  const std::uint32_t goal_area = grid.area(gj * grid.nx() + gi);
  const int rings = static_cast<int>(std::ceil(reach / cell));
  for (int r = 1; r <= rings; ++r) {
    double best = INFINITY;
    double bx = 0, by = 0;
    for (int j = cj - r; j <= cj + r; ++j) {
      for (int i = ci - r; i <= ci + r; ++i) {
        if (std::abs(i - ci) != r && std::abs(j - cj) != r) continue;  // the ring only
        if (i < 0 || j < 0 || i >= grid.nx() || j >= grid.ny() || grid.blocked(i, j)) continue;
        if (grid.area(j * grid.nx() + i) != goal_area) continue;
        const double px = (i + 0.5) * cell, py = (j + 0.5) * cell;
        const double d = std::hypot(px - x, py - y);
        if (d < best) best = d, bx = px, by = py;
      }
    }
    if (best <= reach) {
      Plan from_free = planner.plan(bx, by, goal_x, goal_y);
      if (!from_free.found()) return from_free;
      from_free.waypoints.insert(from_free.waypoints.begin(), polygon::Point{x, y});
      from_free.length += best;
      return from_free;
    }
  }
  return plan;
}

}  // namespace usv::rl::nav

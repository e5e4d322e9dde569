// Line-of-sight smoothing of a grid path (usvrl/nav/global_planner.hpp): from each kept
// waypoint, the path runs straight to the last grid-path point still in sight. Each shortcut
// replaces a stretch of the grid path by the straight segment between two of its points, so the
// smoothed path is never longer (the triangle inequality), and every segment crosses free cells
// only, so it keeps the grid's inflation.
#include "usvrl/nav/global_planner.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {

bool GlobalPlanner::line_of_sight(polygon::Point a, polygon::Point b) const {
  // Amanatides & Woo (1987) grid traversal in cell units; where the segment passes exactly
  // through a cell corner both side cells are tested
  const double cell = grid_.cell();
  const double ax = a.x / cell, ay = a.y / cell, bx = b.x / cell, by = b.y / cell;
  int i = static_cast<int>(std::floor(ax)), j = static_cast<int>(std::floor(ay));
  const int end_i = static_cast<int>(std::floor(bx)), end_j = static_cast<int>(std::floor(by));
  const auto blocked = [&](int ci, int cj) {
    return ci < 0 || cj < 0 || ci >= grid_.nx() || cj >= grid_.ny() || grid_.blocked(ci, cj);
  };
  if (blocked(i, j)) return false;
  const double dx = bx - ax, dy = by - ay;
  const int step_i = dx > 0 ? 1 : -1, step_j = dy > 0 ? 1 : -1;
  const double delta_x = dx != 0 ? std::fabs(1 / dx) : INFINITY;
  const double delta_y = dy != 0 ? std::fabs(1 / dy) : INFINITY;
  double next_x = dx != 0 ? (dx > 0 ? (i + 1 - ax) : (ax - i)) * delta_x : INFINITY;
  double next_y = dy != 0 ? (dy > 0 ? (j + 1 - ay) : (ay - j)) * delta_y : INFINITY;
  while (i != end_i || j != end_j) {
    if (next_x < next_y) {
      if (next_x > 1) break;
      i += step_i;
      next_x += delta_x;
    } else if (next_y < next_x) {
      if (next_y > 1) break;
      j += step_j;
      next_y += delta_y;
    } else {
      if (next_x > 1) break;
      if (blocked(i + step_i, j) || blocked(i, j + step_j)) return false;
      i += step_i;
      j += step_j;
      next_x += delta_x;
      next_y += delta_y;
    }
    if (blocked(i, j)) return false;
  }
  return true;
}

void GlobalPlanner::smooth(polygon::Point start, polygon::Point goal, Plan& plan) const {
  const double cell = grid_.cell();
  const int nx = grid_.nx();
  const std::vector<int>& path = plan.grid_path;
  const auto centre = [&](int c) {
    return polygon::Point{(c % nx + 0.5) * cell, (c / nx + 0.5) * cell};
  };
  // the points of the grid path: the exact start, the inner cell centres, the exact goal
  const std::size_t n = path.size();
  const auto point = [&](std::size_t k) {
    return k == 0 ? start : k + 1 == n ? goal : centre(path[k]);
  };
  plan.waypoints.assign(1, start);
  polygon::Point anchor = start;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (!line_of_sight(anchor, point(k + 1))) {
      anchor = point(k);
      plan.waypoints.push_back(anchor);
    }
  }
  plan.waypoints.push_back(goal);
  const auto polyline_length = [](std::size_t count, const auto& at) {
    double sum = 0;
    for (std::size_t k = 1; k < count; ++k) {
      sum += std::hypot(at(k).x - at(k - 1).x, at(k).y - at(k - 1).y);
    }
    return sum;
  };
  plan.grid_length = polyline_length(std::max<std::size_t>(n, 2), [&](std::size_t k) {
    return n < 2 ? (k == 0 ? start : goal) : point(k);
  });
  plan.length =
      polyline_length(plan.waypoints.size(), [&](std::size_t k) { return plan.waypoints[k]; });
}

}  // namespace usv::rl::nav

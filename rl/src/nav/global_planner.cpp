// A* over the occupancy grid (usvrl/nav/global_planner.hpp).
#include "usvrl/nav/global_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace usv::rl::nav {
namespace {

// The 8 king moves: orthogonal first, then diagonal.
constexpr int kMoves[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
constexpr float kDiagonal = 1.41421356f;

// Octile distance in cells: the exact 8-connected cost on an empty grid.
float octile(int di, int dj) {
  const int a = std::abs(di), b = std::abs(dj);
  return static_cast<float>(std::max(a, b)) + (kDiagonal - 1) * static_cast<float>(std::min(a, b));
}

// Min-heap on f; among equal f the larger g first (nearer the goal: fewer ties expanded).
bool later(const auto& a, const auto& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); }

std::string point_text(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", x, y);
  return text;
}

}  // namespace

const char* plan_status_name(PlanStatus status) {
  switch (status) {
    case PlanStatus::kFound:
      return "found";
    case PlanStatus::kStartOutside:
      return "start outside the chart";
    case PlanStatus::kGoalOutside:
      return "goal outside the chart";
    case PlanStatus::kStartBlocked:
      return "start blocked";
    case PlanStatus::kGoalBlocked:
      return "goal blocked";
    case PlanStatus::kUnreachable:
      break;
  }
  return "goal unreachable";
}

GlobalPlanner::GlobalPlanner(const OccupancyGrid& grid)
    : grid_(grid),
      cost_(grid.cells().size()),
      stamp_(grid.cells().size(), 0),
      parent_(grid.cells().size()) {
  heap_.reserve(1 << 16);
}

Plan GlobalPlanner::plan(double sx, double sy, double gx, double gy) {
  Plan plan;
  const auto refuse = [&](PlanStatus status, const char* what, double x, double y) {
    plan.status = status;
    plan.message = std::string(what) + " " + point_text(x, y);
    if (status == PlanStatus::kStartOutside || status == PlanStatus::kGoalOutside) {
      plan.message += " lies outside the chart";
    } else {
      plan.message += " is blocked: too close to " + grid_.nearest_obstacle(x, y);
    }
    return plan;
  };
  if (!grid_.inside(sx, sy)) return refuse(PlanStatus::kStartOutside, "the start", sx, sy);
  if (!grid_.inside(gx, gy)) return refuse(PlanStatus::kGoalOutside, "the goal", gx, gy);
  if (grid_.blocked_at(sx, sy)) return refuse(PlanStatus::kStartBlocked, "the start", sx, sy);
  if (grid_.blocked_at(gx, gy)) return refuse(PlanStatus::kGoalBlocked, "the goal", gx, gy);
  const double cell = grid_.cell();
  const int nx = grid_.nx();
  const int start = static_cast<int>(sy / cell) * nx + static_cast<int>(sx / cell);
  const int goal = static_cast<int>(gy / cell) * nx + static_cast<int>(gx / cell);
  if (grid_.area(start) == grid_.area(goal)) search(start, goal, plan);
  if (plan.grid_path.empty()) {
    plan.status = PlanStatus::kUnreachable;
    plan.message = "the goal " + point_text(gx, gy) + " is unreachable from the start " +
                   point_text(sx, sy) +
                   ": charted obstacles close every way (they lie in "
                   "different water areas of the grid)";
    return plan;
  }
  plan.status = PlanStatus::kFound;
  smooth({sx, sy}, {gx, gy}, plan);
  return plan;
}

void GlobalPlanner::search(int start, int goal, Plan& plan) {
  const int nx = grid_.nx(), ny = grid_.ny();
  const std::uint8_t* blocked = grid_.cells().data();
  if (++generation_ >= (1u << 31)) {  // stamps would wrap: start the generations again
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const std::uint32_t seen = 2 * generation_, closed = seen + 1;
  const int goal_i = goal % nx, goal_j = goal / nx;
  const auto heuristic = [&](int i, int j) { return octile(goal_i - i, goal_j - j); };
  heap_.clear();
  cost_[start] = 0;
  stamp_[start] = seen;
  heap_.push_back({heuristic(start % nx, start / nx), 0.0f, start});
  // costs run in cells (1 and sqrt 2), metres only at the end
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(),
                  [](const Open& a, const Open& b) { return later(a, b); });
    const Open top = heap_.back();
    heap_.pop_back();
    if (stamp_[top.cell] == closed) continue;  // a stale entry: reached cheaper since
    stamp_[top.cell] = closed;
    ++plan.expanded;
    if (top.cell == goal) break;
    const int ci = top.cell % nx, cj = top.cell / nx;
    for (int k = 0; k < 8; ++k) {
      const int i = ci + kMoves[k][0], j = cj + kMoves[k][1];
      if (i < 0 || j < 0 || i >= nx || j >= ny) continue;
      const int next = j * nx + i;
      if (blocked[next] != 0 || stamp_[next] == closed) continue;
      if (k >= 4 && (blocked[cj * nx + i] != 0 || blocked[j * nx + ci] != 0)) continue;
      const float g = top.g + (k >= 4 ? kDiagonal : 1.0f);
      if (stamp_[next] == seen && cost_[next] <= g) continue;
      stamp_[next] = seen;
      cost_[next] = g;
      parent_[next] = static_cast<std::uint8_t>(k);
      heap_.push_back({g + heuristic(i, j), g, next});
      std::push_heap(heap_.begin(), heap_.end(),
                     [](const Open& a, const Open& b) { return later(a, b); });
    }
  }
  if (stamp_[goal] != closed) return;
  // walk the parents back from the goal
  for (int c = goal;; c -= kMoves[parent_[c]][1] * nx + kMoves[parent_[c]][0]) {
    plan.grid_path.push_back(c);
    if (c == start) break;
  }
  std::reverse(plan.grid_path.begin(), plan.grid_path.end());
  plan.grid_cost = cost_[goal] * grid_.cell();
}

}  // namespace usv::rl::nav

#pragma once
/// @file global_planner.hpp
/// The global path of Sec. 4.3 (Fig. 19(a)): A* over an 8-connected occupancy grid of the
/// chart, then line-of-sight smoothing of the grid path into a polyline of waypoints.

#include "usvrl/nav/occupancy_grid.hpp"

#include "usv/polygon.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl::nav {

enum class PlanStatus {
  kFound,
  kStartOutside,  // the start lies outside the grid
  kGoalOutside,
  kStartBlocked,  // the start's cell is blocked (too close to a charted obstacle)
  kGoalBlocked,
  kUnreachable,  // no free 8-connected path joins them
};

/// A planned path, or why there is none.
struct Plan {
  PlanStatus status = PlanStatus::kUnreachable;
  std::string message;                    // why not, naming the point and the nearest obstacle
  std::vector<polygon::Point> waypoints;  // [m] smoothed: the start, the turns, the goal
  std::vector<int> grid_path;             // cell indices, start cell first
  double length = 0;                      // [m] of the waypoints' polyline
  double grid_cost = 0;    // [m] A*'s cost: the grid path between the end cells' centres
  double grid_length = 0;  // [m] the grid path from the exact start via inner cell centres to
                           // the exact goal: what the smoothing shortens
  long long expanded = 0;  // [-] cells A* expanded
  bool found() const { return status == PlanStatus::kFound; }
};

/// A* with the octile heuristic (admissible and consistent on 8-connected grids), ties broken
/// toward the larger cost so far; a diagonal step needs both cells beside it free (no corner
/// cutting, as in the engine's feasibility search). Scratch is allocated once, at construction:
/// a plan allocates only its output and the heap's growth, and stamps instead of clearing.
class GlobalPlanner {
 public:
  explicit GlobalPlanner(const OccupancyGrid& grid);

  /// Plans from (start_x, start_y) to (goal_x, goal_y) [m]. Never throws for unplannable
  /// points: the status and message say which end is outside or blocked, or that the goal is
  /// unreachable.
  Plan plan(double start_x, double start_y, double goal_x, double goal_y);

  /// Whether the segment from a to b [m] crosses only free cells (every cell it touches, corner
  /// crossings counting both neighbours).
  bool line_of_sight(polygon::Point a, polygon::Point b) const;

 private:
  struct Open {
    float f, g;  // [m] estimated total and cost so far
    int cell;
  };
  void search(int start, int goal, Plan& plan);
  void smooth(polygon::Point start, polygon::Point goal, Plan& plan) const;

  const OccupancyGrid& grid_;
  std::vector<float> cost_;           // (cells) [m] cost so far, valid where stamped
  std::vector<std::uint32_t> stamp_;  // (cells) 2 x search generation, + 1 once expanded
  std::vector<std::uint8_t> parent_;  // (cells) [-] move (0-7) that reached the cell
  std::vector<Open> heap_;
  std::uint32_t generation_ = 0;
};

const char* plan_status_name(PlanStatus status);

}  // namespace usv::rl::nav

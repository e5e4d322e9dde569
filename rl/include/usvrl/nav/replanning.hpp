#pragma once
/// @file replanning.hpp
/// When and from where a mission plans again (issue 14, item 4): the boat has left the path by
/// more than the replanning distance (the policy went around something the chart does not show,
/// or was set off by the current), or its local target lies in a blocked cell.

#include "usvrl/nav/global_planner.hpp"
#include "usvrl/nav/pure_pursuit.hpp"

namespace usv::rl::nav {

enum class ReplanReason { kNone, kOffPath, kBlockedTarget };

/// Why the tracker's state `point` asks for a new plan, if it does.
ReplanReason replan_reason(const TrackPoint& point, const OccupancyGrid& grid,
                           double replan_distance);

/// A plan from the boat at (x, y) [m] to the goal. A boat inside the inflation band of a charted
/// obstacle (its cell blocked, though it floats) is planned from the nearest free cell of the
/// goal's water area within `reach` [m], the boat's position prepended to the waypoints; the
/// plan's status says why not when there is none.
Plan plan_from_boat(GlobalPlanner& planner, const OccupancyGrid& grid, double x, double y,
                    double goal_x, double goal_y, double reach = 10.0);

}  // namespace usv::rl::nav

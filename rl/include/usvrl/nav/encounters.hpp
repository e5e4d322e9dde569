#pragma once
/// @file encounters.hpp
/// Encounters with what the chart does not show: the uncharted obstacles that lie on a mission's
/// planned path (the planner could not know them, so the boat must leave the path to pass), and
/// the closest the boat came to them. The counts tell a controller that avoids from one that
/// does not; the picture's insets show them. The runner leaves drums out: they drift once a boat
/// wakes them, so their charted place does not say where they were.

#include "usvrl/nav/mission_record.hpp"

#include <vector>

namespace usv::rl::nav {

/// [m] an uncharted obstacle whose footprint comes this near the planned path lies on it: the
/// USV100's half beam (0.225 m) and the 0.5 m lidar collision range of Eq. 14, rounded up
inline constexpr double kOnPathGap = 1.0;

/// The gap [m] between the footprint of `o` and the polyline `path`.
double path_gap(const ChartObstacle& o, const std::vector<polygon::Point>& path);

/// The obstacles of `obstacles` within `gap` [m] of `path`.
std::vector<ChartObstacle> obstacles_on_path(const std::vector<ChartObstacle>& obstacles,
                                             const std::vector<polygon::Point>& path,
                                             double gap = kOnPathGap);

/// Keeps in `e` the closest pass of the boat at (x, y) [m] to any of `obstacles` within 30 m.
void update_encounter(Encounter& e, const std::vector<ChartObstacle>& obstacles, double x, double y,
                      bool under_policy);

}  // namespace usv::rl::nav

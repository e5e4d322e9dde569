#pragma once
/// @file navigation_summary.hpp
/// The counts and means `usv navigate` prints (docs/navigation.md#usv-navigate): outcomes with
/// 95 % Wilson intervals, collisions split charted / uncharted and by ChartKind, the driven path
/// against the planned one, mission time, the policy's share of the helm and planning time.

#include "usvrl/eval/statistics.hpp"
#include "usvrl/nav/mission_record.hpp"

#include <vector>

namespace usv::rl::nav {

/// [m] an uncharted obstacle passed this close without a collision is an avoided encounter
inline constexpr double kCloseEncounter = 3.0;

struct NavigationSummary {
  int missions = 0, success = 0, collision = 0, lost = 0, diverged = 0;
  Interval success_ci, collision_ci, lost_ci;
  int collision_charted = 0, collision_uncharted = 0;
  int charted_by_kind[kChartKinds] = {};    // collisions with charted obstacles, by ChartKind
  int uncharted_by_kind[kChartKinds] = {};  // with uncharted ones (file and drawn)
  // successful missions: the driven and the first planned path [m], their ratio of means and
  // the mean of the per-mission ratios, and the time [s]
  double mean_driven_path = 0, mean_planned_path = 0, path_ratio = 0, mean_path_ratio = 0;
  MeanInterval time;
  double policy_share = 0;  // [-] of all actions of all missions, chosen by the policy
  int replans = 0, failed_replans = 0;
  double planning_seconds = 0;       // [s] all plans, first ones included
  double mean_planning_seconds = 0;  // [s] per mission
  // missions with an uncharted obstacle on the first plan (encounters.hpp), of those the ones
  // that arrived and the ones that hit an uncharted obstacle
  int obstructed = 0, obstructed_arrived = 0, obstructed_uncharted_collisions = 0;
  int close_encounters = 0;  // missions passing within kCloseEncounter of an uncharted obstacle
                             // without hitting anything
};

NavigationSummary summarize(const std::vector<MissionRecord>& missions);

}  // namespace usv::rl::nav

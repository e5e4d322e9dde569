#pragma once
/// @file missions.hpp
/// The missions of `usv navigate` (docs/navigation.md#missions): random start and goal pairs at
/// least `min_distance` apart in a straight line, both in free water of the planner's grid and in
/// the same water area (so mutually reachable), clear of every uncharted obstacle the mission's
/// world will hold; or the chart's own [[mission]]s. Each drawn mission is a pure function of
/// (seed, mission index), from the counter-based RNG, so a run of N missions holds the first N
/// of a run of N + 1.

#include "usvrl/nav/global_planner.hpp"

#include "usv/chart.hpp"

#include <cstdint>
#include <vector>

namespace usv::rl::nav {

struct MissionSettings {
  double min_distance = 300.0;  // [m] start to goal, straight line (issue 14)
  /// [m] the start and the goal keep this much water from every uncharted obstacle: the planner
  /// cannot know them, and a boat born touching a drum has no mission to fly
  double uncharted_clearance = 5.0;
  int attempts = 4096;  // [-] pairs drawn per mission before giving up
};

/// A mission with its first plan.
struct PlannedMission {
  ChartMission mission;
  Plan plan;
  int attempts = 0;  // pairs drawn (0 for a chart's own mission)
};

/// The uncharted obstacles of world `world_key` under `seed`: the chart's own and what
/// [uncharted_random] draws for it (draw_uncharted), at their positions in the file.
std::vector<ChartObstacle> world_uncharted(const ChartSpec& chart, std::uint64_t seed,
                                           std::uint32_t world_key);

/// Random mission `index`: draws (seed, world = index, episode 0, step = attempt, stream kGoal)
/// pairs until one qualifies, plans it and heads the start along the path's first segment.
/// Throws InputError naming the chart when `attempts` pairs all fail (a chart without two free
/// points that far apart in one water area).
PlannedMission draw_mission(const ChartSpec& chart, const OccupancyGrid& grid,
                            GlobalPlanner& planner, std::uint64_t seed, std::uint32_t index,
                            const MissionSettings& settings = {});

/// Mission `index` from the chart's [[mission]]s, taken in turn (index modulo their count: a
/// world of another index draws other [uncharted_random] obstacles), planned; the start heading
/// is the file's. Throws InputError naming the chart and the mission when it has none, or when
/// the start or goal is blocked, unreachable or touches an uncharted obstacle.
PlannedMission chart_mission(const ChartSpec& chart, GlobalPlanner& planner, std::uint64_t seed,
                             std::uint32_t index, const MissionSettings& settings = {});

}  // namespace usv::rl::nav

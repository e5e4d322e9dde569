#pragma once
// The global planner's cost on a chart (`usv bench plan`, docs/benchmarks.md#global-planner): the
// occupancy grid's build and A* with smoothing between random far-apart free points, one thread.

#include "usvrl/nav/occupancy_grid.hpp"

#include "usv/chart.hpp"

#include <cstdint>

namespace usv::bench {

struct PlanTiming {
  int nx = 0, ny = 0;             // grid cells
  double build_seconds = 0;       // median of the builds
  int pairs = 0;                  // start-goal pairs planned (found)
  int unreachable = 0;            // pairs drawn whose goal was unreachable (not timed)
  double plan_seconds = 0;        // median per plan, search and smoothing
  double max_plan_seconds = 0;    // slowest
  double mean_length = 0;         // [m] of the planned paths
  double mean_straight = 0;       // [m] start-goal distance
  long long median_expanded = 0;  // cells A* expanded
};

/// Builds the grid `builds` times, then plans `pairs` random pairs of free points at least
/// `min_distance` apart (drawn from the counter-based RNG under `seed`).
PlanTiming measure_planning(const ChartSpec& chart, const rl::nav::GridSettings& settings,
                            int builds, int pairs, double min_distance, std::uint64_t seed);

}  // namespace usv::bench

#pragma once
// The static scene's spatial index, by measurement (`usv bench chart`, docs/benchmarks.md
// #chart-scenes): one lidar cast and one hull-contact test per pose on a chart, each through
// brute force, uniform grids of several cell sizes, and FCL's dynamic AABB tree broadphase.

#include "usv/chart.hpp"
#include "usv/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::bench {

struct IndexTiming {
  std::string index;           // "brute force", "grid 5 m", "FCL dynamic AABB tree", ...
  double query_us = 0;         // [us] per pose: lidar gather + cast, contact gather + test
  double mean_candidates = 0;  // elements the lidar's gather returned, per pose
  std::uint64_t checksum = 0;  // of every range: equal across indexes (same answers)
};

/// `poses` poses uniform over the chart with uniform headings (RNG under `seed`), the lidar
/// and hull of `base`; median of `repeats` passes per index, one thread.
std::vector<IndexTiming> measure_scene_indexes(const ChartSpec& chart, const ScenarioSpec& base,
                                               int poses, int repeats, std::uint64_t seed);

}  // namespace usv::bench

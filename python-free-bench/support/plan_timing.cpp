#include "support/plan_timing.hpp"

#include "support/timed_repeats.hpp"
#include "usvrl/nav/global_planner.hpp"

#include "usv/rng.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <vector>

namespace usv::bench {
namespace {

using Clock = std::chrono::steady_clock;

template <class T>
T median(std::vector<T> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

PlanTiming measure_planning(const ChartSpec& chart, const rl::nav::GridSettings& settings,
                            int builds, int pairs, double min_distance, std::uint64_t seed) {
  PlanTiming t;
  std::vector<double> build_times;
  std::unique_ptr<rl::nav::OccupancyGrid> grid;
  for (int b = 0; b < std::max(1, builds); ++b) {
    const auto t0 = Clock::now();
    grid = std::make_unique<rl::nav::OccupancyGrid>(chart, settings);
    build_times.push_back(seconds_since(t0));
  }
  t.nx = grid->nx();
  t.ny = grid->ny();
  t.build_seconds = median(build_times);
  rl::nav::GlobalPlanner planner(*grid);
  std::vector<double> plan_times;
  std::vector<long long> expanded;
  Rng rng(seed, 0, 0, 0, RngStream::kGoal);
  const auto free_point = [&] {
    for (;;) {
      const double x = rng.uniform(0, chart.width), y = rng.uniform(0, chart.height);
      if (!grid->blocked_at(x, y)) return polygon::Point{x, y};
    }
  };
  for (int attempt = 0; t.pairs < pairs && attempt < 100 * pairs; ++attempt) {
    const polygon::Point a = free_point(), b = free_point();
    if (std::hypot(b.x - a.x, b.y - a.y) < min_distance) continue;
    const auto t0 = Clock::now();
    const rl::nav::Plan p = planner.plan(a.x, a.y, b.x, b.y);
    const double seconds = seconds_since(t0);
    if (!p.found()) {
      ++t.unreachable;
      continue;
    }
    ++t.pairs;
    plan_times.push_back(seconds);
    expanded.push_back(p.expanded);
    t.mean_length += p.length;
    t.mean_straight += std::hypot(b.x - a.x, b.y - a.y);
  }
  if (t.pairs > 0) {
    t.plan_seconds = median(plan_times);
    t.max_plan_seconds = *std::max_element(plan_times.begin(), plan_times.end());
    t.median_expanded = median(expanded);
    t.mean_length /= t.pairs;
    t.mean_straight /= t.pairs;
  }
  return t;
}

}  // namespace usv::bench

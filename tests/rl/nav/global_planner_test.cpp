// rl/src/nav/global_planner.cpp and path_smoothing.cpp: A* against a brute-force search, the
// smoothed path's clearance and length, and the refusals.
#include "usvrl/nav/global_planner.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace usv::rl::nav {
namespace {

// Bellman-Ford relaxation to a fixed point over the same 8-connected moves (no corner cutting):
// slow, obviously right.
double brute_force_cost(const OccupancyGrid& g, int si, int sj, int gi, int gj) {
  const int nx = g.nx(), ny = g.ny();
  std::vector<double> cost(static_cast<std::size_t>(nx) * ny,
                           std::numeric_limits<double>::infinity());
  cost[sj * nx + si] = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        if (g.blocked(i, j) || std::isinf(cost[j * nx + i])) continue;
        for (int di = -1; di <= 1; ++di) {
          for (int dj = -1; dj <= 1; ++dj) {
            const int a = i + di, b = j + dj;
            if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx || b >= ny || g.blocked(a, b))
              continue;
            if (di != 0 && dj != 0 && (g.blocked(a, j) || g.blocked(i, b))) continue;
            const double c = cost[j * nx + i] + g.cell() * std::sqrt(double(di * di + dj * dj));
            if (c < cost[b * nx + a] - 1e-12) {
              cost[b * nx + a] = c;
              changed = true;
            }
          }
        }
      }
    }
  }
  return cost[gj * nx + gi];
}

OccupancyGrid random_grid(std::uint32_t seed, int n, double fill) {
  Rng rng(11, seed, 0, 0, RngStream::kObstacles);
  std::vector<std::uint8_t> blocked(static_cast<std::size_t>(n) * n);
  for (auto& b : blocked) b = rng.uniform() < fill ? 1 : 0;
  return OccupancyGrid(n, n, 0.5, std::move(blocked));
}

// Every point of the polyline, sampled every twentieth of a cell, lies in a free cell.
bool polyline_free(const OccupancyGrid& g, const std::vector<polygon::Point>& path) {
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double length = std::hypot(path[k].x - path[k - 1].x, path[k].y - path[k - 1].y);
    const int samples = 1 + static_cast<int>(length / (g.cell() / 20));
    for (int s = 0; s <= samples; ++s) {
      const double t = static_cast<double>(s) / samples;
      if (g.blocked_at(path[k - 1].x + t * (path[k].x - path[k - 1].x),
                       path[k - 1].y + t * (path[k].y - path[k - 1].y))) {
        return false;
      }
    }
  }
  return true;
}

TEST(NavPlanner, AStarCostEqualsBruteForceOnRandomGrids) {
  int found = 0, unreachable = 0;
  for (std::uint32_t seed = 0; seed < 60; ++seed) {
    const int n = 12 + static_cast<int>(seed % 20);
    const OccupancyGrid g = random_grid(seed, n, 0.25 + 0.005 * (seed % 30));
    GlobalPlanner planner(g);
    Rng rng(12, seed, 0, 0, RngStream::kGoal);
    for (int q = 0; q < 8; ++q) {
      const int si = static_cast<int>(rng.uniform() * n), sj = static_cast<int>(rng.uniform() * n);
      const int gi = static_cast<int>(rng.uniform() * n), gj = static_cast<int>(rng.uniform() * n);
      if (g.blocked(si, sj) || g.blocked(gi, gj)) continue;
      const Plan plan =
          planner.plan((si + 0.5) * 0.5, (sj + 0.5) * 0.5, (gi + 0.25) * 0.5, (gj + 0.75) * 0.5);
      const double truth = brute_force_cost(g, si, sj, gi, gj);
      if (std::isinf(truth)) {
        EXPECT_EQ(plan.status, PlanStatus::kUnreachable);
        ++unreachable;
        continue;
      }
      ASSERT_TRUE(plan.found()) << plan.message;
      ++found;
      EXPECT_NEAR(plan.grid_cost, truth, 1e-4 * (1 + truth)) << "seed " << seed;
      // the smoothed path: free, no longer than the grid path, from the start to the goal
      EXPECT_TRUE(polyline_free(g, plan.waypoints)) << "seed " << seed;
      EXPECT_LE(plan.length, plan.grid_length + 1e-9);
      EXPECT_DOUBLE_EQ(plan.waypoints.front().x, (si + 0.5) * 0.5);
      EXPECT_DOUBLE_EQ(plan.waypoints.back().y, (gj + 0.75) * 0.5);
    }
  }
  EXPECT_GT(found, 150);  // the grids exercise both outcomes
  EXPECT_GT(unreachable, 3);
}

TEST(NavPlanner, SmoothsAnOpenGridToOneStraightSegment) {
  const OccupancyGrid g(40, 40, 0.5, std::vector<std::uint8_t>(1600, 0));
  GlobalPlanner planner(g);
  const Plan plan = planner.plan(1.1, 1.3, 18.7, 11.2);
  ASSERT_TRUE(plan.found());
  EXPECT_EQ(plan.waypoints.size(), 2u);
  EXPECT_NEAR(plan.length, std::hypot(17.6, 9.9), 1e-12);
  EXPECT_GT(plan.grid_length, plan.length);  // the 8-connected path is longer
}

TEST(NavPlanner, RefusesBlockedEndsAndUnreachableGoals) {
  // a wall across the middle column, with a blocked cell at (2, 2)
  std::vector<std::uint8_t> cells(20 * 20, 0);
  for (int j = 0; j < 20; ++j) cells[j * 20 + 10] = 1;
  cells[2 * 20 + 2] = 1;
  const OccupancyGrid g(20, 20, 1.0, cells);
  GlobalPlanner planner(g);
  Plan p = planner.plan(2.5, 2.5, 5.5, 5.5);
  EXPECT_EQ(p.status, PlanStatus::kStartBlocked);
  EXPECT_NE(p.message.find("the start (2.50, 2.50) is blocked"), std::string::npos) << p.message;
  p = planner.plan(5.5, 5.5, 2.5, 2.5);
  EXPECT_EQ(p.status, PlanStatus::kGoalBlocked);
  p = planner.plan(5.5, 5.5, 15.5, 5.5);
  EXPECT_EQ(p.status, PlanStatus::kUnreachable);
  EXPECT_NE(p.message.find("unreachable"), std::string::npos) << p.message;
  EXPECT_TRUE(p.waypoints.empty());
  p = planner.plan(-1, 5.5, 5.5, 5.5);
  EXPECT_EQ(p.status, PlanStatus::kStartOutside);
  // the planner stays usable after refusals
  EXPECT_TRUE(planner.plan(5.5, 5.5, 5.5, 15.5).found());
}

TEST(NavPlanner, LineOfSightSeesTheCellsASegmentTouches) {
  std::vector<std::uint8_t> cells(10 * 10, 0);
  cells[5 * 10 + 5] = 1;
  const OccupancyGrid g(10, 10, 1.0, cells);
  const GlobalPlanner planner(g);
  EXPECT_FALSE(planner.line_of_sight({0.5, 0.5}, {9.5, 9.5}));  // through (5, 5)
  EXPECT_FALSE(planner.line_of_sight({4.5, 5.5}, {6.5, 5.5}));
  EXPECT_TRUE(planner.line_of_sight({0.5, 5.5}, {4.9, 5.5}));
  // through the corner (5, 6) beside the blocked cell (5, 5): both side cells count
  EXPECT_FALSE(planner.line_of_sight({3.5, 4.5}, {5.5, 6.5}));
  EXPECT_TRUE(planner.line_of_sight({5.5, 2.5}, {7.5, 4.5}));
  EXPECT_TRUE(planner.line_of_sight({0.5, 9.5}, {9.5, 9.5}));
}

}  // namespace
}  // namespace usv::rl::nav

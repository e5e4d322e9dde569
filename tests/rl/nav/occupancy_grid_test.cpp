// rl/src/nav/occupancy_grid.cpp: the rasterised chart against exact footprint gaps, and plans
// over the shipped harbour.
#include "usvrl/nav/occupancy_grid.hpp"

#include "usvrl/nav/global_planner.hpp"

#include "usv/chart.hpp"
#include "usv/chart_generator.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace usv::rl::nav {
namespace {

double nearest_gap(const ChartSpec& c, double x, double y) {
  double gap = INFINITY;
  for (const ChartObstacle& o : c.obstacles) {
    if (o.charted) gap = std::min(gap, chart_footprint_gap(o, x, y));
  }
  return gap;
}

TEST(NavGrid, BlocksExactlyTheCellsTooCloseToChartedFootprints) {
  RandomChartSettings s;
  s.density = 300;
  s.seed = 9;
  const ChartSpec c = generate_random_chart(s);
  GridSettings settings;
  settings.cell = 1.0;
  const OccupancyGrid g(c, settings);
  const double inflation = settings.inflation(), reach = inflation + std::sqrt(0.5);
  int blocked = 0;
  for (int j = 0; j < g.ny(); j += 9) {
    for (int i = 0; i < g.nx(); i += 9) {
      const double gap = nearest_gap(c, i + 0.5, j + 0.5);
      // the rule at the centre, up to rounding at the reach
      if (gap < reach - 1e-9) {
        EXPECT_TRUE(g.blocked(i, j)) << i << " " << j;
      }
      if (gap > reach + 1e-9) {
        EXPECT_FALSE(g.blocked(i, j)) << i << " " << j;
      }
      blocked += g.blocked(i, j);
      // its consequence: every corner of a free cell keeps the inflation
      if (!g.blocked(i, j)) {
        for (const auto& [cx, cy] : {std::pair{0, 0}, {1, 0}, {0, 1}, {1, 1}}) {
          EXPECT_GE(nearest_gap(c, i + cx, j + cy), inflation - 1e-9);
        }
      }
    }
  }
  EXPECT_GT(blocked, 20);
  // uncharted obstacles are not on the grid
  for (const ChartObstacle& o : c.obstacles) {
    if (!o.charted && nearest_gap(c, o.x, o.y) > reach + 1) {
      EXPECT_FALSE(g.blocked_at(o.x, o.y));
    }
  }
}

TEST(NavGrid, PlansTheHarbourMissionsAndNamesBlockingObstacles) {
  const ChartSpec c = generate_harbour_chart();
  GridSettings settings;
  settings.cell = 1.0;
  const OccupancyGrid g(c, settings);
  GlobalPlanner planner(g);
  for (const ChartMission& m : c.missions) {
    const Plan p = planner.plan(m.start_x, m.start_y, m.goal_x, m.goal_y);
    ASSERT_TRUE(p.found()) << p.message;
    EXPECT_GE(p.length, std::hypot(m.goal_x - m.start_x, m.goal_y - m.start_y) - 1e-9);
    EXPECT_LE(p.length, p.grid_length + 1e-9);
  }
  const Plan on_land = planner.plan(600, 50, 800, 800);
  EXPECT_EQ(on_land.status, PlanStatus::kStartBlocked);
  EXPECT_NE(on_land.message.find("coastline (obstacle 0)"), std::string::npos) << on_land.message;
}

}  // namespace
}  // namespace usv::rl::nav

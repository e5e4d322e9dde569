// rl/src/nav/missions.cpp: random missions are pure functions of (seed, index), 300 m apart,
// in free reachable water clear of the world's uncharted obstacles, headed along their path;
// chart missions and their refusals.
#include "usvrl/nav/missions.hpp"

#include "usv/chart_generator.hpp"
#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl::nav {
namespace {

ChartSpec test_chart() {
  RandomChartSettings s;
  s.density = 300;
  s.seed = 3;
  ChartSpec c = generate_random_chart(s);
  c.source = "test.toml";
  return c;
}

int cell_of(const OccupancyGrid& g, double x, double y) {
  return static_cast<int>(y / g.cell()) * g.nx() + static_cast<int>(x / g.cell());
}

TEST(NavMissions, RandomMissionsAreFarApartFreeReachableAndDeterministic) {
  const ChartSpec chart = test_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  GlobalPlanner planner(grid);
  for (std::uint32_t m = 0; m < 6; ++m) {
    const PlannedMission a = draw_mission(chart, grid, planner, 7, m);
    const ChartMission& c = a.mission;
    EXPECT_GE(std::hypot(c.goal_x - c.start_x, c.goal_y - c.start_y), 300.0);
    EXPECT_FALSE(grid.blocked_at(c.start_x, c.start_y));
    EXPECT_FALSE(grid.blocked_at(c.goal_x, c.goal_y));
    EXPECT_EQ(grid.area(cell_of(grid, c.start_x, c.start_y)),
              grid.area(cell_of(grid, c.goal_x, c.goal_y)));
    ASSERT_TRUE(a.plan.found());
    for (const ChartObstacle& o : world_uncharted(chart, 7, m)) {
      EXPECT_GE(chart_footprint_gap(o, c.start_x, c.start_y), 5.0);
      EXPECT_GE(chart_footprint_gap(o, c.goal_x, c.goal_y), 5.0);
    }
    const polygon::Point p0 = a.plan.waypoints[0], p1 = a.plan.waypoints[1];
    EXPECT_NEAR(c.start_heading, std::atan2(p1.y - p0.y, p1.x - p0.x), 1e-12);
    // a pure function of (seed, index): again, and from another planner
    GlobalPlanner other(grid);
    const PlannedMission b = draw_mission(chart, grid, other, 7, m);
    EXPECT_EQ(b.mission.start_x, c.start_x);
    EXPECT_EQ(b.mission.goal_y, c.goal_y);
    EXPECT_EQ(b.plan.length, a.plan.length);
  }
  const ChartMission m0 = draw_mission(chart, grid, planner, 7, 0).mission;
  EXPECT_NE(draw_mission(chart, grid, planner, 7, 1).mission.start_x, m0.start_x);
  EXPECT_NE(draw_mission(chart, grid, planner, 8, 0).mission.start_x, m0.start_x);
}

TEST(NavMissions, RefusesAChartWithoutSuchPairs) {
  const ChartSpec chart = test_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  GlobalPlanner planner(grid);
  MissionSettings far;
  far.min_distance = 2000;  // longer than the 1 km chart's diagonal
  far.attempts = 50;
  try {
    draw_mission(chart, grid, planner, 1, 0, far);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.toml: no mission 0 after 50 draws"),
              std::string::npos)
        << e.what();
  }
}

TEST(NavMissions, ChartMissionsInTurnAndTheirRefusals) {
  ChartSpec chart = test_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  GlobalPlanner planner(grid);
  EXPECT_THROW(chart_mission(chart, planner, 1, 0), InputError);  // none in the file
  const PlannedMission drawn = draw_mission(chart, grid, planner, 1, 0);
  chart.missions = {drawn.mission, drawn.mission};
  chart.missions[1].start_heading = 1.25;
  const PlannedMission m2 = chart_mission(chart, planner, 1, 3);  // 3 mod 2 = 1
  EXPECT_EQ(m2.mission.start_heading, 1.25);
  EXPECT_TRUE(m2.plan.found());
  // a goal inside a charted obstacle's band
  for (const ChartObstacle& o : chart.obstacles) {
    if (!o.charted || chart_shape(o.kind) != ChartShape::kCylinder) continue;
    chart.missions[0].goal_x = o.x;
    chart.missions[0].goal_y = o.y;
    break;
  }
  try {
    chart_mission(chart, planner, 1, 0);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test.toml: [[mission]] 1: "), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace usv::rl::nav

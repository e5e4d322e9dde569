// rl/src/nav/replanning.cpp and mission_guide.cpp: the replanning triggers, planning from a boat
// inside an inflation band, and a guide that replans once the boat is pushed off its path.
#include "usvrl/nav/replanning.hpp"

#include "usvrl/nav/mission_guide.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl::nav {
namespace {

// 100 x 60 cells of 1 m, a wall at x in [40, 44) from y = 0 to 45: paths pass above it
OccupancyGrid walled_grid() {
  std::vector<std::uint8_t> cells(100 * 60, 0);
  for (int j = 0; j < 45; ++j) {
    for (int i = 40; i < 44; ++i) cells[j * 100 + i] = 1;
  }
  return OccupancyGrid(100, 60, 1.0, cells);
}

TEST(NavReplanning, TriggersOffThePathAndOnABlockedTarget) {
  const OccupancyGrid grid = walled_grid();
  TrackPoint p;
  p.target = {20, 20};
  p.cross_track = 3;
  EXPECT_EQ(replan_reason(p, grid, 8.0), ReplanReason::kNone);
  p.cross_track = 8.5;
  EXPECT_EQ(replan_reason(p, grid, 8.0), ReplanReason::kOffPath);
  p.cross_track = 1;
  p.target = {41.5, 10};  // inside the wall
  EXPECT_EQ(replan_reason(p, grid, 8.0), ReplanReason::kBlockedTarget);
}

TEST(NavReplanning, PlansFromTheNearestFreeCellWhenTheBoatIsInABlockedOne) {
  const OccupancyGrid grid = walled_grid();
  GlobalPlanner planner(grid);
  EXPECT_EQ(planner.plan(40.2, 20, 80, 20).status, PlanStatus::kStartBlocked);
  const Plan p = plan_from_boat(planner, grid, 40.2, 20, 80, 20);
  ASSERT_TRUE(p.found()) << p.message;
  EXPECT_DOUBLE_EQ(p.waypoints.front().x, 40.2);  // the boat first
  EXPECT_DOUBLE_EQ(p.waypoints[1].x, 39.5);       // then the free cell west of the wall
  EXPECT_DOUBLE_EQ(p.waypoints.back().x, 80);
  // too far from free water: the planner's refusal stands
  EXPECT_EQ(plan_from_boat(planner, grid, 42, 20, 80, 20, 0.5).status, PlanStatus::kStartBlocked);
}

TEST(NavReplanning, GuideReplansOncePushedOffItsPath) {
  const OccupancyGrid grid = walled_grid();
  GlobalPlanner planner(grid);
  const Plan plan = planner.plan(10, 50, 90, 50);  // straight above the wall
  ASSERT_TRUE(plan.found());
  ASSERT_EQ(plan.waypoints.size(), 2u);
  NavigationSettings s;
  s.replan_distance = 8;
  s.replan_interval = 1.0;
  MissionGuide guide(plan, 90, 50, s, 0.1);
  MissionGuide::Guidance g = guide.update(planner, grid, 10, 50, 1);
  EXPECT_EQ(g.replanned, ReplanReason::kNone);
  EXPECT_NEAR(g.target.y, 50, 1e-9);
  EXPECT_FALSE(g.terminal);
  for (int k = 0; k < 10; ++k) guide.update(planner, grid, 20, 50, 1);
  // 9 m off the path: a new plan from the boat, its target toward the goal from there
  g = guide.update(planner, grid, 30, 41, 1);
  EXPECT_EQ(g.replanned, ReplanReason::kOffPath);
  EXPECT_EQ(guide.replans(), 1);
  EXPECT_DOUBLE_EQ(guide.tracker().path().front().y, 41);
  // within the interval no second plan, though still off the first path's line
  g = guide.update(planner, grid, 30, 30, 1);
  EXPECT_EQ(g.replanned, ReplanReason::kNone);
  // near the goal the target is the goal
  g = guide.update(planner, grid, 88, 50, 1);
  EXPECT_TRUE(g.terminal);
  EXPECT_DOUBLE_EQ(g.target.x, 90);
}

}  // namespace
}  // namespace usv::rl::nav

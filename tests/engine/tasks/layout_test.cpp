// Tests engine/src/tasks/layout.cpp and layout_feasibility.cpp: a layout is a pure function of
// its key, drawn within the generator's ranges; unsolvable draws are redrawn, and when none is
// solvable the world falls back to the file's own layout.
#include "tasks/layout.hpp"

#include "support/layout_drawer.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace usv {
namespace {

ScenarioSpec open_sea(const std::vector<std::string>& overrides = {}) {
  return load_scenario_file(resolve_scenario_path("open-sea"), overrides);
}

using test::Drawer;

TEST(Layout, SameKeySameLayoutOtherKeyOtherLayout) {
  const ScenarioSpec s = open_sea();
  Drawer a(s), b(s);
  const detail::DrawnLayout first = a.draw(3, 5);
  const detail::DrawnLayout again = b.draw(3, 5);
  ASSERT_EQ(first.count, again.count);
  EXPECT_EQ(first.arena_width, again.arena_width);
  EXPECT_EQ(first.start.goal_x, again.start.goal_x);
  for (int i = 0; i < first.count; ++i) {
    EXPECT_EQ(a.x[i], b.x[i]);
    EXPECT_EQ(a.y[i], b.y[i]);
    EXPECT_EQ(a.shapes[i].radius, b.shapes[i].radius);
  }
  const detail::DrawnLayout other = b.draw(3, 6), world = b.draw(4, 5);
  EXPECT_NE(other.start.goal_x, first.start.goal_x);
  EXPECT_NE(world.start.goal_x, first.start.goal_x);
  const detail::WorldWater w1 = detail::draw_water(a.generator, 11, 3, 5);
  const detail::WorldWater w2 = detail::draw_water(b.generator, 11, 3, 5);
  EXPECT_EQ(w1.current_x, w2.current_x);
  EXPECT_EQ(w1.wave_level, w2.wave_level);
}

TEST(Layout, DrawsStayInsideTheRanges) {
  const ScenarioSpec s = open_sea();
  const GeneratorSpec& g = *s.generator;
  Drawer d(s);
  int levels[4] = {0, 0, 0, 0};
  for (std::uint32_t world = 0; world < 200; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    EXPECT_GE(l.arena_width, g.arena_width.min);
    EXPECT_LE(l.arena_width, g.arena_width.max);
    EXPECT_LE(l.count, d.generator.capacity);
    EXPECT_LE(l.drums, g.drums.count.max);
    for (int i = 0; i < l.drums; ++i) EXPECT_EQ(d.shapes[i].kind, ObstacleKind::kDrum);
    for (int i = 0; i < l.count; ++i) {
      EXPECT_LE(d.shapes[i].bound_radius, 2.5f + 1e-6f);
      EXPECT_GT(d.shapes[i].height, 0.0f);
    }
    const detail::WorldWater w = detail::draw_water(d.generator, 11, world, 1);
    ASSERT_GE(w.wave_level, 1);
    ASSERT_LE(w.wave_level, 3);
    ++levels[w.wave_level];
    EXPECT_LE(std::hypot(w.current_x, w.current_y), 0.25f + 1e-6f);
    EXPECT_LE(std::hypot(w.wind_x, w.wind_y), 9.0f + 1e-5f);
    EXPECT_LE(w.noise_sigma, std::sqrt(0.5f) + 1e-6f);
  }
  EXPECT_GT(levels[1] * levels[2] * levels[3], 0);  // every level drawn
}

// A breakwater: one line of buoys with no gap, longer than the arena's diagonal, cuts many starts
// off their goals; those layouts must be redrawn, and every accepted one be solvable.
TEST(Layout, UnsolvableDrawsAreRedrawn) {
  const ScenarioSpec s = open_sea(
      {"generator.arena_width_m = 14", "generator.arena_height_m = 14",
       "generator.buoys = {count = 0}", "generator.drums = {count = 0}",
       "generator.reefs = {count = 0}", "generator.moored = {count = 0}",
       "generator.clusters = {count = 0}", "generator.reef_fields = {count = 0}",
       "generator.lines = {count = 1, buoys = 80, gaps = 0, spacing_m = 0.4, radius_m = 0.2}",
       "generator.barriers = {count = 0}", "episode.min_goal_distance_m = 4"});
  Drawer d(s);
  int redrawn = 0;
  for (std::uint32_t world = 0; world < 100; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    redrawn += l.attempts > 1;
    if (l.start.fallback) continue;
    const double path = d.grid.shortest_path(d.view(l.count), l.arena_width, l.arena_height,
                                             d.generator.inflate, l.start.start_x, l.start.start_y,
                                             l.start.goal_x, l.start.goal_y, d.generator.max_path);
    EXPECT_GE(path, 0) << "world " << world;
  }
  EXPECT_GT(redrawn, 10);
}

// Barriers are laid across the course: start and goal on either side of the line, crossing it
// within `at` of the course, within `skew` of square to it, clear of its buoys, and in the way.
TEST(Layout, BarriersLieAcrossTheCourse) {
  const ScenarioSpec s = open_sea(
      {"generator.buoys = {count = 0}", "generator.drums = {count = 0}",
       "generator.reefs = {count = 0}", "generator.moored = {count = 0}",
       "generator.clusters = {count = 0}", "generator.reef_fields = {count = 0}",
       "generator.lines = {count = 0}",
       "generator.barriers = {count = 1, buoys = 30, gaps = 1, spacing_m = 1.0, gap_m = 3.0, "
       "at = [0.4, 0.6], skew_deg = 20}"});
  Drawer d(s);
  int blocked = 0, drawn = 0;
  for (std::uint32_t world = 0; world < 100; ++world) {
    const detail::DrawnLayout l = d.draw(world, 1);
    if (l.start.fallback) continue;
    ++drawn;
    ASSERT_GE(l.count, 26) << "world " << world;  // 30 buoys, a 3 m gap removes 2 to 4
    ASSERT_LE(l.count, 28) << "world " << world;
    // the line through its two end buoys (a gap may take an end: they are still on the line)
    const double ax = d.x[0], ay = d.y[0], bx = d.x[l.count - 1], by = d.y[l.count - 1];
    const double ux = bx - ax, uy = by - ay;
    const double sx = l.start.start_x, sy = l.start.start_y;
    const double gx = l.start.goal_x, gy = l.start.goal_y;
    const double side_start = ux * (sy - ay) - uy * (sx - ax);
    const double side_goal = ux * (gy - ay) - uy * (gx - ax);
    EXPECT_LT(side_start * side_goal, 0) << "world " << world;
    // where the course crosses the line, as a fraction of the course
    const double at = side_start / (side_start - side_goal);
    EXPECT_GT(at, 0.4 - 1e-4) << "world " << world;
    EXPECT_LT(at, 0.6 + 1e-4) << "world " << world;
    const double cx = gx - sx, cy = gy - sy;
    const double cosine = std::fabs(ux * cx + uy * cy) / (std::hypot(ux, uy) * std::hypot(cx, cy));
    EXPECT_LT(cosine, std::sin(20 * kPi / 180) + 1e-4) << "world " << world;
    EXPECT_TRUE(detail::start_goal_clear(d.rules, d.view(l.count), l.start)) << "world " << world;
    const double path = d.grid.shortest_path(d.view(l.count), l.arena_width, l.arena_height,
                                             d.generator.inflate, sx, sy, gx, gy, 1e9);
    ASSERT_GE(path, 0) << "world " << world;
    // shortest_path is the straight line itself when that is clear
    blocked += path > std::hypot(cx, cy) + 1e-3;
  }
  EXPECT_GT(drawn, 90);
  // the straight course is blocked unless the gap (3 m of 29) happens to lie on it
  EXPECT_GT(blocked, 70);
}

// A generator without barriers draws the same layouts, bit for bit, as before they existed:
// barriers are drawn last, from the same stream.
TEST(Layout, BarriersLeaveTheOtherObstaclesAsTheyWere) {
  const ScenarioSpec without = open_sea({"generator.barriers = {count = 0}"});
  const ScenarioSpec with =
      open_sea({"generator.barriers = {count = 1, buoys = 6, gaps = 1, gap_m = 0.5}"});
  Drawer a(without), b(with);
  int compared = 0;
  for (std::uint32_t world = 0; world < 50; ++world) {
    const detail::DrawnLayout la = a.draw(world, 1), lb = b.draw(world, 1);
    if (la.attempts != 1 || lb.attempts != 1) continue;  // a redraw draws anew
    ++compared;
    EXPECT_EQ(la.start.start_x, lb.start.start_x) << "world " << world;
    EXPECT_EQ(la.start.goal_y, lb.start.goal_y) << "world " << world;
    ASSERT_GT(lb.count, la.count) << "world " << world;
    for (int i = 0; i < la.count; ++i) {
      EXPECT_EQ(a.x[i], b.x[i]) << "world " << world;
      EXPECT_EQ(a.y[i], b.y[i]) << "world " << world;
    }
  }
  EXPECT_GT(compared, 25);
}

// Under hull_or_lidar a path keeps the lidar's collision range off every obstacle, not only
// half the beam: a gapless fence of buoys whose surfaces are 0.6 m apart lets the hull through
// but ends every episode that tries, so no draw behind it is solvable.
TEST(Layout, APathKeepsTheLidarsCollisionRange) {
  const std::vector<std::string> fence = {
      "generator.buoys = {count = 0}",
      "generator.drums = {count = 0}",
      "generator.reefs = {count = 0}",
      "generator.moored = {count = 0}",
      "generator.lines = {count = 0}",
      "generator.clusters = {count = 0}",
      "generator.reef_fields = {count = 0}",
      "generator.attempts = 4",
      "generator.barriers = {count = 1, buoys = 60, gaps = 0, spacing_m = 1.0, radius_m = 0.2}"};
  const ScenarioSpec lidar = open_sea(fence);
  EXPECT_EQ(detail::passage_clearance(lidar), 0.5);
  Drawer d(lidar);
  for (std::uint32_t world = 0; world < 20; ++world) {
    EXPECT_TRUE(d.draw(world, 1).start.fallback) << "world " << world;
  }
  std::vector<std::string> hull = fence;
  hull.push_back("episode.collision = \"hull\"");
  EXPECT_EQ(detail::passage_clearance(open_sea(hull)), 0.225);
}

TEST(Layout, NoSolvableDrawFallsBackToTheFileLayout) {
  // the drawn arenas are too small for the goal distance: every draw fails, the file's open
  // 30 m arena and its fallback pair are used
  const ScenarioSpec s = open_sea({"generator.arena_width_m = 4", "generator.arena_height_m = 4",
                                   "episode.margin_m = 1.0", "generator.attempts = 3"});
  Drawer d(s);
  const detail::DrawnLayout l = d.draw(0, 1);
  EXPECT_TRUE(l.start.fallback);
  EXPECT_EQ(l.attempts, 3);
  EXPECT_EQ(l.count, 0);
  EXPECT_EQ(l.arena_width, 30.0f);
}

TEST(FeasibilityGrid, FindsTheWayAroundAWallAndNotThroughIt) {
  detail::FeasibilityGrid grid;
  grid.reserve(10, 10);
  // a wall of boxes across x = 5 from y = 0 to 8: the way round is over its end
  const detail::ObstacleShape wall = detail::generated_shape(ObstacleKind::kReef, 0, 0.4, 8, 0.1);
  const Real x[] = {5}, y[] = {4}, yaw[] = {0};
  const detail::ObstacleView view{&wall, x, y, yaw, 1};
  const double path = grid.shortest_path(view, 10, 10, 0.25, 2, 2, 8, 2, 100);
  EXPECT_GT(path, 2 * std::hypot(2.5, 6.0));  // up past the wall's end at y = 8 and down
  EXPECT_LT(path, 16);
  EXPECT_LT(grid.shortest_path(view, 10, 10, 0.25, 2, 2, 8, 2, 10), 0);  // beyond max_path
  // closed: the wall spans the whole arena
  const detail::ObstacleShape full = detail::generated_shape(ObstacleKind::kReef, 0, 0.4, 20, 0.1);
  const detail::ObstacleView closed{&full, x, y, yaw, 1};
  EXPECT_LT(grid.shortest_path(closed, 10, 10, 0.25, 2, 2, 8, 2, 100), 0);
  // clear water: the straight line
  EXPECT_NEAR(grid.shortest_path(view, 10, 10, 0.25, 1, 9.5, 9, 9.5, 100), 8.0, 1e-9);
}

}  // namespace
}  // namespace usv

// engine/src/env/chart_worlds.cpp and usv/chart_scenario.hpp: worlds on a chart. Missions start
// where asked, set_goal moves the goal without a reward jump and waypoints do not end the
// episode, collisions name the chart obstacle, drums sleep until a boat comes near and then
// drift, and the whole env state is independent of the thread count.
#include "support/scenes.hpp"

#include "usv/chart_scenario.hpp"
#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace usv {
namespace {

const std::string kHarbour = std::string(USV_SCENARIO_DIR) + "/maps/harbour.toml";

ChartSpec empty_chart() {
  ChartSpec c;
  c.name = "empty";
  c.source = "test chart";
  c.width = c.height = 1000;
  return c;
}

ChartObstacle pier(double x, double y) {
  ChartObstacle o;
  o.kind = ChartKind::kPier;
  o.x = x, o.y = y, o.length = 2, o.width = 6, o.height = 1;
  return o;
}

ChartObstacle drum(double x, double y) {
  ChartObstacle o;
  o.kind = ChartKind::kDrum;
  o.charted = false;
  o.x = x, o.y = y, o.radius = 0.3, o.height = 0.6;  // the level ring sees it
  return o;
}

BatchEnv mission_env(const ScenarioSpec& s, std::vector<WorldMission> missions, int threads = 1) {
  EnvConfig c;
  c.num_worlds = static_cast<int>(missions.size());
  c.num_threads = threads;
  c.seed = 3;
  c.world_mission = std::move(missions);
  return BatchEnv(s, c);
}

TEST(ChartEnv, ObservationKeepsTheBaseScenariosScale) {
  const ScenarioSpec base = test::scenario("phase2");
  const BatchEnv env =
      mission_env(chart_scenario(base, load_chart_file(kHarbour)), {{100, 100, 0, 110, 100}});
  EXPECT_FLOAT_EQ(env.spec().scale.goal_distance,
                  static_cast<float>(1 / std::hypot(base.arena_width, base.arena_height)));
  EXPECT_EQ(env.scenario().arena_width, 1200);
}

TEST(ChartEnv, TheChartReplacesTheBaseLayout) {
  for (const char* name : {"phase1", "open-sea"}) {  // five buoys; a generator
    const ScenarioSpec s = chart_scenario(test::scenario(name), load_chart_file(kHarbour));
    EXPECT_TRUE(s.obstacles.empty()) << name;
    EXPECT_FALSE(s.generator) << name;
    EnvConfig c;
    c.num_worlds = 2;
    const BatchEnv env(s, c);
    EXPECT_EQ(env.num_obstacles(), 27 + 32) << name;  // [uncharted_random]'s maxima, woken drums
  }
}

TEST(ChartEnv, MissionsStartWhereAskedAndSetGoalRewritesTheObservation) {
  const ChartSpec chart = load_chart_file(kHarbour);
  ASSERT_GE(chart.missions.size(), 2u);
  std::vector<WorldMission> missions;
  for (int m = 0; m < 2; ++m) {
    const ChartMission& c = chart.missions[m];
    missions.push_back({c.start_x, c.start_y, c.start_heading, c.goal_x, c.goal_y});
  }
  BatchEnv env = mission_env(chart_scenario(test::scenario("phase2"), chart), missions);
  const float scale = env.spec().scale.goal_distance;
  for (int w = 0; w < 2; ++w) {
    EXPECT_FLOAT_EQ(env.state().hull_x[w], static_cast<float>(missions[w].start_x));
    EXPECT_FLOAT_EQ(env.state().hull_y[w], static_cast<float>(missions[w].start_y));
    const double d = std::hypot(missions[w].goal_x - missions[w].start_x,
                                missions[w].goal_y - missions[w].start_y);
    EXPECT_NEAR(env.observations()[w * env.obs_dim()], d * scale, 1e-3);
  }
  // a target 8 m dead ahead of world 0
  const float x = env.state().hull_x[0], y = env.state().hull_y[0], psi = env.state().hull_psi[0];
  env.set_goal(0, x + 8 * std::cos(psi), y + 8 * std::sin(psi), false);
  EXPECT_NEAR(env.observations()[kObsGoalDistance], 8 * scale, 1e-5);
  EXPECT_NEAR(env.observations()[kObsGoalBearing], 0, 1e-5);
  EXPECT_THROW(env.set_goal(2, 0, 0, true), InputError);
  EXPECT_THROW(env.set_goal(0, std::nan(""), 0, true), InputError);
}

TEST(ChartEnv, WaypointsAreNotReachedButTerminalGoalsAre) {
  ScenarioSpec base = test::scenario("phase2");
  BatchEnv env = mission_env(chart_scenario(base, empty_chart()), {{500, 500, 0, 520, 500}});
  const std::vector<float> idle = {0.0f, 0.0f};
  env.set_goal(0, 500.2, 500, false);  // inside the goal radius, as a waypoint
  env.step(idle.data());
  EXPECT_FALSE(env.terminated()[0]);
  EXPECT_EQ(env.step_terms()[kGoalTerm], 0.0f);
  // no reward jump from the move: the distance term is the boat's drift only
  EXPECT_NEAR(env.step_terms()[kDistanceTerm], 0, 1e-3);
  env.set_goal(0, 500.2, 500, true);
  env.step(idle.data());
  EXPECT_TRUE(env.terminated()[0]);
  EXPECT_EQ(env.episode_records()[0].outcome, Outcome::kSuccess);
}

TEST(ChartEnv, CollisionsNameTheChartObstacle) {
  for (const CollisionRule rule : {CollisionRule::kHull, CollisionRule::kHullOrLidar}) {
    ScenarioSpec base = test::scenario("phase2");
    base.episode.collision = rule;
    ChartSpec chart = empty_chart();
    chart.obstacles = {drum(300, 300), pier(506, 500)};
    BatchEnv env = mission_env(chart_scenario(base, chart), {{500, 500, 0, 520, 500}});
    const std::vector<float> ahead = {1.0f, 0.0f};
    bool ended = false;
    for (int i = 0; i < 100 && !ended; ++i) {
      env.step(ahead.data());
      ended = env.terminated()[0];
    }
    ASSERT_TRUE(ended);
    const EpisodeRecord& r = env.episode_records()[0];
    EXPECT_EQ(r.outcome, Outcome::kCollision);
    EXPECT_EQ(r.collision_chart_obstacle, 1);
    EXPECT_EQ(r.collision_chart_kind, static_cast<int>(ChartKind::kPier));
    EXPECT_EQ(r.collision_charted, 1);
    EXPECT_EQ(r.collision_obstacle, env.num_obstacles() + 1);
  }
}

TEST(ChartEnv, DrumsSleepUntilABoatComesNearThenDrift) {
  ScenarioSpec base = test::scenario("phase2");
  ChartSpec chart = empty_chart();
  chart.water.current_speed = 0.3;
  chart.water.current_direction = kPi / 2;  // toward +y
  chart.obstacles = {drum(506, 500), drum(700, 700)};
  BatchEnv env = mission_env(chart_scenario(base, chart), {{500, 500, 0, 520, 520}});
  ASSERT_EQ(env.obstacle_counts()[0], 1);  // the near drum, woken at the reset
  EXPECT_FLOAT_EQ(env.obstacle_x()[0], 506);
  EXPECT_LT(env.true_features()[0 * 30 + 15], 6.0f);  // and seen dead ahead
  const std::vector<float> idle = {0.0f, 0.0f};
  for (int i = 0; i < 50; ++i) env.step(idle.data());  // 5 s
  EXPECT_EQ(env.obstacle_counts()[0], 1);              // the far drum sleeps on
  // relaxation toward the current (tau 2 s): 0.3 (5 - 2 (1 - e^-2.5)) = 1.0 m
  EXPECT_NEAR(env.obstacle_y()[0] - 500, 1.0, 0.15);
  EXPECT_NEAR(env.obstacle_x()[0], 506, 0.05);
}

TEST(ChartEnv, StateIsIndependentOfTheThreadCount) {
  const ChartSpec chart = load_chart_file(kHarbour);
  const ScenarioSpec s = chart_scenario(test::scenario("phase2"), chart);
  std::uint64_t hashes[2] = {};
  for (const int threads : {1, 2}) {
    EnvConfig c;
    c.num_worlds = 48;
    c.num_threads = threads;
    c.seed = 9;
    BatchEnv env(s, c);
    int drawn = 0;
    for (int w = 0; w < 48; ++w) drawn += env.obstacle_counts()[w];
    EXPECT_GT(drawn, 48 * 8);  // [uncharted_random]: 8 to 27 per world
    std::vector<float> actions(96);
    for (int w = 0; w < 48; ++w) actions[2 * w] = 0.8f, actions[2 * w + 1] = (w % 7 - 3) * 0.3f;
    for (int i = 0; i < 150; ++i) env.step(actions.data());
    hashes[threads - 1] = env.state_hash();
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

// Each world casts from its near list (a cache regathered every few metres); cast_beams casts
// from a fresh gather. Pooled, they agree to the bit at every step, and so do the contacts'
// outcomes (the collisions end episodes the same way in both thread counts above).
TEST(ChartEnv, NearListsSeeWhatAFreshGatherSees) {
  const ScenarioSpec s = chart_scenario(test::scenario("phase2"), load_chart_file(kHarbour));
  EnvConfig c;
  c.num_worlds = 24;
  c.seed = 4;
  BatchEnv env(s, c);
  std::vector<float> actions(48), beams(3 * env.num_beams());
  for (int w = 0; w < 24; ++w) actions[2 * w] = 1.0f, actions[2 * w + 1] = (w % 5 - 2) * 0.2f;
  const int sectors = env.spec().sectors, per = env.num_beams() / sectors;
  long returns = 0;
  for (int step = 0; step < 120; ++step) {
    env.step(actions.data());
    for (int w = 0; w < 24; ++w) {
      env.cast_beams(w, beams.data());
      for (int f = 0; f < 3 * sectors; ++f) {
        float m = env.spec().max_range;
        for (int b = 0; b < per; ++b)
          m = std::min(m, beams[(f / sectors) * env.num_beams() + (f % sectors) * per + b]);
        ASSERT_EQ(env.true_features()[w * 3 * sectors + f], m) << "step " << step << " world " << w;
        returns += m < env.spec().max_range;
      }
    }
  }
  EXPECT_GT(returns, 24 * 60);  // the harbour is busy (2725 sector returns)
}

TEST(ChartEnv, RefusesTheBox2DReferenceAndBadMissions) {
  const ChartSpec chart = load_chart_file(kHarbour);
  EnvConfig c;
  c.lidar = LidarBackend::kBox2D;
  EXPECT_THROW(BatchEnv(chart_scenario(test::scenario("phase2"), chart), c), InputError);
  c.lidar = LidarBackend::kVectorized;
  c.num_worlds = 2;
  c.world_mission = {{1, 1, 0, 2, 2}};
  EXPECT_THROW(BatchEnv(chart_scenario(test::scenario("phase2"), chart), c), InputError);
}

}  // namespace
}  // namespace usv

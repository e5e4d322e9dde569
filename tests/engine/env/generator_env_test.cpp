// Tests the generator inside BatchEnv (engine/src/env/episode.cpp, analysis.cpp): each world
// draws its own layout and water at every reset, bitwise alike for any thread count; the
// observation does not depend on the arena a world drew.
#include "support/scenes.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace usv {
namespace {

ScenarioSpec open_sea(const std::vector<std::string>& overrides = {}) {
  return load_scenario_file(resolve_scenario_path("open-sea"), overrides);
}

EnvConfig config(int worlds, int threads) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.num_threads = threads;
  c.seed = 5;
  return c;
}

void drive(BatchEnv& env, int steps) {
  const int n = env.num_worlds();
  std::vector<float> a(2 * static_cast<std::size_t>(n));
  for (int t = 0; t < steps; ++t) {
    for (int w = 0; w < n; ++w) {
      Rng rng(5, static_cast<std::uint32_t>(w), 0, static_cast<std::uint32_t>(t),
              RngStream::kPolicy);
      a[2 * w] = static_cast<float>(rng.uniform(0.5, 1.0));
      a[2 * w + 1] = static_cast<float>(rng.uniform(-1, 1));
    }
    env.step(a.data());
  }
}

TEST(GeneratorEnv, MultiEpisodeRolloutIsTheSameForOneAndTwoThreads) {
  // short episodes, with goals a boat can reach in them (the reset rule)
  const ScenarioSpec s = open_sea({"episode.max_steps = 25", "episode.min_goal_distance_m = 2",
                                   "episode.max_goal_distance_m = 3"});
  BatchEnv one(s, config(48, 1)), two(s, config(48, 2));
  EXPECT_EQ(one.state_hash(), two.state_hash());
  drive(one, 110);
  drive(two, 110);
  EXPECT_EQ(one.state_hash(), two.state_hash());
  for (int w = 0; w < 48; ++w) {
    EXPECT_GE(one.state().world_episode[w], 5u) << "world " << w;  // four resets at least
  }
}

TEST(GeneratorEnv, WorldsDrawTheirOwnLayoutAndWater) {
  const BatchEnv env(open_sea(), config(32, 2));
  std::set<float> currents, arenas;
  std::set<int> counts;
  for (int w = 0; w < 32; ++w) {
    currents.insert(env.state().water_current_x[w]);
    const BatchEnv::WorldLayout layout = env.layout(w);
    arenas.insert(static_cast<float>(layout.arena_width));
    counts.insert(env.obstacle_counts()[w]);
    EXPECT_EQ(static_cast<int>(layout.obstacles.size()), env.obstacle_counts()[w]);
    EXPECT_LE(env.obstacle_counts()[w], env.num_obstacles());
    // the env's first episode is the draw a tool sees for the same key
    const BatchEnv::WorldLayout drawn = env.draw_layout(static_cast<std::uint32_t>(w), 1);
    ASSERT_EQ(drawn.obstacles.size(), layout.obstacles.size());
    for (std::size_t i = 0; i < drawn.obstacles.size(); ++i) {
      EXPECT_EQ(drawn.obstacles[i].x, layout.obstacles[i].x);
      EXPECT_EQ(drawn.obstacles[i].radius, layout.obstacles[i].radius);
    }
    EXPECT_EQ(static_cast<float>(drawn.goal_x), env.goal_x()[w]);
  }
  EXPECT_GT(currents.size(), 20u);
  EXPECT_GT(arenas.size(), 20u);
  EXPECT_GT(counts.size(), 4u);
}

TEST(GeneratorEnv, ObservationDoesNotDependOnTheArena) {
  const ScenarioSpec small =
      open_sea({"generator.arena_width_m = 20", "generator.arena_height_m = 20"});
  const ScenarioSpec large =
      open_sea({"generator.arena_width_m = 40", "generator.arena_height_m = 40"});
  const BatchEnv a(small, config(16, 1)), b(large, config(16, 1));
  EXPECT_EQ(a.spec().scale.goal_distance, b.spec().scale.goal_distance);
  EXPECT_FLOAT_EQ(a.spec().scale.goal_distance, static_cast<float>(1.0 / 42.43));
  for (const BatchEnv* env : {&a, &b}) {
    for (int w = 0; w < 16; ++w) {
      const float dx = env->goal_x()[w] - env->state().hull_x[w];
      const float dy = env->goal_y()[w] - env->state().hull_y[w];
      EXPECT_FLOAT_EQ(env->observations()[static_cast<std::size_t>(w) * env->obs_dim()],
                      std::sqrt(dx * dx + dy * dy) * env->spec().scale.goal_distance);
    }
  }
}

TEST(GeneratorEnv, TheBox2dReferenceIsRefused) {
  EnvConfig c = config(2, 1);
  c.lidar = LidarBackend::kBox2D;
  try {
    BatchEnv env(open_sea(), c);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("generator: the Box2D lidar reference"),
              std::string::npos)
        << error.what();
  }
}

TEST(GeneratorEnv, ResetFeasibilityCountsRedraws) {
  const BatchEnv env(open_sea(), config(1, 1));
  const BatchEnv::ResetFeasibility f = env.reset_feasibility(1.0, 200);
  EXPECT_GT(f.feasible, 0.9);
  EXPECT_GE(f.mean_attempts, 1.0);
  EXPECT_LT(f.fallback, 0.02);
  EXPECT_GT(f.mean_obstacles, 5.0);
  // open sea's lines seldom stand between start and goal (3 % of 500 draws over 1.25 x); lines
  // laid across every course make the boat go round far more often
  EXPECT_LT(f.detoured, 0.1);
  const BatchEnv fenced(
      open_sea({"generator.barriers = {count = 1, buoys = 30, gaps = 1, gap_m = 3.0}"}),
      config(1, 1));
  const BatchEnv::ResetFeasibility g = fenced.reset_feasibility(1.0, 200);
  EXPECT_GT(g.detoured, 2 * f.detoured + 0.05);
  EXPECT_GT(g.redrawn, f.redrawn);
}

}  // namespace
}  // namespace usv

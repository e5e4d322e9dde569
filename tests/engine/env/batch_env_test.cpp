// Tests engine/src/env/batch_env.cpp: episode semantics, records, noise that never touches the
// ground truth, drifting drums, NaN containment and determinism across thread counts.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

namespace usv {
namespace {

EnvConfig config(int worlds, int threads = 1, std::uint64_t seed = 1) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.num_threads = threads;
  c.seed = seed;
  return c;
}

std::vector<float> actions(int worlds, float push, float turn) {
  std::vector<float> a(2 * static_cast<std::size_t>(worlds));
  for (int w = 0; w < worlds; ++w) a[2 * w] = push, a[2 * w + 1] = turn;
  return a;
}

TEST(BatchEnv, ObservationLayoutAndScaling) {
  const ScenarioSpec s = test::scenario("phase1");
  BatchEnv env(s, config(3));
  EXPECT_EQ(env.obs_dim(), 94);
  for (int w = 0; w < 3; ++w) {
    const float* o = env.observations() + w * 94;
    const double d = std::hypot(env.goal_x()[w] - 1.5, env.goal_y()[w] - 1.5);
    EXPECT_NEAR(o[0], d / std::hypot(15.0, 15.0), 1e-5);
    const double bearing = std::atan2(env.goal_y()[w] - 1.5, env.goal_x()[w] - 1.5) - kPi / 4;
    EXPECT_NEAR(o[1], std::remainder(bearing, 2 * kPi) / kPi, 1e-4);
    EXPECT_EQ(o[2], 0.0f);  // at rest
    for (int f = 0; f < 90; ++f) {
      EXPECT_FLOAT_EQ(o[4 + f], env.true_features()[w * 90 + f] / 10.0f);
      EXPECT_LE(o[4 + f], 1.0f);
    }
  }
}

TEST(BatchEnv, PhaseOneStartsFixedWithGoalsClearOfObstacles) {
  const ScenarioSpec s = test::scenario("phase1");
  BatchEnv env(s, config(200, 2));
  for (int w = 0; w < 200; ++w) {
    EXPECT_EQ(env.state().hull_x[w], 1.5f);
    EXPECT_EQ(env.state().hull_y[w], 1.5f);
    for (const ObstacleSpec& o : s.obstacles) {
      EXPECT_GE(std::hypot(env.goal_x()[w] - o.x, env.goal_y()[w] - o.y), o.radius + 1.0 - 1e-5);
    }
    const double d = std::hypot(env.goal_x()[w] - 1.5, env.goal_y()[w] - 1.5);
    EXPECT_GE(d, 4.0 - 1e-5);
    EXPECT_LE(d, 18.0 + 1e-5);
  }
}

TEST(BatchEnv, TruncationAfterMaxStepsKeepsTheFinalObservation) {
  ScenarioSpec s = test::open_water();
  s.episode.max_steps = 7;
  BatchEnv env(s, config(2));
  const auto idle = actions(2, 0, 0);
  for (int t = 1; t <= 6; ++t) {
    env.step(idle.data());
    EXPECT_EQ(env.truncated()[0], 0);
    EXPECT_EQ(env.terminated()[0], 0);
    EXPECT_EQ(env.episode_steps()[0], t);
  }
  std::vector<float> last(env.observations(), env.observations() + env.obs_dim());
  const float goal_before = env.goal_x()[0];
  env.step(idle.data());
  EXPECT_EQ(env.truncated()[0], 1);
  EXPECT_EQ(env.terminated()[0], 0);
  const EpisodeRecord& r = env.episode_records()[0];
  EXPECT_EQ(r.outcome, Outcome::kLost);
  EXPECT_EQ(r.length, 7);
  // the final observation belongs to the ended episode, the observation to the new one
  EXPECT_EQ(env.episode_steps()[0], 0);
  EXPECT_NE(env.goal_x()[0], goal_before);
  const float* final_obs = env.final_observations();
  EXPECT_NEAR(final_obs[0], last[0], 0.01);  // idle: barely moved since the previous step
  EXPECT_NE(std::memcmp(final_obs, env.observations(), sizeof(float) * env.obs_dim()), 0);
  // each term summed: 7 time penalties of -0.1
  EXPECT_NEAR(r.terms[kTimeTerm], -0.7, 1e-5);
  float total = 0;
  for (const float term : r.terms) total += term;
  EXPECT_NEAR(r.episode_return, total, 1e-4);
}

TEST(BatchEnv, ReachingTheGoalTerminatesWithSuccess) {
  ScenarioSpec s = test::open_water();
  s.episode.min_goal_distance = 3.0;
  s.episode.max_goal_distance = 3.5;
  BatchEnv env(s, config(1));
  double previous = std::hypot(env.goal_x()[0] - 1.5, env.goal_y()[0] - 1.5);
  for (int t = 0; t < 120; ++t) {
    // steer at the goal
    const float bearing = env.observations()[1] * static_cast<float>(kPi);
    const std::vector<float> a = {0.6f, std::clamp(3.0f * bearing, -1.0f, 1.0f)};
    env.step(a.data());
    if (env.terminated()[0]) {
      const EpisodeRecord& r = env.episode_records()[0];
      EXPECT_EQ(r.outcome, Outcome::kSuccess);
      EXPECT_FLOAT_EQ(r.terms[kGoalTerm], 100.0f);
      EXPECT_FLOAT_EQ(r.terms[kCollisionTerm], 0.0f);
      EXPECT_EQ(r.collision_obstacle, -1);
      // the path runs from the start to the goal circle (radius 1 m), nearly straight
      EXPECT_GT(r.path_length, previous - 1.0);
      EXPECT_LT(r.path_length, previous + 0.5);
      // the distance term sums to Cr times the total change of distance
      EXPECT_NEAR(r.terms[kDistanceTerm],
                  -0.5 * (env.final_observations()[0] * std::hypot(15.0, 15.0) - previous), 0.02);
      return;
    }
  }
  FAIL() << "never reached the goal";
  (void)previous;
}

TEST(BatchEnv, DrivingIntoABuoyIsACollision) {
  for (const CollisionRule rule : {CollisionRule::kHull, CollisionRule::kHullOrLidar}) {
    ScenarioSpec s = test::open_water();
    s.episode.collision = rule;
    s.episode.start_heading = 0;
    s.episode.min_goal_distance = 10.0;  // the goal is off the path or behind the buoy
    // dead ahead of the fixed start, and a reef out of the way
    s.obstacles = {test::reef(12.0, 12.0, 1.0, 0.5, 0.0), test::buoy(5.0, 1.5, 0.3, 0.6)};
    BatchEnv env(s, config(1));
    const auto ahead = actions(1, 0.8f, 0.0f);
    int step = 0;
    for (; step < 100 && !env.terminated()[0]; ++step) env.step(ahead.data());
    ASSERT_TRUE(env.terminated()[0]);
    EXPECT_EQ(env.episode_records()[0].outcome, Outcome::kCollision);
    EXPECT_FLOAT_EQ(env.episode_records()[0].terms[kCollisionTerm], -100.0f);
    EXPECT_EQ(env.episode_records()[0].collision_obstacle, 1);  // the buoy
    // the lidar rule fires at 0.5 m from the lidar, the hull before its bow touches (0.5 m)
    const float final_min = env.final_observations()[4 + 15] * 10.0f;
    EXPECT_LT(final_min, rule == CollisionRule::kHullOrLidar ? 0.65f : 0.55f);
  }
}

TEST(BatchEnv, NoiseChangesTheObservationNotTheGroundTruth) {
  ScenarioSpec clean = test::scenario("phase2");
  ScenarioSpec noisy = clean;
  noisy.lidar.noise_variance = 0.5;
  BatchEnv a(clean, config(64, 2, 9)), b(noisy, config(64, 2, 9));
  const auto drive = actions(64, 0.7f, 0.1f);
  int differing = 0;
  for (int t = 0; t < 40; ++t) {
    a.step(drive.data());
    b.step(drive.data());
    for (int i = 0; i < 64 * 90; ++i) ASSERT_EQ(a.true_features()[i], b.true_features()[i]);
    for (int w = 0; w < 64; ++w) ASSERT_EQ(a.rewards()[w], b.rewards()[w]);
    for (int i = 0; i < 64 * a.obs_dim(); ++i)
      differing += a.observations()[i] != b.observations()[i];
  }
  EXPECT_GT(differing, 100);
}

TEST(BatchEnv, DrumsDriftDownwind) {
  ScenarioSpec s = test::scenario("phase2");
  s.water.waves = wave_level(0);
  s.water.current_speed = 0;
  s.water.wind_speed = 6.0;
  s.water.wind_direction = kPi / 2;  // toward +y
  s.episode.max_steps = 100000;
  BatchEnv env(s, config(4));
  const int drum = 5;  // first drum (buoys first in the file)
  ASSERT_EQ(s.obstacles[drum].kind, ObstacleKind::kDrum);
  const float x0 = env.obstacle_x()[drum], y0 = env.obstacle_y()[drum];
  const float buoy_y0 = env.obstacle_y()[0];
  const auto idle = actions(4, 0, 0);
  for (int t = 0; t < 100; ++t) env.step(idle.data());  // 10 s
  ASSERT_EQ(env.episode_steps()[0], 100);               // one uninterrupted episode
  // 3.5 % of 6 m/s = 0.21 m/s after the 2 s relaxation: about 1.7 m in 10 s
  EXPECT_NEAR(env.obstacle_y()[drum] - y0, 0.21 * (10 - 2 * (1 - std::exp(-5.0))), 0.05);
  EXPECT_NEAR(env.obstacle_x()[drum], x0, 1e-4);
  EXPECT_EQ(env.obstacle_y()[0], buoy_y0);  // buoys stay
}

TEST(BatchEnv, NaNActionIsContainedToItsWorld) {
  const ScenarioSpec s = test::scenario("phase2");
  BatchEnv clean(s, config(32, 2, 4)), dirty(s, config(32, 2, 4));
  auto good = actions(32, 0.7f, 0.2f);
  auto bad = good;
  bad[2 * 5] = NAN;
  for (int t = 0; t < 30; ++t) {
    clean.step(good.data());
    dirty.step(bad.data());
    // refused and ended as diverged: reward 0, terminated, reset to the start of a new episode
    ASSERT_TRUE(dirty.terminated()[5]);
    ASSERT_EQ(dirty.episode_records()[5].outcome, Outcome::kDiverged);
    ASSERT_EQ(dirty.rewards()[5], 0.0f);
    ASSERT_EQ(dirty.episode_steps()[5], 0);
  }
  for (int w = 0; w < 32; ++w) {
    if (w == 5) continue;
    ASSERT_EQ(clean.world_hash(w), dirty.world_hash(w)) << w;
  }
  EXPECT_EQ(dirty.state().world_invalid_actions[5], 30u);
  EXPECT_EQ(dirty.state().world_episode[5], 31u);  // the first episode and 30 resets
  for (int i = 0; i < 32 * dirty.obs_dim(); ++i) {
    ASSERT_TRUE(std::isfinite(dirty.observations()[i]));
    ASSERT_TRUE(std::isfinite(dirty.final_observations()[i]));
  }
}

TEST(BatchEnv, BitwiseIdenticalForAnyThreadCount) {
  for (const char* name : {"phase2", "test"}) {
    ScenarioSpec s = test::scenario(name);
    s.lidar.noise_variance = 0.05;
    BatchEnv one(s, config(100, 1, 3)), two(s, config(100, 2, 3));
    std::vector<float> a(200);
    for (int t = 0; t < 150; ++t) {
      for (int w = 0; w < 100; ++w) {
        a[2 * w] = 0.5f + 0.5f * std::sin(0.1f * t + w);
        a[2 * w + 1] = std::cos(0.07f * t * (w % 7));
      }
      one.step(a.data());
      two.step(a.data());
      ASSERT_EQ(std::memcmp(one.observations(), two.observations(), 100 * one.obs_dim() * 4), 0)
          << t;
      ASSERT_EQ(std::memcmp(one.rewards(), two.rewards(), 100 * 4), 0) << t;
      ASSERT_EQ(std::memcmp(one.terminated(), two.terminated(), 100), 0) << t;
    }
    EXPECT_EQ(hash_state(one.state()), hash_state(two.state()));
  }
}

TEST(BatchEnv, Box2DBackendGivesTheSameEpisodes) {
  ScenarioSpec s = test::scenario("phase2");
  EnvConfig reference = config(16, 1, 5);
  reference.lidar = LidarBackend::kBox2D;
  BatchEnv fast(s, config(16, 1, 5)), oracle(s, reference);
  const auto drive = actions(16, 0.8f, 0.15f);
  for (int t = 0; t < 60; ++t) {
    fast.step(drive.data());
    oracle.step(drive.data());
    for (int i = 0; i < 16 * 90; ++i) {
      ASSERT_NEAR(fast.true_features()[i], oracle.true_features()[i], 1e-3) << t;
    }
  }
}

}  // namespace
}  // namespace usv

namespace usv {
namespace {

TEST(BatchEnv, SameWorldSameTrajectoryForAnyBatchSize) {
  const ScenarioSpec s = test::scenario("phase2");
  BatchEnv small(s, config(17, 1, 8)), large(s, config(100, 2, 8));
  std::vector<float> a17(34), a100(200);
  for (int t = 0; t < 120; ++t) {
    for (int w = 0; w < 100; ++w) {
      const float push = 0.6f + 0.4f * std::sin(0.05f * t + w), turn = std::sin(0.11f * t * w);
      a100[2 * w] = push, a100[2 * w + 1] = turn;
      if (w < 17) a17[2 * w] = push, a17[2 * w + 1] = turn;
    }
    small.step(a17.data());
    large.step(a100.data());
    ASSERT_EQ(std::memcmp(small.observations(), large.observations(), 17 * 94 * 4), 0) << t;
    ASSERT_EQ(std::memcmp(small.rewards(), large.rewards(), 17 * 4), 0) << t;
  }
  for (int w = 0; w < 17; ++w)
    EXPECT_EQ(hash_world(small.state(), w), hash_world(large.state(), w));
}

TEST(BatchEnv, SingleLineLidarReproducesThePapersOneRingConfiguration) {
  ScenarioSpec s = test::scenario("phase2");
  s.lidar.ring_elevations = {1.0 * kPi / 180};
  BatchEnv env(s, config(8));
  EXPECT_EQ(env.obs_dim(), 4 + 30);
  // the +1 degree ring alone never sees the reef (0.08 m high)
  ScenarioSpec reef_only = test::open_water();
  reef_only.lidar.ring_elevations = {1.0 * kPi / 180};
  reef_only.obstacles = {test::reef(3.5, 1.5, 1.0, 3.0, 0.0)};
  reef_only.episode.start_heading = 0;
  reef_only.episode.clearance = 0.1;
  BatchEnv blind(reef_only, config(1));
  for (int f = 0; f < 30; ++f) EXPECT_EQ(blind.true_features()[f], 10.0f);
  // so a boat driving at it hits it: a hull contact, attributed to the reef
  const auto ahead = actions(1, 0.8f, 0.0f);
  for (int step = 0; step < 60 && !blind.terminated()[0]; ++step) blind.step(ahead.data());
  ASSERT_TRUE(blind.terminated()[0]);
  EXPECT_EQ(blind.episode_records()[0].outcome, Outcome::kCollision);
  EXPECT_EQ(blind.episode_records()[0].collision_obstacle, 0);
}

TEST(BatchEnv, StepTermsAddUpToTheRewardAndTheRecord) {
  const ScenarioSpec s = test::scenario("phase1");
  BatchEnv env(s, config(2));
  for (int t = 0; t < kNumRewardTerms; ++t) EXPECT_EQ(env.step_terms()[t], 0.0f);
  const std::vector<float> a = actions(2, 1.0f, 0.3f);
  float sums[kNumRewardTerms] = {};
  for (int k = 0; k < 400; ++k) {
    env.step(a.data());
    const float* terms = env.step_terms();  // world 0
    float total = 0;
    for (int t = 0; t < kNumRewardTerms; ++t) total += terms[t], sums[t] += terms[t];
    EXPECT_NEAR(total, env.rewards()[0], 1e-4);
    if (env.terminated()[0] || env.truncated()[0]) {
      for (int t = 0; t < kNumRewardTerms; ++t) {
        EXPECT_NEAR(sums[t], env.episode_records()[0].terms[t], 1e-3) << kRewardTermNames[t];
        sums[t] = 0;
      }
    }
  }
}

TEST(BatchEnv, CastBeamsPoolToTheTrueFeatures) {
  const ScenarioSpec s = test::scenario("phase2");
  BatchEnv env(s, config(3));
  const std::vector<float> angles = env.beam_angles();
  ASSERT_EQ(static_cast<int>(angles.size()), env.num_beams());
  EXPECT_NEAR(angles.front(), -kPi / 2 + kPi / 360, 1e-6);
  EXPECT_NEAR(angles.back(), kPi / 2 - kPi / 360, 1e-6);
  const int rings = 3, sectors = 30, beams = env.num_beams(), per = beams / sectors;
  std::vector<float> ranges(static_cast<std::size_t>(rings) * beams);
  const std::vector<float> a = actions(3, 1.0f, 0.2f);
  for (int k = 0; k < 30; ++k) {
    env.step(a.data());
    for (int w = 0; w < 3; ++w) {
      env.cast_beams(w, ranges.data());
      for (int ring = 0; ring < rings; ++ring) {
        for (int sector = 0; sector < sectors; ++sector) {
          const float* first = ranges.data() + ring * beams + sector * per;
          EXPECT_EQ(*std::min_element(first, first + per),
                    env.true_features()[(w * rings + ring) * sectors + sector]);
        }
      }
    }
  }
}

}  // namespace
}  // namespace usv

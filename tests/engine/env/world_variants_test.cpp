// Tests the per-world overrides of EnvConfig (world_key, world_wave_level,
// world_noise_variance): a world with an override behaves bitwise like a world of a scenario
// written with that setting, so a sweep's cells are faithful, and bad overrides are refused.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace usv {
namespace {

EnvConfig config(int worlds) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.seed = 11;
  return c;
}

// Steps both envs with the same wavy actions per world key and asserts that world `a` of
// `left` and world `b` of `right` see the same observations, rewards and states, bitwise.
void expect_same_world(BatchEnv& left, int a, BatchEnv& right, int b, const std::string& what) {
  const int d = left.obs_dim();
  std::vector<float> la(2 * left.num_worlds()), ra(2 * right.num_worlds());
  for (int t = 0; t < 220; ++t) {
    const float push = 0.6f + 0.4f * std::sin(0.05f * t), turn = std::sin(0.11f * t);
    la[2 * a] = ra[2 * b] = push;
    la[2 * a + 1] = ra[2 * b + 1] = turn;
    left.step(la.data());
    right.step(ra.data());
    ASSERT_EQ(
        std::memcmp(left.observations() + a * d, right.observations() + b * d, sizeof(float) * d),
        0)
        << what << ", step " << t;
    ASSERT_EQ(left.rewards()[a], right.rewards()[b]) << what << ", step " << t;
  }
  EXPECT_EQ(hash_world(left.state(), a), hash_world(right.state(), b)) << what;
}

TEST(WorldVariants, WorldsSharingAKeyDrawTheSameEpisodes) {
  const ScenarioSpec s = test::scenario("test");
  EnvConfig c = config(3);
  c.world_key = {7, 2, 7};
  for (const int w : {0, 2}) {
    BatchEnv keyed(s, c), reference(s, config(8));  // world 7 of a plain batch has key 7
    expect_same_world(keyed, w, reference, 7, "key 7 as world " + std::to_string(w));
  }
  // and a different key is a different episode
  BatchEnv fresh(s, c);
  const int d = fresh.obs_dim();
  EXPECT_NE(std::memcmp(fresh.observations(), fresh.observations() + d, sizeof(float) * d), 0);
}

TEST(WorldVariants, AWaveLevelOverrideIsTheScenarioWrittenWithThatLevel) {
  const ScenarioSpec base = test::scenario("phase2");
  EnvConfig mixed = config(5);
  mixed.world_wave_level = {3, 1, -1, 2, 0};
  mixed.world_key = {0, 0, 0, 0, 0};
  for (const int w : {0, 1, 3, 4}) {
    BatchEnv sweep(base, mixed);
    const int level = mixed.world_wave_level[w];
    ScenarioSpec written = base;
    written.water.waves = wave_level(level);
    written.water.waves.direction = base.water.waves.direction;
    BatchEnv single(written, config(1));
    expect_same_world(sweep, w, single, 0, "level " + std::to_string(level));
  }
  BatchEnv sweep(base, mixed), own(base, config(1));
  expect_same_world(sweep, 2, own, 0, "the scenario's own sea (-1)");
}

TEST(WorldVariants, ALevelChangesTheSea) {
  const ScenarioSpec base = test::scenario("phase2");
  EnvConfig c = config(2);
  c.world_wave_level = {1, 3};
  c.world_key = {0, 0};
  BatchEnv env(base, c);
  // same key, same phases, but Level III has larger amplitudes than Level I
  double force_1 = 0, force_3 = 0;
  for (int i = 0; i < kMaxWaveComponents; ++i) {
    force_1 += std::abs(env.state().wave_force[i]);
    force_3 += std::abs(env.state().wave_force[kMaxWaveComponents + i]);
  }
  EXPECT_GT(force_3, 2 * force_1);
}

TEST(WorldVariants, ANoiseOverrideIsTheScenarioWrittenWithThatNoise) {
  const ScenarioSpec base = test::scenario("test");
  EnvConfig c = config(3);
  c.world_noise_variance = {0.5, 0.0, 1.0};
  c.world_key = {0, 0, 0};
  for (const int w : {0, 1, 2}) {
    BatchEnv sweep(base, c);
    ScenarioSpec written = base;
    written.lidar.noise_variance = c.world_noise_variance[w];
    BatchEnv single(written, config(1));
    expect_same_world(sweep, w, single, 0, "noise " + std::to_string(written.lidar.noise_variance));
  }
}

TEST(WorldVariants, BadOverridesAreRefusedNamingTheField) {
  const ScenarioSpec s = test::scenario("phase1");
  const auto refused = [&](EnvConfig c, const std::string& field) {
    try {
      BatchEnv env(s, c);
      ADD_FAILURE() << "accepted a bad " << field;
    } catch (const InputError& error) {
      EXPECT_NE(std::string(error.what()).find(field), std::string::npos) << error.what();
    }
  };
  EnvConfig c = config(2);
  c.world_key = {1};
  refused(c, "world_key");
  c = config(2);
  c.world_wave_level = {0, 4};
  refused(c, "world_wave_level");
  c = config(2);
  c.world_noise_variance = {0.1, -0.5};
  refused(c, "world_noise_variance");
  c = config(2);
  c.world_noise_variance = {0.1, std::nan("")};
  refused(c, "world_noise_variance");
}

}  // namespace
}  // namespace usv

// Determinism of the whole env state (vessel State and every per-world env field, BatchEnv::
// state_hash): bitwise the same for any thread count, and each world the same for any batch size
// (docs/style.md#tests). Compared within the run, so the suite holds on any ISA.
#include "support/scenes.hpp"

#include "usv/env.hpp"
#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <vector>

namespace usv {
namespace {

EnvConfig config(int worlds, int threads) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.num_threads = threads;
  c.seed = 21;
  return c;
}

// Actions keyed by (world, step) only, so a world sees the same ones in any batch; a few NaNs
// exercise the refusal path.
void drive(BatchEnv& env, int steps) {
  const int n = env.num_worlds();
  std::vector<float> a(2 * static_cast<std::size_t>(n));
  for (int t = 0; t < steps; ++t) {
    for (int w = 0; w < n; ++w) {
      Rng rng(21, static_cast<std::uint32_t>(w), 1, static_cast<std::uint32_t>(t),
              RngStream::kPolicy);
      a[2 * w] = static_cast<float>(rng.uniform(0.3, 1.0));
      a[2 * w + 1] = static_cast<float>(rng.uniform(-1, 1));
      if ((w * 31 + t) % 97 == 0) a[2 * w + 1] = std::numeric_limits<float>::quiet_NaN();
    }
    env.step(a.data());
  }
}

class EnvDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(EnvDeterminism, WholeEnvStateIsIndependentOfThreads) {
  ScenarioSpec s = test::scenario(GetParam());
  s.lidar.noise_variance = 0.05;
  BatchEnv one(s, config(40, 1)), two(s, config(40, 2));
  const std::uint64_t initial = one.state_hash();
  EXPECT_EQ(initial, two.state_hash());
  drive(one, 150);
  drive(two, 150);
  EXPECT_EQ(one.state_hash(), two.state_hash());
  EXPECT_NE(one.state_hash(), initial);  // the hash sees the step
  int ended = 0;                         // episodes ended along the way, so resets are covered
  for (int w = 0; w < 40; ++w) ended += one.episode_records()[w].outcome != Outcome::kNone;
  EXPECT_GT(ended, 0);
}

TEST_P(EnvDeterminism, EachWorldIsIndependentOfBatchSize) {
  const ScenarioSpec s = test::scenario(GetParam());
  BatchEnv small(s, config(17, 1)), large(s, config(50, 2));
  drive(small, 120);
  drive(large, 120);
  std::set<std::uint64_t> distinct;
  for (int w = 0; w < 17; ++w) {
    EXPECT_EQ(small.world_hash(w), large.world_hash(w)) << "world " << w;
    distinct.insert(small.world_hash(w));
  }
  EXPECT_EQ(distinct.size(), 17u);  // worlds differ: the hash is not blind to the world
}

TEST(EnvDeterminism, HashCoversTheEnvFieldsBeyondTheVesselState) {
  // Lidar noise changes what the policy observes and nothing the vessel does: after the same
  // actions the vessel states agree, and the env hash must still tell the two apart.
  const ScenarioSpec s = test::scenario("phase1");
  EnvConfig noisy = config(4, 1);
  noisy.world_noise_variance.assign(4, 0.5);
  BatchEnv x(s, config(4, 1)), y(s, noisy);
  drive(x, 5);
  drive(y, 5);
  ASSERT_EQ(hash_state(x.state()), hash_state(y.state()));
  EXPECT_NE(x.state_hash(), y.state_hash());
  EXPECT_NE(x.world_hash(0), y.world_hash(0));
}

INSTANTIATE_TEST_SUITE_P(Scenarios, EnvDeterminism,
                         ::testing::Values("phase2", "test", "open-sea", "traffic/random",
                                           "traffic/head-on", "traffic/overtaken"));

}  // namespace
}  // namespace usv

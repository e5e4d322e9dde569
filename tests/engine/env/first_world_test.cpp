// Tests EnvConfig::first_world: a chunk of worlds draws exactly the episodes of the same worlds
// in one large batch (resets, waves and lidar noise are keyed by the global world index).
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

namespace usv {
namespace {

EnvConfig config(int worlds, std::uint32_t first_world) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.seed = 5;
  c.first_world = first_world;
  return c;
}

TEST(BatchEnvFirstWorld, AChunkReproducesTheSameWorldsOfTheWholeBatch) {
  for (const char* name : {"phase2", "test"}) {
    ScenarioSpec s = test::scenario(name);
    s.lidar.noise_variance = 0.05;
    const int total = 100, first = 60, chunk = 40;
    BatchEnv whole(s, config(total, 0)), part(s, config(chunk, first));
    whole.reset();
    part.reset();
    const int d = whole.obs_dim();
    std::vector<float> a(2 * total);
    for (int t = 0; t < 250; ++t) {
      for (int w = 0; w < total; ++w) {
        a[2 * w] = 0.5f + 0.5f * std::sin(0.1f * t + w);
        a[2 * w + 1] = std::cos(0.07f * t * (w % 7));
      }
      whole.step(a.data());
      part.step(a.data() + 2 * first);
      ASSERT_EQ(std::memcmp(whole.observations() + first * d, part.observations(),
                            sizeof(float) * chunk * d),
                0)
          << name << " step " << t;
      ASSERT_EQ(std::memcmp(whole.rewards() + first, part.rewards(), sizeof(float) * chunk), 0);
      ASSERT_EQ(std::memcmp(whole.truncated() + first, part.truncated(), chunk), 0);
    }
    for (int w = 0; w < chunk; ++w) {
      EXPECT_EQ(hash_world(whole.state(), first + w), hash_world(part.state(), w)) << w;
    }
    // and the offset matters: world 0 of the chunk is not world 0 of the batch
    BatchEnv zero(s, config(1, 0)), shifted(s, config(1, first));
    zero.reset();
    shifted.reset();
    EXPECT_NE(std::memcmp(zero.observations(), shifted.observations(), sizeof(float) * d), 0);
  }
}

}  // namespace
}  // namespace usv

// Determinism suite: a world's trajectory is bitwise the same for any thread count and any batch
// size (docs/style.md#tests). Hashes are compared within the run, not against committed goldens,
// so the suite holds on any ISA.
#include "support/scenes.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

namespace usv {
namespace {

// Runs `worlds` worlds for `steps` with actions keyed by (world, step) only; returns per-world
// hashes of the first `compare` worlds.
std::vector<std::uint64_t> run(const Model& m, int worlds, int threads, int compare, int steps) {
  State s = make_state(worlds, 77);
  for (int w = 0; w < worlds; ++w) {
    WorldStart start;
    start.psi = static_cast<Real>(0.1 * w);
    start.u = 0.5f;
    reset_world(m, s, w, start);
  }
  std::vector<Real> actions(2 * static_cast<std::size_t>(worlds));
  for (int step = 0; step < steps; ++step) {
    for (int w = 0; w < worlds; ++w) {
      Rng rng(77, static_cast<std::uint32_t>(w), 1, static_cast<std::uint32_t>(step),
              RngStream::kPolicy);
      actions[2 * w] = static_cast<Real>(rng.uniform());
      actions[2 * w + 1] = static_cast<Real>(rng.uniform(-1, 1));
    }
    step_dynamics(m, s, actions.data(), threads);
  }
  std::vector<std::uint64_t> hashes;
  for (int w = 0; w < compare; ++w) hashes.push_back(hash_world(s, w));
  return hashes;
}

class Determinism : public ::testing::TestWithParam<int> {};

TEST_P(Determinism, SameForAnyThreadCountAndBatchSize) {
  const Model m = test::usv100_model(GetParam());
  const auto reference = run(m, 1, 1, 1, 100);
  for (const int worlds : {1, 15, 16, 17, 100, 1000}) {
    for (const int threads : {1, 2}) {
      const auto hashes = run(m, worlds, threads, std::min(worlds, 17), 100);
      EXPECT_EQ(hashes[0], reference[0]) << worlds << " worlds, " << threads << " threads";
      if (worlds >= 17) {
        const auto wide = run(m, 17, 1, 17, 100);
        for (int w = 0; w < 17; ++w) EXPECT_EQ(hashes[w], wide[w]) << "world " << w;
      }
    }
  }
}

TEST_P(Determinism, WholeStateHashIsIndependentOfThreads) {
  const Model m = test::usv100_model(GetParam());
  State a = test::started_state(m, 333, 5), b = test::started_state(m, 333, 5);
  const auto actions = test::uniform_actions(333, 0.8f, -0.3f);
  for (int i = 0; i < 50; ++i) {
    step_dynamics(m, a, actions.data(), 1);
    step_dynamics(m, b, actions.data(), 2);
  }
  EXPECT_EQ(hash_state(a), hash_state(b));
}

INSTANTIATE_TEST_SUITE_P(WaveLevels, Determinism, ::testing::Values(0, 2, 3));

}  // namespace
}  // namespace usv

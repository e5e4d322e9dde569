// Tests rl/src/trainer.cpp: a short seeded PPO run learns phase 1 (a reward-curve regression test
// with margins), and training is bitwise reproducible for a seed.
#include "usvrl/trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

namespace usv::rl {
namespace {

ScenarioSpec phase1() { return load_scenario_file(resolve_scenario_path("phase1")); }

TEST(Trainer, ModernPpoLearnsPhaseOneWithinTwoHundredThousandSteps) {
  TrainSpec spec;
  spec.ppo = modern_profile();
  spec.worlds = 30;
  spec.rollout_steps = 100;
  spec.total_steps = 200000;
  spec.seed = 1;
  Trainer trainer(phase1(), spec);
  std::vector<UpdateMetrics> curve;
  trainer.run([&](const UpdateMetrics& m) { curve.push_back(m); });
  ASSERT_EQ(curve.size(), 67u);
  const auto mean_of = [&](std::size_t first, std::size_t last, auto field) {
    double sum = 0;
    for (std::size_t i = first; i < last; ++i) sum += field(curve[i]);
    return sum / (last - first);
  };
  const auto success = [](const UpdateMetrics& m) { return m.success_rate; };
  const auto episode_return = [](const UpdateMetrics& m) { return m.mean_return; };
  const auto collision = [](const UpdateMetrics& m) { return m.collision_rate; };
  // Thresholds hold for seeds 1, 2 and 3 (another CPU's rounding is like another seed): the
  // return rose by 145, 119 and 146, success from 0.18 / 0.05 / 0.12 to 0.75 / 0.26 / 0.66,
  // collisions fell from ~0.4 to below 0.07.
  EXPECT_LT(mean_of(0, 10, success), 0.35);
  EXPECT_GT(mean_of(57, 67, success), mean_of(0, 10, success) + 0.1);
  EXPECT_GT(mean_of(57, 67, episode_return), mean_of(0, 10, episode_return) + 60.0);
  EXPECT_LT(mean_of(57, 67, collision), 0.5 * mean_of(0, 10, collision));
}

TEST(Trainer, BitwiseReproducibleForASeed) {
  const auto run = [](std::uint64_t seed) {
    TrainSpec spec;
    spec.ppo = modern_profile();
    spec.worlds = 8;
    spec.rollout_steps = 64;
    spec.total_steps = 2 * 8 * 64;
    spec.seed = seed;
    Trainer trainer(phase1(), spec);
    trainer.run([](const UpdateMetrics&) {});
    return trainer.model().actor.parameters();
  };
  const Vector a = run(3), b = run(3), c = run(4);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.size()), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), sizeof(float) * a.size()), 0);
}

TEST(Trainer, MetricsRowsMatchTheHeader) {
  UpdateMetrics m;
  m.env_steps = 3000;
  const std::string header = metrics_header(), row = metrics_row(m);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  EXPECT_EQ(header.rfind("env_steps,wall_s,", 0), 0u);
}

}  // namespace
}  // namespace usv::rl

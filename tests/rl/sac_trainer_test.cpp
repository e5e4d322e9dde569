// Tests rl/src/sac/sac_trainer.cpp: a run is bitwise the same for 1 and 2 threads, a truncation
// stores the final observation and is not terminal, and a short seeded run learns to reach goals
// in open water.
#include "usvrl/sac/sac_trainer.hpp"

#include "support/scenes.hpp"
#include "usvrl/eval/evaluate.hpp"

#include "usv/fnv.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

namespace usv::rl {
namespace {

ScenarioSpec phase1() { return load_scenario_file(resolve_scenario_path("phase1")); }

std::uint64_t hash_floats(std::uint64_t h, const float* data, Eigen::Index n) {
  fnv1a_add(h, data, static_cast<std::size_t>(n) * sizeof(float));
  return h;
}

// FNV-1a over every learned parameter: the networks, the targets and log alpha.
std::uint64_t hash_model(const SacModel& m) {
  std::uint64_t h = kFnvOffset;
  for (const Mlp<float>* net : {&m.actor, &m.q1, &m.q2, &m.q1_target, &m.q2_target}) {
    h = hash_floats(h, net->parameters().data(), net->parameters().size());
  }
  h = hash_floats(h, m.actor_optimiser.second_moment().data(), m.actor.parameters().size());
  return hash_floats(h, m.log_alpha.data(), 1);
}

TEST(SacTrainer, BitwiseTheSameForOneAndTwoThreads) {
  // the default networks and batch (Eigen's GEMM blocking is what could depend on threads)
  const auto run = [](int threads, std::uint64_t seed) {
    SacTrainSpec spec;
    spec.learner_threads = threads;
    spec.worlds = 8;
    spec.total_steps = 800;
    spec.sac.learning_starts = 400;
    spec.threads = threads;
    spec.seed = seed;
    SacTrainer trainer(phase1(), spec);
    trainer.run([](const SacMetrics&) {});
    EXPECT_EQ(trainer.gradient_steps(), spec.sac.updates_per_step * 51);  // from step 400 on
    return hash_model(trainer.model());
  };
  const std::uint64_t one = run(1, 3);
  EXPECT_EQ(one, run(2, 3));
  EXPECT_NE(one, run(1, 4));
}

TEST(SacTrainer, TruncationStoresTheFinalObservationAndIsNotTerminal) {
  ScenarioSpec s = phase1();
  s.episode.max_steps = 5;  // random actions cannot reach a goal >= 4 m away in 5 steps
  SacTrainSpec spec;
  spec.worlds = 4;
  spec.total_steps = 4 * 20;
  spec.sac.learning_starts = 1000000;  // uniform actions throughout, no update
  SacTrainer trainer(s, spec);
  trainer.run([](const SacMetrics&) {});
  const ReplayBuffer& b = trainer.buffer();
  ASSERT_EQ(b.size, 80);
  EXPECT_EQ(b.terminal.head(80).sum(), 0.0f);
  for (int t = 0; t + 1 < 20; ++t) {
    for (int w = 0; w < 4; ++w) {
      const int i = t * 4 + w, following = (t + 1) * 4 + w;
      const bool same = b.next_observations.col(i) == b.observations.col(following);
      // the 5th step of every episode is truncated: its next observation is the final one, and
      // the world's next stored observation is the fresh episode's first
      EXPECT_EQ(same, t % 5 != 4) << "t " << t << " w " << w;
    }
  }
  EXPECT_EQ(trainer.gradient_steps(), 0);
}

// A CI-sized learning check: goal reaching in open water (calm, no obstacles) from a random
// start and heading, goals 3-6 m away. 60,000 env steps of SAC with 64-64 networks, then the
// deterministic policy (the squashed mean) against the untrained one on 100 fixed episodes.
// Measured at 60,000 steps (docs/learner.md#sac), untrained 9-10 success / 90-91 lost, return
// -34 to -36 on every seed; trained, seed 1: 100 success, return 107.4 (twice); seeds 2-5: 95,
// 97, 100, 100 success, return 101.2-107.8. 14-15 s on the shared 2-core machine. A flipped sign
// of the actor's Q term, a frozen target critic or a reversed temperature step each fail it.
TEST(SacTrainer, LearnsToReachGoalsInOpenWater) {
  ScenarioSpec s = test::open_water();
  s.name = "open_water";
  s.episode.start = StartRule::kRandom;
  s.episode.min_goal_distance = 3;
  s.episode.max_goal_distance = 6;
  s.episode.max_steps = 100;
  SacTrainSpec spec;
  spec.sac.hidden = {64, 64};
  spec.sac.batch_size = 128;
  spec.sac.learning_starts = 2000;
  spec.sac.updates_per_step = 8;
  spec.worlds = 16;
  spec.total_steps = 60000;
  spec.seed = 1;
  SacTrainer trainer(s, spec);
  const Policy untrained = sac_policy_from_model(trainer.model(), spec.sac, s.name);
  trainer.run([](const SacMetrics&) {});
  const Policy trained = sac_policy_from_model(trainer.model(), spec.sac, s.name);
  EvalSpec eval;
  eval.episodes = 100;
  eval.seed = 1000;
  eval.threads = 2;
  const EvalResult before = evaluate_policy(s, untrained, eval);
  const EvalResult after = evaluate_policy(s, trained, eval);
  std::printf("untrained: %d success %d collision %d lost, return %.1f; trained: %d %d %d, %.1f\n",
              before.success, before.collision, before.lost, before.mean_return, after.success,
              after.collision, after.lost, after.mean_return);
  EXPECT_LE(before.success, 20);  // the task is not solved by chance
  EXPECT_GE(after.success, 75);
  EXPECT_GT(after.mean_return, before.mean_return + 80.0);
}

}  // namespace
}  // namespace usv::rl

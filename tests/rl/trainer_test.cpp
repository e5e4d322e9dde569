// Tests rl/src/ppo/trainer.cpp: a short seeded PPO run learns phase 1 (a reward-curve regression
// test with margins), and training is bitwise reproducible for a seed.
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>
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
  // Thresholds hold for seeds 1, 2 and 3 (another CPU's rounding is like another seed) on the
  // cross-validated vessel: the return rose by 45, 50 and 115, success from 0.19 / 0.16 / 0.15
  // to 0.28 / 0.22 / 0.59, collisions fell from 0.26-0.36 to below 0.05. This boat learns to
  // avoid first and to arrive later than the in-sample fit did (docs/results.md).
  EXPECT_LT(mean_of(0, 10, success), 0.35);
  EXPECT_GT(mean_of(57, 67, success), mean_of(0, 10, success) + 0.02);
  EXPECT_GT(mean_of(57, 67, episode_return), mean_of(0, 10, episode_return) + 30.0);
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
  // appended last, so readers of the older columns by position or name keep working
  const std::string last = ",demo_loss,demo_weight,diverged_rate";
  EXPECT_EQ(header.substr(header.size() - last.size()), last);
}

TEST(Trainer, DivergedEpisodesHaveTheirOwnRate) {
  UpdateMetrics m;
  EpisodeRecord e;
  for (const Outcome o :
       {Outcome::kDiverged, Outcome::kLost, Outcome::kDiverged, Outcome::kSuccess}) {
    e.outcome = o;
    m.add_episode(e);
  }
  m.average_episodes();
  EXPECT_EQ(m.diverged_rate, 0.5);
  EXPECT_EQ(m.lost_rate, 0.25);  // lost no longer counts them
  const std::string row = metrics_row(m);
  EXPECT_EQ(row.substr(row.rfind(',') + 1), "0.5");
}

}  // namespace
}  // namespace usv::rl

namespace usv::rl {
namespace {

TEST(Trainer, ZeroDemoFractionIsBitwisePlainPpo) {
  const ScenarioSpec s = phase1();
  const DemoSet demos = generate_expert_demos(s, 8, 3);
  const auto run = [&](const DemoSet* set, double rho) {
    TrainSpec spec;
    spec.ppo = modern_profile();
    spec.worlds = 8;
    spec.rollout_steps = 64;
    spec.total_steps = 2 * 8 * 64;
    spec.demos = set;
    spec.demo_fraction = rho;
    Trainer trainer(s, spec);
    trainer.run([](const UpdateMetrics&) {});
    return trainer.model().actor.parameters();
  };
  const Vector plain = run(nullptr, 0.0), zero = run(&demos, 0.0), mixed = run(&demos, 0.25);
  EXPECT_EQ(std::memcmp(plain.data(), zero.data(), sizeof(float) * plain.size()), 0);
  EXPECT_NE(std::memcmp(plain.data(), mixed.data(), sizeof(float) * plain.size()), 0);
}

// Mean success rate over the last `last` updates of a phase-1 run of the modern profile, 30
// worlds x 100 steps per update, seed 1, with a share `rho` of `demos` mixed in by `mode`.
double final_success(const DemoSet& demos, double rho, DemoMode mode, long long steps, int last,
                     std::vector<UpdateMetrics>* curve_out = nullptr) {
  TrainSpec spec;
  spec.ppo = modern_profile();
  spec.worlds = 30;
  spec.rollout_steps = 100;
  spec.total_steps = steps;
  spec.seed = 1;
  spec.demos = &demos;
  spec.demo_fraction = rho;
  spec.demo_mode = mode;
  Trainer trainer(phase1(), spec);
  std::vector<UpdateMetrics> curve;
  trainer.run([&](const UpdateMetrics& m) { curve.push_back(m); });
  double sum = 0;
  for (std::size_t i = curve.size() - last; i < curve.size(); ++i) sum += curve[i].success_rate;
  if (curve_out != nullptr) *curve_out = curve;
  return sum / last;
}

// The paper's claim (Fig. 12), in the paper's mode: demonstrations speed learning up. Observed at
// 90,000 steps, last eight updates, seed 1: success 0.50 with 25 % demonstrations (200 expert
// episodes) against 0.27 without; over seeds 1-3 of the curriculum runs (docs/results.md) the
// demo runs lay between 0.45 and 0.55 and the plain ones between 0.10 and 0.27 there.
TEST(Trainer, DemonstrationsBeatPlainPpoAtTheSameBudgetAndSeed) {
  const DemoSet demos = generate_expert_demos(phase1(), 200, 1);
  const double plain = final_success(demos, 0.0, DemoMode::kPaper, 90000, 8);
  const double enhanced = final_success(demos, 0.25, DemoMode::kPaper, 90000, 8);
  EXPECT_GT(enhanced, plain + 0.12) << "ppo " << plain << ", ppo-demo " << enhanced;
  EXPECT_GT(enhanced, 0.35);
}

// The bc mode (DAPG) clones the expert within a few updates: measured at 30,000 steps, last four
// updates, seed 1: success 0.91 with 50 expert episodes (lambda_0 = 3, lambda_1 = 0.97) against
// 0.16 without.
TEST(Trainer, BehaviourCloningModeBeatsPlainPpoEarly) {
  const DemoSet demos = generate_expert_demos(phase1(), 50, 1);
  std::vector<UpdateMetrics> curve;
  const double plain = final_success(demos, 0.0, DemoMode::kBc, 30000, 4);
  const double cloned = final_success(demos, 0.25, DemoMode::kBc, 30000, 4, &curve);
  const TrainSpec defaults;
  EXPECT_EQ(curve.back().demo_weight, defaults.bc_weight * std::pow(defaults.bc_decay, 9));
  EXPECT_GT(cloned, plain + 0.3) << "ppo " << plain << ", ppo-demo bc " << cloned;
  EXPECT_GT(cloned, 0.6);
}

// Expert labels (DAgger): with no demonstration at all, the expert's answers in the states the
// policy visits teach it as the demonstrations do (BehaviourCloningModeBeatsPlainPpoEarly).
// Measured at 30,000 steps, last four updates, seed 1: success 1.00 with 10 of the 30 worlds
// labelled against 0.13 without.
TEST(Trainer, ExpertLabelsTeachWithoutDemonstrations) {
  const auto run = [](int label_worlds, int threads) {
    TrainSpec spec;
    spec.ppo = modern_profile();
    spec.worlds = 30;
    spec.rollout_steps = 100;
    spec.total_steps = 30000;
    spec.seed = 1;
    spec.threads = threads;
    spec.demo_mode = DemoMode::kBc;
    spec.demo_fraction = 0.25;
    spec.label_worlds = label_worlds;
    spec.label_capacity = 20000;
    Trainer trainer(phase1(), spec);
    std::vector<UpdateMetrics> curve;
    trainer.run([&](const UpdateMetrics& m) { curve.push_back(m); });
    double sum = 0;
    for (std::size_t i = curve.size() - 4; i < curve.size(); ++i) sum += curve[i].success_rate;
    return std::make_pair(sum / 4, trainer.model().actor.parameters());
  };
  const auto [plain, plain_actor] = run(0, 2);
  const auto [labelled, labelled_actor] = run(10, 2);
  EXPECT_GT(labelled, plain + 0.4) << "ppo " << plain << ", expert labels " << labelled;
  EXPECT_GT(labelled, 0.7);
  // the labels are the same for any thread count
  const Vector one_thread = run(10, 1).second;
  EXPECT_EQ(
      std::memcmp(one_thread.data(), labelled_actor.data(), sizeof(float) * one_thread.size()), 0);
}

// Labels are refused where they could not act (paper mode, an empty ring), and with rho = 0 there
// is no bc term: the run is bitwise plain PPO, the expert never asked.
TEST(Trainer, ExpertLabelsNeedTheBcTerm) {
  const ScenarioSpec s = phase1();
  TrainSpec spec;
  spec.ppo = modern_profile();
  spec.worlds = 8;
  spec.rollout_steps = 64;
  spec.total_steps = 2 * 8 * 64;
  const Vector plain = [&] {
    Trainer t(s, spec);
    t.run([](const UpdateMetrics&) {});
    return t.model().actor.parameters();
  }();
  spec.label_worlds = 4;
  spec.label_capacity = 1000;
  spec.demo_mode = DemoMode::kPaper;
  spec.demo_fraction = 0.25;
  EXPECT_THROW(Trainer(s, spec), InputError);
  spec.demo_mode = DemoMode::kBc;
  spec.label_capacity = 0;
  EXPECT_THROW(Trainer(s, spec), InputError);
  spec.label_capacity = 1000;
  spec.demo_fraction = 0.0;
  Trainer off(s, spec);
  off.run([](const UpdateMetrics& m) { EXPECT_EQ(m.times.label_seconds, 0.0); });
  EXPECT_EQ(std::memcmp(plain.data(), off.model().actor.parameters().data(),
                        sizeof(float) * plain.size()),
            0);
}

}  // namespace
}  // namespace usv::rl

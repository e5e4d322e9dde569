// Tests training at the engine's scale (usvrl/ppo/trainer.hpp, profile_file.hpp): thousands of
// worlds train bitwise alike for any thread count, and a profile's minibatch size is the count
// it implies.
#include "usvrl/demos/demos.hpp"
#include "usvrl/ppo/profile_file.hpp"
#include "usvrl/ppo/trainer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

namespace usv::rl {
namespace {

// One update of 8,192 open-sea worlds: every world draws its own layout and water.
TrainSpec at_scale(int threads) {
  TrainSpec spec;
  spec.ppo = load_profile_file(resolve_profile_path("open-sea")).ppo;
  spec.ppo.epochs = 1;
  spec.ppo.critic_hidden = {64, 64};
  spec.worlds = 8192;
  spec.rollout_steps = 2;
  spec.total_steps = 8192 * 2;
  spec.seed = 5;
  spec.threads = threads;
  return spec;
}

Vector trained_actor(const TrainSpec& spec) {
  Trainer trainer(load_scenario_file(resolve_scenario_path("open-sea")), spec);
  trainer.run([](const UpdateMetrics&) {});
  EXPECT_EQ(trainer.steps(), spec.total_steps);
  return trainer.model().actor.parameters();
}

bool same_bits(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

TEST(TrainingAtScale, EightThousandWorldsTrainBitwiseAlikeOnOneAndTwoThreads) {
  const Vector one = trained_actor(at_scale(1)), two = trained_actor(at_scale(2));
  EXPECT_TRUE(same_bits(one, two));
  TrainSpec untrained = at_scale(2);
  untrained.total_steps = 0;
  EXPECT_FALSE(same_bits(two, trained_actor(untrained)));  // the update moved the actor
}

TEST(TrainingAtScale, AMinibatchSizeIsTheMinibatchCountItImplies) {
  TrainSpec by_size = at_scale(2);
  by_size.worlds = 512;
  by_size.total_steps = 512 * 2;
  by_size.ppo.minibatch_size = 256;  // 1,024 samples: 4 minibatches
  TrainSpec by_count = by_size;
  by_count.ppo.minibatch_size = 0;
  by_count.ppo.minibatches = 4;
  TrainSpec other = by_count;
  other.ppo.minibatches = 2;
  const Vector sized = trained_actor(by_size);
  EXPECT_TRUE(same_bits(sized, trained_actor(by_count)));
  EXPECT_FALSE(same_bits(sized, trained_actor(other)));
}

TEST(TrainingAtScale, TheCriticTakesTheProfilesHiddenLayers) {
  PpoSpec spec = modern_profile();
  spec.critic_hidden = {128, 64, 32};
  const ActorCritic model(94, 2, spec, 0.5, 1);
  EXPECT_EQ(model.critic.spec().sizes, (std::vector<int>{94, 128, 64, 32, 1}));
  EXPECT_EQ(model.actor.spec().sizes, (std::vector<int>{94, 512, 256, 2}));  // the paper's actor
}

// The open-sea learning regression test: the open-sea profile at 1,024 worlds (16,384 samples
// per update) on generated water, from scratch, with the expert's demonstrations in bc mode and
// its labels of 512 of the worlds.
// Each world draws its own layout and water at every episode, so the success rate of the worlds'
// episodes is already a measure over many layouts. Returns the success of the last three of
// twelve updates.
double open_sea_success(std::uint64_t seed, std::vector<UpdateMetrics>& curve) {
  const ScenarioSpec open_sea = load_scenario_file(resolve_scenario_path("open-sea"));
  const LearnerProfile profile = load_profile_file(resolve_profile_path("open-sea"));
  const DemoSet demos = generate_expert_demos(open_sea, 100, seed);
  TrainSpec spec = train_spec_of(profile);
  spec.worlds = 1024;
  spec.total_steps = 12LL * 1024 * profile.rollout_steps;
  spec.seed = seed;
  spec.demos = &demos;
  Trainer trainer(open_sea, spec);
  trainer.run([&](const UpdateMetrics& m) { curve.push_back(m); });
  double success = 0;
  for (std::size_t i = curve.size() - 3; i < curve.size(); ++i) success += curve[i].success_rate;
  return success / 3;
}

TEST(TrainingAtScale, OpenSeaProfileLearnsGeneratedWaterFromDemonstrations) {
  std::vector<UpdateMetrics> curve;
  const double success = open_sea_success(1, curve);
  ASSERT_EQ(curve.size(), 12u);
  // measured (seeds 1, 2, 3) with the profile's expert labels: success of the last three updates
  // 0.96, 0.97, 0.98 from 0 at the second update; collisions from 1.0 at the second update to
  // 0.03, 0.02, 0.03 (without labels: 0.71, 0.80, 0.82 and 0.15, 0.17, 0.19)
  EXPECT_GT(success, 0.85);
  EXPECT_GT(success, curve[1].success_rate + 0.5);
  EXPECT_LT(curve.back().collision_rate, 0.1);
  EXPECT_LT(curve.back().collision_rate, 0.5 * curve[1].collision_rate + 0.05);
}

}  // namespace
}  // namespace usv::rl

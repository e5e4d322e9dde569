// Tests rl/src/evaluate.cpp: outcome counts of a policy, their independence of threads and
// chunking, trivially bad policies, and the obs_dim check.
#include "usvrl/evaluate.hpp"

#include "usvrl/ppo.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace usv::rl {
namespace {

ScenarioSpec phase1() { return load_scenario_file(resolve_scenario_path("phase1")); }

// A random actor whose actions vary with the observation, so episodes end in every way.
Policy random_policy(int obs_dim, std::uint64_t seed) {
  ActorCritic model(obs_dim, 2, modern_profile(), 0.3, seed);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::normal_distribution<float> normal(0.0f, 0.2f);
  for (Eigen::Index i = 0; i < model.actor.parameters().size(); ++i) {
    model.actor.parameters()[i] = normal(rng);
  }
  return policy_from_model(model, "phase1");
}

void expect_same(const EvalResult& a, const EvalResult& b) {
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.lost, b.lost);
  EXPECT_EQ(a.mean_return, b.mean_return);  // bitwise: same episodes, summed in world order
  EXPECT_EQ(a.mean_steps, b.mean_steps);
}

TEST(EvaluatePolicy, CountsAddUpAndDoNotDependOnThreadsOrChunking) {
  const ScenarioSpec s = phase1();
  const Policy p = random_policy(94, 21);
  const EvalResult one = evaluate_policy(s, p, 32, 3, 1);
  EXPECT_EQ(one.episodes, 32);
  EXPECT_EQ(one.success + one.collision + one.lost, 32);
  EXPECT_EQ(one.policy_parameters, 180482);
  EXPECT_EQ(one.scenario, s.name);
  EXPECT_GT(one.mean_steps, 0);
  expect_same(one, evaluate_policy(s, p, 32, 3, 2));
  expect_same(one, evaluate_policy(s, p, 32, 3, 2, 7));   // chunks of 7 worlds
  expect_same(one, evaluate_policy(s, p, 32, 3, 1, 16));  // and of 16
  // another seed is another sample of episodes
  const EvalResult other = evaluate_policy(s, p, 32, 4, 2);
  EXPECT_NE(one.mean_return, other.mean_return);
}

TEST(EvaluatePolicy, AStoppedBoatIsAlwaysLost) {
  // zero weights and an output bias of -20 on push: tanh = -1, push = 0, turn = 0
  Policy p = random_policy(94, 22);
  for (PolicyLayer& layer : p.layers) {
    layer.weight.setZero();
    layer.bias.setZero();
  }
  p.layers.back().bias[0] = -20.0f;
  const ScenarioSpec s = phase1();
  std::vector<EpisodeTrace> traces;
  const EvalResult r = evaluate_policy(s, p, 30, 1, 2, 4096, "policy", 3, &traces);
  ASSERT_EQ(traces.size(), 3u);
  for (int w = 0; w < 3; ++w) {
    EXPECT_EQ(traces[w].world, w);
    EXPECT_EQ(traces[w].outcome, Outcome::kLost);
    EXPECT_EQ(traces[w].x.size(), static_cast<std::size_t>(s.episode.max_steps));  // one per action
    EXPECT_EQ(traces[w].obstacle_x.size(), s.obstacles.size());
  }
  EXPECT_EQ(r.success, 0);
  EXPECT_EQ(r.collision, 0);
  EXPECT_EQ(r.lost, 30);
  EXPECT_EQ(r.mean_steps, s.episode.max_steps);  // every episode runs to the step limit
  EXPECT_DOUBLE_EQ(r.lost_ci.high, 1.0);
  EXPECT_NEAR(r.lost_ci.low, 0.8865, 1e-4);  // Wilson, 30 of 30
  EXPECT_DOUBLE_EQ(r.success_ci.low, 0.0);
  EXPECT_EQ(r.time_to_goal_s.n, 0);  // no successful episode: no time to the goal
}

TEST(EvaluatePolicy, ObsDimMismatchNamesThePolicy) {
  try {
    evaluate_policy(phase1(), random_policy(10, 23), 4, 1, 1, 4096, "p.usvpol");
    ADD_FAILURE() << "evaluated a policy of the wrong observation size";
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("p.usvpol: obs_dim: 10"), std::string::npos) << message;
    EXPECT_NE(message.find("94"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace usv::rl

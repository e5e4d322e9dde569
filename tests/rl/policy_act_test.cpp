// Tests rl/src/policy/policy_act.cpp: the deployable actor acts as the trained model does, and
// each action depends on its own observation only.
#include "policy_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::rl {
namespace {

using namespace test_policy;

// act() is the training-time actor: normaliser, Mlp forward (Eigen, tanh), policy_to_env_action.
// The summation order differs from Eigen's product, so agreement is to float rounding.
void expect_act_matches_the_model(bool normalise) {
  const int d = 94, n = 45;
  const ActorCritic model = trained_like_model(d, normalise, normalise ? 7 : 8);
  ActorCritic reference = model;  // forward() keeps activations; use a copy
  const Policy p = policy_from_model(model, "phase1");
  const std::vector<float> obs = random_observations(n, d, 9);
  Matrix x = Eigen::Map<const Matrix>(obs.data(), d, n);
  const Matrix raw_input = x;
  reference.obs_norm.apply(x);
  if (normalise) {
    EXPECT_GT((x - raw_input).cwiseAbs().maxCoeff(), 0.5f);
  }
  const Matrix mean = reference.actor.forward(x);
  const std::vector<float> actions = act(p, obs);
  float spread = 0;
  for (int w = 0; w < n; ++w) {
    float expected[2];
    policy_to_env_action(&mean(0, w), expected);
    EXPECT_NEAR(actions[2 * w], expected[0], 1e-5f) << "world " << w;
    EXPECT_NEAR(actions[2 * w + 1], expected[1], 1e-5f) << "world " << w;
    spread = std::max(spread, std::abs(mean(1, w)));
  }
  EXPECT_GT(spread, 0.3f);  // the check is not vacuous: actions are far from 0
}

TEST(PolicyAct, MatchesTheModelWithTheNormaliser) { expect_act_matches_the_model(true); }
TEST(PolicyAct, MatchesTheModelWithoutTheNormaliser) { expect_act_matches_the_model(false); }

TEST(PolicyAct, EachActionDependsOnlyOnItsObservation) {
  const ActorCritic model = trained_like_model(94, true, 10);
  const Policy p = policy_from_model(model, "phase1");
  const std::vector<float> obs = random_observations(53, 94, 11);
  const std::vector<float> batch = act(p, obs, 1), threaded = act(p, obs, 2);
  EXPECT_TRUE(bitwise_equal(batch.data(), threaded.data(), batch.size()));
  for (int w : {0, 15, 16, 17, 52}) {
    const std::vector<float> one(obs.begin() + w * 94, obs.begin() + (w + 1) * 94);
    const std::vector<float> single = act(p, one);
    EXPECT_TRUE(bitwise_equal(single.data(), &batch[2 * w], 2)) << "world " << w;
  }
}

}  // namespace
}  // namespace usv::rl

// Tests rl/src/ppo/returns.cpp and rl/src/ppo/ppo_update.cpp: returns and advantages with
// termination, truncation and buffer cuts; ratio exactly 1 on the first epoch; the update improving
// the surrogate and the value fit; bitwise determinism.
#include "usvrl/ppo/ppo.hpp"

#include "usvrl/nn/gaussian.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace usv::rl {
namespace {

Rollout line(int steps, const std::vector<float>& rewards) {
  Rollout r;
  r.steps = steps;
  r.worlds = 1;
  r.rewards = RowVector::Map(rewards.data(), steps);
  r.values = RowVector::Zero(steps);
  r.terminated.assign(steps, 0);
  r.truncated.assign(steps, 0);
  r.truncation_values = RowVector::Zero(steps);
  r.last_values = RowVector::Zero(1);
  return r;
}

TEST(Returns, MonteCarloEndsAtTerminationAndAtTheBufferCut) {
  PpoSpec spec = paper_profile();
  Rollout r = line(5, {1, 2, 3, 4, 5});
  r.terminated[1] = 1;  // episode ends after the second step
  r.last_values[0] = 100;
  RowVector g, a;
  compute_returns(spec, r, g, a);
  const float y = 0.99f;
  EXPECT_FLOAT_EQ(g[1], 2);
  EXPECT_FLOAT_EQ(g[0], 1 + y * 2);
  EXPECT_FLOAT_EQ(g[4], 5);  // the paper's code: no bootstrap at the cut
  EXPECT_FLOAT_EQ(g[2], 3 + y * 4 + y * y * 5);
  EXPECT_TRUE(a.isApprox(g));  // V = 0
  spec.bootstrap_cut = true;   // the fix: bootstrap from V(s_T)
  compute_returns(spec, r, g, a);
  EXPECT_FLOAT_EQ(g[4], 5 + y * 100);
  EXPECT_FLOAT_EQ(g[1], 2);  // termination still never bootstraps
}

TEST(Returns, TruncationIsTerminalInThePaperAndBootstrapsWhenFixed) {
  PpoSpec spec = paper_profile();
  Rollout r = line(3, {1, 1, 1});
  r.truncated[1] = 1;
  r.truncation_values[1] = 10;
  RowVector g, a;
  compute_returns(spec, r, g, a);
  EXPECT_FLOAT_EQ(g[1], 1);
  spec.bootstrap_truncation = true;
  compute_returns(spec, r, g, a);
  EXPECT_FLOAT_EQ(g[1], 1 + 0.99f * 10);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.99f * g[1]);
}

TEST(Returns, GeneralisedAdvantageEstimation) {
  PpoSpec spec = modern_profile();  // lambda 0.95, bootstraps on
  Rollout r = line(2, {1, 2});
  r.values << 0.5f, 0.25f;
  r.last_values[0] = 2;
  RowVector g, a;
  compute_returns(spec, r, g, a);
  const float y = 0.99f, l = 0.95f;
  const float d1 = 2 + y * 2 - 0.25f, d0 = 1 + y * 0.25f - 0.5f;
  EXPECT_FLOAT_EQ(a[1], d1);
  EXPECT_FLOAT_EQ(a[0], d0 + y * l * d1);
  EXPECT_FLOAT_EQ(g[0], a[0] + 0.5f);
}

TEST(Returns, WorldsAreIndependentInTimeMajorLayout) {
  Rollout r;
  r.steps = 2, r.worlds = 2;
  r.rewards = RowVector(4);
  r.rewards << 1, 10, 2, 20;  // (t0 w0, t0 w1, t1 w0, t1 w1)
  r.values = RowVector::Zero(4);
  r.terminated = {0, 0, 0, 1};
  r.truncated = {0, 0, 0, 0};
  r.truncation_values = RowVector::Zero(4);
  r.last_values = RowVector::Zero(2);
  RowVector g, a;
  compute_returns(paper_profile(), r, g, a);
  EXPECT_FLOAT_EQ(g[0], 1 + 0.99f * 2);
  EXPECT_FLOAT_EQ(g[1], 10 + 0.99f * 20);
}

// A rollout drawn from the policy itself, with advantages favouring turning left.
Rollout synthetic(ActorCritic& m, int n, std::uint64_t seed, RowVector& returns, RowVector& adv,
                  RowVector* behaviour_log_probs = nullptr) {
  // the learner's products are single-threaded (ppo_update sets it): so are the fixture's, or
  // the first fixture of a process would differ from the later ones
  Eigen::setNbThreads(1);
  Rollout r;
  r.steps = n, r.worlds = 1, r.obs_dim = 8;
  Rng rng(seed, 0, 0, 0, RngStream::kPolicy);
  r.observations = Matrix(8, n);
  for (int i = 0; i < 8 * n; ++i) r.observations.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  const Matrix mean = m.actor.forward(r.observations);
  r.actions = Matrix(2, n);
  for (int i = 0; i < 2 * n; ++i) {
    r.actions.data()[i] =
        mean.data()[i] + std::exp(m.log_std[i % 2]) * static_cast<float>(rng.normal());
  }
  if (behaviour_log_probs != nullptr) {
    *behaviour_log_probs = gaussian_log_prob(r.actions, mean, m.log_std);
  }
  r.values = m.critic.forward(r.observations).row(0);
  adv = r.actions.row(1) - mean.row(1);  // reward the second action above its mean
  returns = r.observations.row(0) + adv;
  return r;
}

TEST(PpoUpdate, RatioIsExactlyOneOnTheFirstEpoch) {
  for (PpoSpec spec : {paper_profile(), modern_profile()}) {
    spec.epochs = 2;
    spec.normalize_returns = false;
    ActorCritic m(8, 2, spec, 0.5, 3);
    RowVector returns, adv;
    const Rollout r = synthetic(m, 256, 5, returns, adv);
    const PpoStats stats = ppo_update(spec, m, r, returns, adv, 1);
    EXPECT_EQ(stats.first_epoch_max_ratio_error, 0.0) << spec.profile;
    EXPECT_EQ(stats.epochs_run, 2);
  }
}

TEST(PpoUpdate, ImprovesTheSurrogateAndTheValueFit) {
  PpoSpec spec = paper_profile();
  spec.epochs = 20;
  spec.normalize_returns = false;
  ActorCritic m(8, 2, spec, 0.5, 3);
  RowVector returns, adv, old_log_probs;
  const Rollout r = synthetic(m, 512, 7, returns, adv, &old_log_probs);
  const double value_before = (m.critic.forward(r.observations).row(0) - returns).squaredNorm();
  const PpoStats stats = ppo_update(spec, m, r, returns, adv, 1);
  const RowVector lp = gaussian_log_prob(r.actions, m.actor.forward(r.observations), m.log_std);
  // actions with positive advantage became more likely: sum A (log pi_new - log pi_old) > 0
  EXPECT_GT((adv.array() * (lp - old_log_probs).array()).sum(), 0.0f);
  const double value_after = (m.critic.forward(r.observations).row(0) - returns).squaredNorm();
  EXPECT_LT(value_after, 0.8 * value_before);
  EXPECT_GT(stats.approx_kl, 0.0);
  EXPECT_GE(stats.clip_fraction, 0.0);
}

TEST(PpoUpdate, BitwiseDeterministicForASeed) {
  const auto run = [](std::uint64_t seed) {
    PpoSpec spec = modern_profile();
    spec.epochs = 3;
    spec.minibatches = 4;
    ActorCritic m(8, 2, spec, 0.5, 3);
    RowVector returns, adv;
    const Rollout r = synthetic(m, 256, 9, returns, adv);
    ppo_update(spec, m, r, returns, adv, seed);
    return m.actor.parameters();
  };
  const Vector a = run(1), b = run(1), c = run(2);
  EXPECT_EQ(std::memcmp(a.data(), b.data(), sizeof(float) * a.size()), 0);
  EXPECT_NE(std::memcmp(a.data(), c.data(), sizeof(float) * a.size()), 0);  // other minibatches
}

TEST(PpoUpdate, FlopCountOfThePaperUpdate) {
  ActorCritic m(94, 2, paper_profile(), 0.1, 1);
  // forward MACs: actor 179,712 + critic 179,456 weights; backward adds as many for weight
  // gradients and all but the first layer again for input gradients
  const double actor = 2 * 179712.0 + (131072 + 512), critic = 2 * 179456.0 + (131072 + 256);
  EXPECT_DOUBLE_EQ(ppo_update_flops(m, 3000, 80), 2 * (actor + critic) * 3000 * 80);
}

}  // namespace
}  // namespace usv::rl

namespace usv::rl {
namespace {

// Demo samples far from the policy's mean: the bc term must pull the mean towards them.
struct DemoBatch {
  Matrix observations, actions;
};

DemoBatch demo_batch(int n, std::uint64_t seed) {
  DemoBatch d{Matrix(8, n), Matrix(2, n)};
  Rng rng(seed, 1, 0, 0, RngStream::kPolicy);
  for (int i = 0; i < 8 * n; ++i) d.observations.data()[i] = static_cast<float>(rng.uniform(-1, 1));
  d.actions.row(0).setConstant(0.8f);  // full push, straight: what the expert does
  d.actions.row(1).setConstant(-0.3f);
  return d;
}

TEST(PpoUpdate, BehaviourCloningTermPullsThePolicyTowardsTheDemonstrations) {
  PpoSpec spec = modern_profile();
  spec.epochs = 4;
  spec.minibatches = 4;
  ActorCritic m(8, 2, spec, 0.5, 3);
  RowVector returns, adv;
  const Rollout r = synthetic(m, 256, 9, returns, adv);
  const DemoBatch d = demo_batch(128, 4);
  const auto distance = [&] { return (m.actor.forward(d.observations) - d.actions).squaredNorm(); };
  const double before = distance();
  DemoTerm term{&d.observations, &d.actions, 1.0, 5.0, 16};
  const PpoStats stats = ppo_update(spec, m, r, returns, adv, 1, &term);
  EXPECT_LT(distance(), 0.5 * before);
  EXPECT_GT(stats.demo_loss, 0.0);  // -log pi of actions away from the mean at std 0.5
  EXPECT_EQ(stats.first_epoch_max_ratio_error, 0.0);  // the surrogate still sees only rollouts
}

TEST(PpoUpdate, ZeroWeightBehaviourCloningIsBitwisePlainPpo) {
  const auto run = [](const DemoTerm* term) {
    PpoSpec spec = modern_profile();
    spec.epochs = 2;
    spec.minibatches = 4;
    ActorCritic m(8, 2, spec, 0.5, 3);
    RowVector returns, adv;
    const Rollout r = synthetic(m, 256, 9, returns, adv);
    ppo_update(spec, m, r, returns, adv, 1, term);
    return m.actor.parameters();
  };
  const DemoBatch d = demo_batch(64, 4);
  const DemoTerm zero{&d.observations, &d.actions, 0.0, 5.0, 16};
  const DemoTerm some{&d.observations, &d.actions, 0.1, 5.0, 16};
  const Vector plain = run(nullptr), weightless = run(&zero), cloned = run(&some);
  EXPECT_EQ(std::memcmp(plain.data(), weightless.data(), sizeof(float) * plain.size()), 0);
  EXPECT_NE(std::memcmp(plain.data(), cloned.data(), sizeof(float) * plain.size()), 0);
}

}  // namespace
}  // namespace usv::rl

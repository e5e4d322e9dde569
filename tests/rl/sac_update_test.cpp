// Tests rl/src/sac/sac_update.cpp: the soft Bellman target on a hand-computed case, Polyak
// averaging, the direction alpha moves, the critics' input gradient, and that the critics fit a
// fixed target.
#include "usvrl/sac/sac.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl {
namespace {

TEST(SacUpdate, CriticTargetOnAHandComputedCase) {
  RowVector r(3), terminal(3), q1(3), q2(3), logp(3), y;
  r << 1.0f, -2.0f, 0.5f;
  terminal << 0, 1, 0;
  q1 << 3.0f, 1.0f, -1.0f;
  q2 << 2.0f, 5.0f, -2.0f;
  logp << 0.5f, 0.1f, -1.0f;
  sac_critic_targets(r, terminal, q1, q2, logp, 0.9, 0.2, y);
  // y0 = 1 + 0.9 (min(3, 2) - 0.2 * 0.5); y1 = -2, terminal; y2 = 0.5 + 0.9 (-2 + 0.2)
  EXPECT_NEAR(y[0], 2.71f, 1e-6);
  EXPECT_FLOAT_EQ(y[1], -2.0f);
  EXPECT_NEAR(y[2], -1.12f, 1e-6);
}

TEST(SacUpdate, SoftUpdateIsPolyakAveraging) {
  Vector source(3), target(3);
  source << 1.0f, -2.0f, 4.0f;
  target << 0.0f, 2.0f, 4.0f;
  soft_update(source, 0.25, target);
  EXPECT_FLOAT_EQ(target[0], 0.25f);
  EXPECT_FLOAT_EQ(target[1], 1.0f);
  EXPECT_FLOAT_EQ(target[2], 4.0f);
  // n more steps leave (1 - tau)^n of the gap
  for (int i = 0; i < 20; ++i) soft_update(source, 0.25, target);
  EXPECT_NEAR(target[1] - source[1], 3.0 * std::pow(0.75, 20), 1e-5);
  soft_update(source, 1.0, target);
  EXPECT_EQ(target, source);
}

TEST(SacUpdate, AlphaGradientPointsTowardsTheTargetEntropy) {
  RowVector confident = RowVector::Constant(8, 3.0f);  // entropy -3 < target -2: raise alpha
  RowVector uncertain = RowVector::Constant(8, 0.5f);  // entropy -0.5 > -2: lower alpha
  EXPECT_LT(alpha_loss_gradient(confident, -2.0, 0.5), 0.0);
  EXPECT_GT(alpha_loss_gradient(uncertain, -2.0, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(alpha_loss_gradient(confident, -2.0, 0.5), -0.5 * (3.0 - 2.0));
}

// A small buffer of random transitions of a 6-dimensional observation, all terminal, so the
// critic target is the reward itself.
ReplayBuffer synthetic_buffer(int n) {
  ReplayBuffer buffer(6, 2, n);
  Rng rng(5, 0, 0, 0, RngStream::kPolicy);
  for (int i = 0; i < n; ++i) {
    float obs[6], next[6], action[2];
    for (float& v : obs) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : next) v = static_cast<float>(rng.uniform(-1, 1));
    for (float& v : action) v = static_cast<float>(rng.uniform(-1, 1));
    buffer.add(obs, action, obs[0] - action[1], next, true);
  }
  return buffer;
}

SacSpec small_spec() {
  SacSpec spec;
  spec.hidden = {32, 32};
  spec.batch_size = 64;
  return spec;
}

TEST(SacUpdate, AlphaRisesBelowTheTargetEntropyAndFallsAbove) {
  const ReplayBuffer buffer = synthetic_buffer(256);
  const auto alpha_after = [&](double target_entropy) {
    SacSpec spec = small_spec();
    spec.target_entropy = target_entropy;
    SacModel model(6, 2, spec, 3);
    SacWorkspace work(6, 2, spec.batch_size);
    for (int g = 0; g < 20; ++g) sac_update(spec, model, buffer, 3, g, work);
    return model.alpha();
  };
  EXPECT_GT(alpha_after(10.0), 1.0);   // unreachable entropy: alpha only grows
  EXPECT_LT(alpha_after(-50.0), 1.0);  // entropy far above the target: alpha shrinks
}

TEST(SacUpdate, CriticsFitAFixedTargetAndTargetsFollow) {
  const ReplayBuffer buffer = synthetic_buffer(512);
  SacSpec spec = small_spec();
  SacModel model(6, 2, spec, 4);
  SacWorkspace work(6, 2, spec.batch_size);
  const Vector target_before = model.q1_target.parameters();
  EXPECT_EQ(target_before, model.q1.parameters());
  double first = 0, last = 0;
  for (int g = 0; g < 300; ++g) {
    const SacStats s = sac_update(spec, model, buffer, 4, g, work);
    if (g < 10) first += s.critic_loss;
    if (g >= 290) last += s.critic_loss;
    EXPECT_TRUE(std::isfinite(s.actor_loss));
  }
  EXPECT_LT(last, 0.2 * first);
  // the targets moved towards the critics, and lag behind them
  EXPECT_NE(model.q1_target.parameters(), target_before);
  EXPECT_NE(model.q1_target.parameters(), model.q1.parameters());
}

TEST(SacUpdate, CriticInputGradientMatchesFiniteDifferences) {
  Mlp<float> q(MlpSpec{{4, 8, 8, 1}, OutputActivation::kLinear});
  Rng rng(2, 0, 0, 0, RngStream::kPolicy);
  q.initialise([&rng] { return rng.uniform(); });
  Matrix input(4, 3);
  for (Eigen::Index i = 0; i < input.size(); ++i) input.data()[i] = rng.uniform(-1, 1);
  const Matrix weights = (Matrix(1, 3) << 0.5f, -1.0f, 2.0f).finished();
  q.forward(input);
  Matrix gradient;
  const Vector parameters_gradient = q.gradients();
  q.backward_to_input(weights, gradient);
  EXPECT_EQ(q.gradients(), parameters_gradient);  // untouched
  for (Eigen::Index i = 0; i < input.size(); ++i) {
    Matrix plus = input, minus = input;
    plus.data()[i] += 1e-3f;
    minus.data()[i] -= 1e-3f;
    const double numeric = ((weights.array() * q.forward(plus).array()).sum() -
                            (weights.array() * q.forward(minus).array()).sum()) /
                           2e-3;
    EXPECT_NEAR(gradient.data()[i], numeric, 1e-3 * (1 + std::abs(numeric))) << i;
  }
}

}  // namespace
}  // namespace usv::rl

// Tests rl/src/sac/sac_policy.cpp: the exported USVPOL1 actor's deterministic action is the
// squashed mean of the SAC actor, mapped to (push, turn), and the file loads back.
#include "support/scratch_dir.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/sac/sac_trainer.hpp"

#include "usv/rng.hpp"

#include <gtest/gtest.h>

namespace usv::rl {
namespace {

TEST(SacPolicy, DeterministicActionIsTheSquashedMean) {
  const SacSpec spec;
  SacModel model(94, 2, spec, 6);
  // a non-trivial head: scale the output layer up so tanh is not in its linear range
  model.actor.weight(model.actor.layers() - 1) *= 300.0f;
  const Policy policy = sac_policy_from_model(model, spec, "phase1");
  EXPECT_EQ(policy.spec.sizes, (std::vector<int>{94, 128, 128, 2}));
  EXPECT_EQ(policy.spec.output, OutputActivation::kTanh);
  validate_policy(policy, "sac");
  const int n = 37;
  Matrix obs(94, n);
  Rng rng(1, 0, 0, 0, RngStream::kPolicy);
  for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] = rng.uniform(-1, 1);
  const Matrix head = model.actor.forward(obs);
  std::vector<float> actions(2 * n);
  policy.act(obs.data(), n, actions.data());
  double spread = 0;
  for (int b = 0; b < n; ++b) {
    const float push = 0.5f * std::tanh(head(0, b)) + 0.5f, turn = std::tanh(head(1, b));
    EXPECT_NEAR(actions[2 * b], push, 1e-5);
    EXPECT_NEAR(actions[2 * b + 1], turn, 1e-5);
    EXPECT_GE(actions[2 * b], 0.0f);
    EXPECT_LE(actions[2 * b], 1.0f);
    spread += std::abs(turn);
  }
  EXPECT_GT(spread / n, 0.1);  // the head is not near zero, so tanh matters
  const test::ScratchDir dir;
  save_policy(policy, dir.file("sac.usvpol"));
  const Policy loaded = load_policy(dir.file("sac.usvpol"), 94);
  std::vector<float> again(2 * n);
  loaded.act(obs.data(), n, again.data());
  EXPECT_EQ(again, actions);
  EXPECT_EQ(loaded.parameter_count(), 94 * 128 + 128 + 128 * 128 + 128 + 128 * 2 + 2);
}

}  // namespace
}  // namespace usv::rl

#pragma once
// The terms of one shard's slice of a PPO minibatch (ppo_update.cpp): their gradients and loss
// sums, before the shards' partials add in the fixed tree order (usvrl/dist/tree_sum.hpp).

#include "usvrl/ppo/ppo.hpp"

#include <vector>

namespace usv::rl::ppo_terms {

/// Sums of one shard's terms over its samples, before the division by the minibatch size.
struct TermSums {
  double policy_loss = 0, kl = 0, clipped = 0, value_error = 0, demo_nll = 0;
  double max_ratio_error = 0;  // |ratio - 1| on the first minibatch: must be 0 (a max, not a sum)
};

/// One shard's slice of a minibatch as the terms see it; the demo samples (bc mode) ride along.
struct ShardMinibatch {
  const Matrix* obs = nullptr;        // (obs_dim x size)
  const Matrix* act = nullptr;        // (action_dim x size)
  const RowVector* old_lp = nullptr;  // (size)
  const RowVector* adv = nullptr;     // (size) normalised with the whole minibatch
  const RowVector* ret = nullptr;     // (size)
  int size = 0;                       // this shard's on-policy samples
  int total = 0;                      // on-policy samples of the minibatch over all shards
  bool first = false;                 // epoch 0, minibatch 0: the ratio must be exactly 1
  std::vector<int> demo_columns;      // this shard's demo samples (columns of the demo set)
  int demo_total = 0;                 // demo samples of the minibatch over all shards
};

/// A shard's networks and scratch: the model's own networks for the first local shard, copies
/// (whose parameters follow the model's before each minibatch) for the others, since a network
/// keeps its activations for backward().
struct ShardWorker {
  Mlp<float>* actor = nullptr;
  Mlp<float>* critic = nullptr;
  Mlp<float> actor_copy{MlpSpec{{1, 1}}}, critic_copy{MlpSpec{{1, 1}}};
  Matrix actor_in, actor_target, dmean, dvalue, obs_mb, act_mb;
  RowVector behaviour_lp, old_lp_mb, adv_mb, ret_mb;
  RowVector returns;        // the shard's (normalised) returns, the value targets
  Vector log_std_gradient;  // (action_dim) this shard's d loss / d log_std, entropy bonus apart
  TermSums sums;
  ShardMinibatch mb;
};

/// The clipped surrogate (Eq. 10) and the bc term over the shard's slice: the actor's gradient
/// into worker.actor->gradients() (zeroed first), log_std's into worker.log_std_gradient.
void policy_gradient(const PpoSpec& spec, const DemoTerm* demo, const Vector& log_std,
                     ShardWorker& worker);

/// The value term c_v * mean((V - R)^2) over the shard's slice: the critic's gradient into
/// worker.critic->gradients() (zeroed first), the squared errors' sum into worker.sums.
void value_gradient(const PpoSpec& spec, ShardWorker& worker);

}  // namespace usv::rl::ppo_terms

#pragma once
/// @file ppo.hpp
/// PPO-Clip (Schulman et al. 2017; the paper's Eqs. 9-11): hyperparameter profiles, the batch an
/// update consumes, return and advantage estimators, and the update itself.

#include "usvrl/dist/communicator.hpp"
#include "usvrl/nn/adam.hpp"
#include "usvrl/nn/mlp.hpp"
#include "usvrl/nn/obs_norm.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

using Matrix = Eigen::MatrixXf;
using Vector = Eigen::VectorXf;
using RowVector = Eigen::RowVectorXf;

/// Hyperparameters. `paper` follows Table 3 and the PPO-PyTorch code whose names and values it
/// repeats (nikhilbarhate99/PPO-PyTorch); `modern` follows CleanRL's ppo_continuous_action.py and
/// the 37 implementation details of PPO (Huang et al. 2022). Both: docs/learner.md#profiles.
struct PpoSpec {
  std::string profile = "paper";
  int epochs = 80;      // K_epochs
  int minibatches = 1;  // the paper updates on the full batch
  /// Samples per minibatch; when > 0 it sets `minibatches` from the batch a trainer collects
  /// (worlds x rollout steps / minibatch_size), so a profile keeps its minibatch as the world
  /// count changes.
  int minibatch_size = 0;
  double gamma = 0.99;
  double gae_lambda = 1.0;  // 1: Monte-Carlo returns (the paper's Eq. 9)
  double clip = 0.2;        // eps_clip
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 1e-3;
  double value_coefficient = 0.5;
  double entropy_coefficient = 0.01;
  bool normalize_returns = true;        // PPO-PyTorch normalises the Monte-Carlo returns
  bool normalize_advantages = false;    // per minibatch, the modern profile
  double max_grad_norm = 0.0;           // 0: none
  double target_kl = 0.0;               // 0: no early stop
  bool bootstrap_truncation = false;    // paper-faithful default: a timeout ends the return
  bool bootstrap_cut = false;           // paper-faithful default: no bootstrap at the buffer end
  bool normalize_observations = false;  // running mean/variance (obs_norm.hpp), the modern profile
  bool anneal_learning_rate = false;    // linearly to 0 over the run (the 37 details, no. 4)
  /// The worlds split into this many contiguous shards; a minibatch takes its share of every
  /// shard's samples and its gradient is the sum of the shards' in a fixed tree order, so R ranks
  /// each holding shards / R shards train bitwise the same policy (docs/distributed.md). 1: the
  /// single-process learner as it always was.
  int shards = 1;
  /// Hidden layers of the critic; the actor is the paper's 512-256 (180,482 parameters with 94
  /// inputs), which deployment expects. A smaller critic frees the update's time at scale.
  std::vector<int> critic_hidden = {512, 256};
};

/// The paper profile (Table 3) and the modern profile.
PpoSpec paper_profile();
PpoSpec modern_profile();

/// One rollout segment of T steps x W worlds, time-major: index t * W + w.
struct Rollout {
  int steps = 0, worlds = 0, obs_dim = 0, action_dim = 2;
  Matrix observations;                              // (obs_dim x T*W)
  Matrix actions;                                   // (action_dim x T*W) raw Gaussian samples
  RowVector values;                                 // (T*W) critic at the observation
  RowVector rewards;                                // (T*W)
  std::vector<std::uint8_t> terminated, truncated;  // (T*W)
  RowVector truncation_values;                      // (T*W) V(final_obs) where truncated
  RowVector last_values;  // (W) V(obs) after the last step: bootstrap at the cut
  /// The last demo_samples columns are demonstrations (the paper's demo mode, Trainer::mix_demos):
  /// the update's trace reports them apart from the on-policy samples.
  int demo_samples = 0;
};

/// Discounted returns and advantages A = R - V. With lambda = 1 and no bootstraps these are the
/// paper's Monte-Carlo returns (Eq. 9 with T to the episode end); lambda < 1 gives GAE.
/// Terminated steps never bootstrap; truncated steps bootstrap from truncation_values when
/// spec.bootstrap_truncation; the last step of the buffer bootstraps from last_values when
/// spec.bootstrap_cut.
void compute_returns(const PpoSpec& spec, const Rollout& rollout, RowVector& returns,
                     RowVector& advantages);

/// Diagnostics of one update, on-policy samples and demonstrations apart (docs/learner.md#traces):
/// what `usv train --trace` writes to trace.csv. Demonstrations are the paper mode's surrogate
/// samples (Rollout::demo_samples); in bc mode they are not surrogate samples and count as none.
/// With ranks, the trace is rank 0's batches (usv train writes it there).
struct PpoTrace {
  // r = pi_after(a|s) / pi_before(a|s) of the whole update: mean of (r - 1) - log r, the share
  // with |r - 1| > clip, and the extreme ratios
  double kl_policy = 0, kl_demo = 0, clip_policy = 0, clip_demo = 0;
  double ratio_min_policy = 1, ratio_max_policy = 1, ratio_min_demo = 1, ratio_max_demo = 1;
  // the advantages before any per-minibatch normalisation (the paper profile's A = R_norm - V)
  double advantage_mean_policy = 0, advantage_std_policy = 0;
  double advantage_mean_demo = 0, advantage_std_demo = 0;
  // the raw value targets, and the critic before the update
  double return_mean_policy = 0, return_std_policy = 0, return_mean_demo = 0, return_std_demo = 0;
  double value_mean_policy = 0, value_mean_demo = 0;
  // the actor before the update, on-policy samples: mean action (policy space) and spread
  double action_mean[2] = {}, action_abs_mean[2] = {}, action_std[2] = {};
};

/// What one update did.
struct PpoStats {
  double policy_loss = 0, value_loss = 0, entropy = 0;
  double demo_loss = 0;  // the behaviour-cloning term before its weight (bc mode)
  double approx_kl = 0, clip_fraction = 0;
  double first_epoch_max_ratio_error = 0;  // |ratio - 1| on the first minibatch: must be 0
  int epochs_run = 0;
  PpoTrace trace;
};

/// The learner's networks and optimisers.
struct ActorCritic {
  Mlp<float> actor;
  Mlp<float> critic;
  Vector log_std;                  // state-independent, learned unless fixed
  ObservationNormalizer obs_norm;  // applied to every observation before either network
  Adam<float> actor_optimiser, critic_optimiser, log_std_optimiser;
  bool learn_log_std = true;

  ActorCritic(int obs_dim, int action_dim, const PpoSpec& spec, double initial_std,
              std::uint64_t seed);
};

/// Demonstrations as a separate behaviour-cloning term (DAPG, Rajeswaran et al. 2018;
/// docs/learner.md#demonstrations-two-modes): every minibatch adds `per_minibatch` demo samples,
/// drawn without replacement within an epoch, whose loss is
/// -weight * mean(max(log pi(a | s), -max_nlogp)) (the clamp is max_nlogp of the self-imitation
/// learning code, Oh et al. 2018). The surrogate, advantage normalisation, KL and the critic see
/// on-policy samples only.
struct DemoTerm {
  const Matrix* observations = nullptr;  // (obs_dim x N) normalised like the rollout
  const Matrix* actions = nullptr;       // (action_dim x N) policy space
  double weight = 0;                     // lambda_k = lambda_0 * lambda_1^k
  double max_nlogp = 5;
  int per_minibatch = 0;
};

/// One shard's samples as an update reads them: its batch (a rollout, or a rollout joined with
/// demo samples, worlds = 1) with their returns and advantages, sample after sample.
struct ShardBatch {
  const Rollout* rollout = nullptr;
  const RowVector* returns = nullptr;
  const RowVector* advantages = nullptr;
};

/// Where an update's shards are: this process holds shards [first, first + local count) of
/// `total`, the other ranks of `comm` the rest (each the same count, in rank order); `threads`
/// compute the local shards, actor and critic of each as separate tasks.
struct ShardPlacement {
  int total = 1;
  int first = 0;
  const dist::Communicator* comm = nullptr;  // null: one process
  int threads = 1;
};

/// The clipped-surrogate update (Eqs. 10-11) over the shards' samples with their returns and
/// advantages, plus the demo term when `demo` is given with a positive weight (its samples are
/// shared out among the shards). Shard s draws its minibatches by a permutation keyed by
/// (`seed`, s, epoch); return and advantage normalisation see the whole batch, shard after shard;
/// gradients and loss sums add over shards in the tree of dist/tree_sum.hpp. Every rank applies
/// the same optimiser steps, so every rank ends with the same model, bitwise, for any threads.
PpoStats ppo_update(const PpoSpec& spec, ActorCritic& model, const std::vector<ShardBatch>& local,
                    const ShardPlacement& placement, std::uint64_t seed,
                    const DemoTerm* demo = nullptr);

/// The update of a single shard in this process: the batch `rollout`.
PpoStats ppo_update(const PpoSpec& spec, ActorCritic& model, const Rollout& rollout,
                    const RowVector& returns, const RowVector& advantages, std::uint64_t seed,
                    const DemoTerm* demo = nullptr, int threads = 1);

/// Multiply-adds of one update of `epochs` over `samples`, for GFLOP/s reporting: forward and
/// backward of actor and critic (2 flops per multiply-add, backward twice the forward).
double ppo_update_flops(const ActorCritic& model, int samples, int epochs);

}  // namespace usv::rl

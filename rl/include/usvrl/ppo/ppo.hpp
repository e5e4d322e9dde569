#pragma once
/// @file ppo.hpp
/// PPO-Clip (Schulman et al. 2017; the paper's Eqs. 9-11): hyperparameter profiles, the batch an
/// update consumes, return and advantage estimators, and the update itself.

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

/// Hyperparameters. `paper` follows Table 3 and the PPO-PyTorch code it comes from
/// (../shared/reference/learner.md §1.1); `modern` follows CleanRL / the 37 details
/// (../shared/reference/learner.md §1.2, §1.4).
struct PpoSpec {
  std::string profile = "paper";
  int epochs = 80;      // K_epochs
  int minibatches = 1;  // the paper updates on the full batch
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
struct PpoTrace {
  // over the last epoch run: mean of (r - 1) - log r and the share with |r - 1| > clip
  double kl_policy = 0, kl_demo = 0, clip_policy = 0, clip_demo = 0;
  // over every epoch: the extreme ratios
  double ratio_min_policy = 1, ratio_max_policy = 1, ratio_min_demo = 1, ratio_max_demo = 1;
  // the advantages the surrogate sees (after any normalisation), first epoch
  double advantage_mean_policy = 0, advantage_std_policy = 0;
  double advantage_mean_demo = 0, advantage_std_demo = 0;
  // the value targets, and the critic before the update
  double return_mean_policy = 0, return_std_policy = 0, return_mean_demo = 0, return_std_demo = 0;
  double value_mean_policy = 0, value_mean_demo = 0;
  double value_loss_first = 0;  // first epoch (PpoStats::value_loss is the last)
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

/// Demonstrations as a separate behaviour-cloning term (../shared/reference/learner.md §2.8, DAPG;
/// Rajeswaran et al. 2018): every minibatch adds `per_minibatch` demo samples, drawn without
/// replacement within an epoch, whose loss is -weight * mean(max(log pi(a | s), -max_nlogp)) (the
/// clamp is SIL's max_nlogp). The surrogate, advantage normalisation, KL and the critic see
/// on-policy samples only.
struct DemoTerm {
  const Matrix* observations = nullptr;  // (obs_dim x N) normalised like the rollout
  const Matrix* actions = nullptr;       // (action_dim x N) policy space
  double weight = 0;                     // lambda_k = lambda_0 * lambda_1^k
  double max_nlogp = 5;
  int per_minibatch = 0;
};

/// The clipped-surrogate update (Eqs. 10-11) over `rollout` with its returns and advantages,
/// plus the demo term when `demo` is given with a positive weight. Minibatches are drawn by a
/// permutation keyed by `seed`.
PpoStats ppo_update(const PpoSpec& spec, ActorCritic& model, const Rollout& rollout,
                    const RowVector& returns, const RowVector& advantages, std::uint64_t seed,
                    const DemoTerm* demo = nullptr);

/// Multiply-adds of one update of `epochs` over `samples`, for GFLOP/s reporting: forward and
/// backward of actor and critic (2 flops per multiply-add, backward twice the forward).
double ppo_update_flops(const ActorCritic& model, int samples, int epochs);

}  // namespace usv::rl

#pragma once
/// @file sac.hpp
/// Soft actor-critic (Haarnoja et al. 2018, "Soft Actor-Critic Algorithms and Applications"):
/// the hyperparameters, the structure-of-arrays replay buffer, the tanh-squashed Gaussian actor,
/// twin Q critics with Polyak-averaged targets, automatic entropy tuning, and one gradient step.
/// Defaults follow CleanRL's sac_continuous_action.py and SB3's SAC, adapted to a vectorised env
/// (docs/learner.md#sac). Everything is float, the networks are the PPO code's Mlp and Adam, and
/// every random draw is a counter-based Rng keyed by the seed, so a run is bitwise the same for
/// any thread count.

#include "usvrl/nn/adam.hpp"
#include "usvrl/nn/mlp.hpp"
#include "usvrl/ppo/ppo.hpp"

#include "usv/env_spec.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

/// Hyperparameters; sac_default_profile() is scenarios/sac/default.toml.
struct SacSpec {
  std::string profile = "default";
  std::vector<int> hidden = {128, 128};  // of the actor and of each critic
  double gamma = 0.99;
  double tau = 0.005;  // Polyak factor of the target critics, every gradient step
  int batch_size = 256;
  long long buffer_size = 300000;    // transitions; the oldest is overwritten when full
  long long learning_starts = 5000;  // env steps of uniform random actions before any update
  int updates_per_step = 12;         // gradient steps after each step of all the worlds
  double actor_learning_rate = 3e-4;
  double critic_learning_rate = 1e-3;
  double alpha_learning_rate = 1e-3;
  double initial_alpha = 1.0;                // CleanRL's and SB3's log alpha = 0
  bool autotune = true;                      // false: alpha stays initial_alpha
  double target_entropy = -2;                // -|A|
  double log_std_min = -5, log_std_max = 2;  // the tanh-rescaled log-std range (CleanRL)
};

/// The shipped defaults (scenarios/sac/default.toml).
SacSpec sac_default_profile();

/// Reads a SAC profile file; InputError names the file, line and key of anything wrong.
SacSpec load_sac_profile_file(const std::string& path);

/// "default" names scenarios/sac/default.toml; anything with a '/' or ending in ".toml" is a
/// path.
std::string resolve_sac_profile_path(const std::string& name_or_path);

// The env action of a squashed action a in [-1, 1]^2 is policy_to_env_action's (env_spec.hpp).
// Its Jacobian, diag(kPolicyActionScale), enters the log-prob, so the entropy and target_entropy
// are measured in env-action units, as CleanRL's action_scale is.
/// Added inside the log of the tanh correction, as in CleanRL and SB3.
inline constexpr float kSquashEpsilon = 1e-6f;

/// Transitions in preallocated columns (structure of arrays), a ring of `capacity`: add() and
/// sample() never allocate. `next_observations` is the observation after the action, which at
/// an episode end is the env's final_observations(); `terminal` is set for a goal or collision
/// only (a truncation is not terminal, so its target bootstraps).
struct ReplayBuffer {
  Matrix observations;       // (obs_dim x capacity)
  Matrix actions;            // (action_dim x capacity) squashed, in [-1, 1]
  RowVector rewards;         // (capacity)
  Matrix next_observations;  // (obs_dim x capacity)
  RowVector terminal;        // (capacity) 1 where the episode terminated, else 0
  long long capacity = 0;
  long long size = 0;  // filled columns, <= capacity
  long long next = 0;  // column the next add() writes

  ReplayBuffer(int obs_dim, int action_dim, long long capacity);
  /// Appends one transition, overwriting the oldest when full.
  void add(const float* observation, const float* action, float reward,
           const float* next_observation, bool terminated);
};

/// A minibatch gathered from the buffer into preallocated columns.
struct ReplaySample {
  Matrix observations, actions, next_observations;  // (dim x batch)
  RowVector rewards, terminal;                      // (batch)
  std::vector<long long> indices;                   // (batch) buffer columns drawn
  ReplaySample(int obs_dim, int action_dim, int batch);
};

/// Draws sample.indices.size() columns uniformly with replacement under the Rng key (seed,
/// gradient step), and gathers them. Precondition: buffer.size > 0.
void sample_replay(const ReplayBuffer& buffer, std::uint64_t seed, long long gradient_step,
                   ReplaySample& sample);

/// Reparameterised draws of the squashed Gaussian: the actor's output `head` [2m x n] holds the
/// mean rows, then the raw log-std rows, log_std = min + (max - min) (tanh(raw) + 1) / 2;
/// u = mean + exp(log_std) * noise, a = tanh(u), and
/// log pi(a) = sum_k [log N(u_k; mean_k, std_k) - log(scale_k (1 - a_k^2) + kSquashEpsilon)],
/// the density of the env action scale * a + offset.
struct SquashedSample {
  Matrix log_std;      // (m x n)
  Matrix action;       // (m x n) a = tanh(u)
  RowVector log_prob;  // (n)
};
void squashed_gaussian_sample(const SacSpec& spec, const Matrix& head, const Matrix& noise,
                              SquashedSample& out);
/// The gradient with respect to `head` [2m x n] of sum_b [logp_weight log pi_b + sum_k
/// action_gradient(k, b) a(k, b)], through the reparameterisation (noise fixed); `out` is the
/// squashed_gaussian_sample of the same head and noise.
void squashed_gaussian_backward(const SacSpec& spec, const Matrix& head, const Matrix& noise,
                                const SquashedSample& out, const Matrix& action_gradient,
                                float logp_weight, Matrix& head_gradient);

/// The soft Bellman target y = r + gamma (1 - terminal) (min(q1', q2') - alpha logp'), all (n).
using ConstRow = Eigen::Ref<const RowVector>;
void sac_critic_targets(const ConstRow& rewards, const ConstRow& terminal, const ConstRow& next_q1,
                        const ConstRow& next_q2, const ConstRow& next_log_prob, double gamma,
                        double alpha, RowVector& targets);

/// Polyak averaging: target <- tau * source + (1 - tau) * target.
void soft_update(const Vector& source, double tau, Vector& target);

/// d/d(log alpha) of CleanRL's temperature loss -alpha * mean(log pi + target_entropy): negative
/// (alpha grows) while the entropy -mean(log pi) is below the target.
double alpha_loss_gradient(const RowVector& log_prob, double target_entropy, double alpha);

/// The learner: actor obs -> hidden -> 2m (mean and raw log-std), critics concat(obs, a) ->
/// hidden -> 1 with their targets, four Adam states and log alpha.
struct SacModel {
  Mlp<float> actor;
  Mlp<float> q1, q2, q1_target, q2_target;
  Adam<float> actor_optimiser, q1_optimiser, q2_optimiser, alpha_optimiser;
  Vector log_alpha;  // (1)
  int action_dim = 2;

  /// He-uniform networks keyed by `seed` (actor output scaled by 0.01), targets equal to the
  /// critics, alpha = spec.initial_alpha.
  SacModel(int obs_dim, int action_dim, const SacSpec& spec, std::uint64_t seed);
  double alpha() const { return std::exp(static_cast<double>(log_alpha[0])); }
};

/// What a gradient step did.
struct SacStats {
  double critic_loss = 0;  // mean (q1 - y)^2 + mean (q2 - y)^2
  double actor_loss = 0;   // mean (alpha log pi - min(q1, q2))
  double entropy = 0;      // -mean log pi of the actor's fresh samples
  double alpha = 0;        // after the step
  double mean_q = 0;       // mean of q1 on the batch
};

/// Buffers of one gradient step, sized once for a batch, so an update allocates none of them.
struct SacWorkspace {
  ReplaySample sample;
  Matrix noise, obs_action, head, head_gradient, action_gradient;
  Matrix q_gradient[2], input_gradient[2];  // per critic
  RowVector targets;
  Vector alpha_gradient;  // (1)
  SquashedSample squashed;
  SacWorkspace(int obs_dim, int action_dim, int batch);
};

/// One gradient step (number `gradient_step`, the Rng key of its draws): critics on the soft
/// Bellman target, the actor on alpha log pi - min Q of fresh reparameterised actions, alpha
/// on the entropy gap (when autotuning), then the targets by Polyak averaging. The twin critics
/// run on up to two threads, each whole on one, so the result does not depend on `threads`.
SacStats sac_update(const SacSpec& spec, SacModel& model, const ReplayBuffer& buffer,
                    std::uint64_t seed, long long gradient_step, SacWorkspace& work,
                    int threads = 1);

/// Rng keys of the learner's draws: world = kSacLearnerKey + purpose, episode and step = the
/// gradient step's high and low 32 bits; exploration uses (world index, 0, vector step) and
/// network initialisation kSacLearnerKey + 8 + network.
inline constexpr std::uint32_t kSacLearnerKey = 0xFFFFFF00u;
enum class SacDraw : std::uint32_t { kIndices = 0, kNextNoise = 1, kActorNoise = 2 };

}  // namespace usv::rl

#pragma once
/// @file sac_trainer.hpp
/// Off-policy training with SAC: every world of a BatchEnv takes one step, the transitions go to
/// the replay buffer, then `updates_per_step` gradient steps run; curriculum phases keep the
/// networks, optimisers, alpha and the buffer. Metrics rows have the shared columns
/// (train/metrics.hpp).

#include "usvrl/policy/policy_file.hpp"
#include "usvrl/sac/sac.hpp"
#include "usvrl/train/collector.hpp"
#include "usvrl/train/metrics.hpp"

#include "usv/env.hpp"

#include <cstdint>
#include <functional>
#include <string>

namespace usv::rl {

struct SacTrainSpec {
  SacSpec sac = sac_default_profile();
  int worlds = 30;  // lockstep worlds: one vector step adds this many transitions
  long long total_steps = 100000;
  std::uint64_t seed = 1;
  int threads = 2;
  /// Threads of a gradient step (the twin critics side by side, bitwise the same for 1 or 2).
  /// 1: on the shared 2-core machine two were 3.7 times slower (OpenMP spin-waiting on busy
  /// cores; docs/learner.md#sac), so `threads` goes to the env only.
  int learner_threads = 1;
  /// Env steps between metrics rows (rounded up to whole vector steps): PPO's 3,000 per update.
  long long report_every = 3000;
};

/// One row of metrics.csv: the episodes since the last row and the means of its gradient steps.
struct SacMetrics : EpisodeMetrics {
  SacStats sac;            // actor_loss, critic_loss, entropy: means over the row's steps
  int gradient_steps = 0;  // in this row
};

class SacTrainer {
 public:
  /// Starts phase 0 on `scenario`: fresh networks, an empty buffer.
  SacTrainer(const ScenarioSpec& scenario, const SacTrainSpec& spec);
  /// Moves to curriculum phase `phase` on `scenario` (same observation size): the worlds start
  /// fresh episodes keyed by (seed, phase); everything learned, and the buffer, carry over.
  void begin_phase(int phase, const ScenarioSpec& scenario, long long total_steps);
  /// Trains until total_steps env steps in all, calling `on_report` every report_every steps and
  /// at the end.
  void run(const std::function<void(const SacMetrics&)>& on_report);

  const SacModel& model() const { return model_; }
  const ReplayBuffer& buffer() const { return buffer_; }
  long long steps() const { return steps_; }
  long long gradient_steps() const { return gradient_steps_; }
  int reports() const { return reports_; }
  int phase() const { return phase_; }
  /// The most recent gradient step's statistics (alpha and mean Q for the progress line).
  const SacStats& last_stats() const { return last_; }

 private:
  /// One step of every world: actions, env step, transitions into the buffer, episode metrics.
  void collect_step(SacMetrics& metrics);
  SacTrainSpec spec_;
  Collector collector_;
  SacModel model_;
  Mlp<float> behaviour_;  // the actor's copy for the W-column rollout forward
  ReplayBuffer buffer_;
  SacWorkspace work_;
  Matrix obs_;              // (obs_dim x worlds) observations the next actions see
  Matrix noise_, actions_;  // (2 x worlds) the draws and the squashed actions
  SquashedSample squashed_;
  long long steps_ = 0, vector_steps_ = 0, gradient_steps_ = 0;
  int reports_ = 0, phase_ = 0;
  SacStats last_;
  double wall_offset_ = 0;
};

/// The deployable actor of `model`: the mean rows of the actor's output layer with a tanh
/// output, so Policy::act computes the squashed mean tanh(mean), mapped by kPolicyActionScale and
/// kPolicyActionOffset; log_std holds log_std_max-bounded values of the head's bias, for
/// information only (SAC's std depends on the state). No observation normalisation.
Policy sac_policy_from_model(const SacModel& model, const SacSpec& spec,
                             const std::string& scenario_name, const std::string& layout = "");

/// A metrics.csv row of SAC: actor_loss as policy_loss, critic_loss as value_loss, the entropy
/// estimate; approx_kl, clip_fraction, demo_loss and demo_weight are 0.
std::string metrics_row(const SacMetrics& m);

}  // namespace usv::rl

#pragma once
/// @file metrics.hpp
/// The rows of metrics.csv that both trainers write: the episodes that ended since the last row
/// (counts, outcome rates, reward terms) and the learner's columns, which PPO and SAC fill from
/// their own statistics (ppo/trainer.hpp, sac/sac_trainer.hpp;
/// docs/learner.md#outputs-and-checkpoints).

#include "usv/env.hpp"

#include <string>

namespace usv::rl {

/// What a row says about the env: episodes that ended since the last row, and the clock.
struct EpisodeMetrics {
  int phase = 0;  // curriculum phase
  long long env_steps = 0;
  double wall_seconds = 0;
  int episodes = 0;  // episodes that ended since the last row
  double mean_return = 0;
  double success_rate = 0, collision_rate = 0, lost_rate = 0;
  double diverged_rate = 0;            // Outcome::kDiverged; the last column of a row
  double terms[kNumRewardTerms] = {};  // mean per episode
  double steps_per_second = 0;

  /// Counts a finished episode into the sums that the row later divides by `episodes`.
  void add_episode(const EpisodeRecord& e) {
    ++episodes;
    mean_return += e.episode_return;
    success_rate += e.outcome == Outcome::kSuccess;
    collision_rate += e.outcome == Outcome::kCollision;
    lost_rate += e.outcome == Outcome::kLost;
    diverged_rate += e.outcome == Outcome::kDiverged;
    for (int k = 0; k < kNumRewardTerms; ++k) terms[k] += e.terms[k];
  }
  /// Adds another batch of worlds' sums of add_episode (a shard's): shards merged one after
  /// another in a fixed order give the same row on every rank.
  void merge(const EpisodeMetrics& o) {
    episodes += o.episodes;
    mean_return += o.mean_return;
    success_rate += o.success_rate;
    collision_rate += o.collision_rate;
    lost_rate += o.lost_rate;
    diverged_rate += o.diverged_rate;
    for (int k = 0; k < kNumRewardTerms; ++k) terms[k] += o.terms[k];
  }
  /// Turns the sums of add_episode into means per episode (nothing when none ended).
  void average_episodes() {
    if (episodes == 0) return;
    mean_return /= episodes;
    success_rate /= episodes;
    collision_rate /= episodes;
    lost_rate /= episodes;
    diverged_rate /= episodes;
    for (double& term : terms) term /= episodes;
  }
};

/// The learner's columns of a row; a learner leaves the ones it has no value for at 0.
struct LearnerColumns {
  double policy_loss = 0, value_loss = 0, approx_kl = 0, clip_fraction = 0, entropy = 0;
  double demo_loss = 0, demo_weight = 0;
};

/// The CSV header of metrics.csv, and one row.
std::string metrics_header();
std::string metrics_row(const EpisodeMetrics& m, const LearnerColumns& learner);

}  // namespace usv::rl

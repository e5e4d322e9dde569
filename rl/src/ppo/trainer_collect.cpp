// The rollout of an update (usvrl/ppo/trainer.hpp): this rank's worlds stepped under the current
// policy, one rollout per shard, normaliser statistics and episode rows combined over all shards
// in shard order (docs/distributed.md).
#include "usvrl/ppo/trainer.hpp"

#include <chrono>
#include <cmath>
#include <cstring>

namespace usv::rl {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The trace's sums over the step's raw observations (divided by the samples after the rollout).
void trace_observations(const Matrix& obs, ObservationTrace& seen) {
  const int D = static_cast<int>(obs.rows());
  for (int w = 0; w < obs.cols(); ++w) {
    seen.goal_distance_mean += obs(kObsGoalDistance, w);
    seen.goal_distance_max = std::max<double>(seen.goal_distance_max, obs(kObsGoalDistance, w));
    seen.surge_mean += obs(kObsSurge, w);
    seen.nearest_range_mean += obs.col(w).tail(D - kObsLidar).minCoeff();
  }
}

}  // namespace

void Trainer::update_normalizer(const Matrix& raw) {
  ObservationNormalizer& norm = model_.obs_norm;
  if (!norm.enabled) return;
  const int L = static_cast<int>(shards_.size()), D = obs_dim_;
  // a shard's moments as count, mean, variance: 2 D + 1 doubles
  const std::size_t row = 2 * static_cast<std::size_t>(D) + 1;
  std::vector<double> local(row * L), all(row * spec_.ppo.shards);
  for (int j = 0; j < L; ++j) {
    const ObservationNormalizer::Moments m =
        ObservationNormalizer::moments(raw.middleCols(j * shard_worlds_, shard_worlds_));
    double* at = local.data() + row * j;
    at[0] = m.count;
    std::memcpy(at + 1, m.mean.data(), D * sizeof(double));
    std::memcpy(at + 1 + D, m.variance.data(), D * sizeof(double));
  }
  if (ranks() > 1) {
    spec_.comm->allgather(local.data(), local.size(), all.data());
  } else {
    all = local;
  }
  for (int s = 0; s < spec_.ppo.shards; ++s) {
    const double* at = all.data() + row * s;
    ObservationNormalizer::Moments m;
    m.count = at[0];
    m.mean = Eigen::Map<const Eigen::VectorXd>(at + 1, D);
    m.variance = Eigen::Map<const Eigen::VectorXd>(at + 1 + D, D);
    norm.merge(m);
  }
}

void Trainer::gather_episodes(UpdateMetrics& metrics) {
  std::vector<EpisodeMetrics> local, all(static_cast<std::size_t>(spec_.ppo.shards));
  for (const Shard& s : shards_) local.push_back(s.episodes);
  if (ranks() > 1) {
    spec_.comm->allgather(local.data(), local.size(), all.data());
  } else {
    all = local;
  }
  EpisodeMetrics combined = all[0];
  for (std::size_t s = 1; s < all.size(); ++s) combined.merge(all[s]);
  static_cast<EpisodeMetrics&>(metrics) = combined;
}

void Trainer::act(int t, const Matrix& obs, const Matrix& noise, Matrix& mean, Matrix& actions,
                  UpdateMetrics& metrics) {
  const int Ws = shard_worlds_;
  for (int j = 0; j < static_cast<int>(shards_.size()); ++j) {
    Rollout& r = shards_[j].rollout;
    r.observations.middleCols(t * Ws, Ws) = obs.middleCols(j * Ws, Ws);
    const auto inferred = Clock::now();
    inference_.run(model_.actor, obs.middleCols(j * Ws, Ws), mean, spec_.threads);
    metrics.times.inference_seconds += seconds_since(inferred);
    for (int w = 0; w < Ws; ++w) {
      for (int k = 0; k < kActionDim; ++k) {
        const float a = mean(k, w) + std::exp(model_.log_std[k]) * noise(k, j * Ws + w);
        r.actions(k, t * Ws + w) = a;
        actions(k, j * Ws + w) = a;
      }
    }
  }
}

void Trainer::record_step(int t, Matrix& final_obs, Matrix& values) {
  const BatchEnv& env = collector_.env();
  const int W = collector_.worlds(), D = obs_dim_, Ws = shard_worlds_;
  bool truncated = false;
  for (int w = 0; w < W; ++w) truncated |= env.truncated()[w] != 0;
  if (truncated && spec_.ppo.bootstrap_truncation) {
    final_obs = Eigen::Map<const Matrix>(env.final_observations(), D, W);
    model_.obs_norm.apply(final_obs);
  }
  for (int j = 0; j < static_cast<int>(shards_.size()); ++j) {
    Rollout& r = shards_[j].rollout;
    bool any_truncated = false;
    for (int w = 0; w < Ws; ++w) {
      const int i = t * Ws + w, e = j * Ws + w;
      r.rewards[i] = env.rewards()[e];
      r.terminated[i] = env.terminated()[e];
      r.truncated[i] = env.truncated()[e];
      any_truncated |= env.truncated()[e] != 0;
    }
    if (any_truncated && spec_.ppo.bootstrap_truncation) {
      inference_.run(model_.critic, final_obs.middleCols(j * Ws, Ws), values, spec_.threads);
      for (int w = 0; w < Ws; ++w) r.truncation_values[t * Ws + w] = values(0, w);
    }
  }
}

void Trainer::value_rollouts(Matrix& obs, Matrix& values,
                             const std::vector<EpisodeMetrics>& episodes, UpdateMetrics& metrics) {
  const BatchEnv& env = collector_.env();
  const int W = collector_.worlds(), D = obs_dim_, Ws = shard_worlds_;
  obs = Eigen::Map<const Matrix>(env.observations(), D, W);
  model_.obs_norm.apply(obs);
  const auto valued = Clock::now();
  for (int j = 0; j < static_cast<int>(shards_.size()); ++j) {
    Rollout& r = shards_[j].rollout;
    inference_.run(model_.critic, obs.middleCols(j * Ws, Ws), values, spec_.threads);
    r.last_values = values.row(0);
    inference_.run(model_.critic, r.observations, values, spec_.threads);
    r.values = values.row(0);
    shards_[j].episodes = episodes[j];
  }
  metrics.times.inference_seconds += seconds_since(valued);
}

void Trainer::collect(UpdateMetrics& metrics) {
  const BatchEnv& env = collector_.env();
  const int W = collector_.worlds(), D = obs_dim_, Ws = shard_worlds_;
  const int L = static_cast<int>(shards_.size());
  Matrix obs(D, W), final_obs(D, W), noise, mean, values, actions(kActionDim, W);
  std::vector<EpisodeMetrics> episodes(static_cast<std::size_t>(L));
  ObservationTrace& seen = metrics.observations;
  for (int t = 0; t < spec_.rollout_steps; ++t) {
    obs = Eigen::Map<const Matrix>(env.observations(), D, W);
    if (spec_.trace) trace_observations(obs, seen);
    if (labeller_) {
      const auto labelled = Clock::now();
      label_states(obs);
      metrics.times.label_seconds += seconds_since(labelled);
    }
    update_normalizer(obs);
    model_.obs_norm.apply(obs);
    // exploration noise keyed by (seed, global world, update, step): the same for any threads
    // and ranks
    collector_.normals(spec_.seed, static_cast<std::uint32_t>(updates_),
                       static_cast<std::uint32_t>(t), noise);
    act(t, obs, noise, mean, actions, metrics);
    const auto stepped = Clock::now();
    collector_.step(actions.data(), episodes.data(), Ws);
    metrics.times.env_seconds += seconds_since(stepped);
    record_step(t, final_obs, values);
  }
  value_rollouts(obs, values, episodes, metrics);
  gather_episodes(metrics);
  metrics.average_episodes();
  const double samples = static_cast<double>(W) * spec_.rollout_steps;
  seen.goal_distance_mean /= samples;
  seen.surge_mean /= samples;
  seen.nearest_range_mean /= samples;
}

}  // namespace usv::rl

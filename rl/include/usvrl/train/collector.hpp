#pragma once
/// @file collector.hpp
/// What the PPO and SAC trainers share about the env: its set-up for a curriculum phase, the
/// exploration draws keyed by (seed, world, a, b) so a run is bitwise the same for any thread
/// count, and one step of every world from policy-space actions with the episodes that ended
/// counted into the row's metrics (docs/learner.md).

#include "usvrl/train/metrics.hpp"

#include "usv/env.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <vector>

namespace usv::rl {

/// Env seed of a phase's worlds: phase p restarted at update k draws its episodes from
/// seed + 2^40 p + 2^20 k, so a fresh run's first phase keeps the plain seed, and a resumed or
/// later phase gets episodes of its own.
std::uint64_t phase_world_seed(std::uint64_t seed, int phase, int update = 0);

class Collector {
 public:
  /// `worlds` worlds, the global worlds [first_world, first_world + worlds) of a run whose worlds
  /// are spread over ranks: every RNG key (episodes, exploration) names the global world.
  Collector(const ScenarioSpec& scenario, int worlds, int threads, std::uint64_t env_seed,
            std::uint32_t first_world = 0);
  /// Fresh worlds of `scenario` (a new phase or a resume) from `env_seed`; refuses a scenario
  /// whose observation size differs from the policy's.
  void restart(const ScenarioSpec& scenario, std::uint64_t env_seed);

  /// out(k, w) = a standard normal (uniform in [-1, 1]) draw of world w's Rng keyed by
  /// (seed, first_world + w, a, b) in the policy stream, k = 0, 1 in that order; out is (kActionDim
  /// x worlds).
  void normals(std::uint64_t seed, std::uint32_t a, std::uint32_t b, Eigen::MatrixXf& out) const;
  void uniforms(std::uint64_t seed, std::uint32_t a, std::uint32_t b, Eigen::MatrixXf& out) const;

  /// Maps `policy_actions` (kActionDim x worlds, column-major, in [-1, 1]) to the env's
  /// (policy_to_env_action), steps every world, and counts the episodes that ended into
  /// `metrics`. The env's rewards, flags and final observations then describe this step.
  void step(const float* policy_actions, EpisodeMetrics& metrics);
  /// The same, counting world w's episodes into metrics[w / block_worlds] (one row per shard).
  void step(const float* policy_actions, EpisodeMetrics* metrics, int block_worlds);

  const BatchEnv& env() const { return env_; }
  int obs_dim() const { return env_.obs_dim(); }
  int worlds() const { return worlds_; }

 private:
  int worlds_, threads_;
  std::uint32_t first_world_;
  BatchEnv env_;
  std::vector<float> env_actions_;  // (worlds x kActionDim) push, turn
};

}  // namespace usv::rl

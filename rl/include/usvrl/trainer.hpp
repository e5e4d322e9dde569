#pragma once
/// @file trainer.hpp
/// On-policy training: batched rollouts from a BatchEnv, PPO updates, per-update metrics.

#include "usvrl/demos.hpp"
#include "usvrl/ppo.hpp"

#include "usv/env.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace usv::rl {

struct TrainSpec {
  PpoSpec ppo = paper_profile();
  int worlds = 15;          // lockstep worlds; worlds x rollout_steps samples per update
  int rollout_steps = 200;  // 15 x 200 = 3,000: the paper's update_timestep (Table 3)
  long long total_steps = 100000;
  std::uint64_t seed = 1;
  double initial_std = 0.5;  // of the Gaussian policy
  bool learn_std = true;     // the paper keeps it fixed (PPO-PyTorch action_std)
  int threads = 2;
  /// Demonstrations mixed into every batch (the paper's mode, Sec. 3.2): a fraction rho of each
  /// update's samples are demo transitions, entering the clipped surrogate as ordinary samples
  /// scored under the old policy. rho = 0 is plain PPO, bitwise.
  const DemoSet* demos = nullptr;
  double demo_fraction = 0.0;
};

/// One row of metrics.csv.
struct UpdateMetrics {
  long long env_steps = 0;
  double wall_seconds = 0;
  int episodes = 0;  // episodes that ended during the rollout
  double mean_return = 0;
  double success_rate = 0, collision_rate = 0, lost_rate = 0;
  double terms[kNumRewardTerms] = {};  // mean per episode
  PpoStats ppo;
  double steps_per_second = 0;
};

/// The policy's environment action: push = (a0 + 1) / 2 and turn = a1 from the tanh-scaled mean
/// plus Gaussian noise, clipped by the environment.
inline void to_env_action(const float* raw, float* env_action) {
  env_action[0] = 0.5f * (raw[0] + 1.0f);
  env_action[1] = raw[1];
}

class Trainer {
 public:
  Trainer(const ScenarioSpec& scenario, const TrainSpec& spec);
  /// Runs until total_steps, calling `on_update` after every update.
  void run(const std::function<void(const UpdateMetrics&)>& on_update);
  const ActorCritic& model() const { return model_; }
  ActorCritic& model() { return model_; }

 private:
  void collect(UpdateMetrics& metrics);
  /// Appends the next demo transitions (whole episodes, cycling through the set) to the batch.
  void mix_demos(Rollout& batch, RowVector& returns, RowVector& advantages);
  std::size_t next_demo_ = 0;
  TrainSpec spec_;
  BatchEnv env_;
  ActorCritic model_;
  Rollout rollout_;
  long long steps_ = 0;
  int updates_ = 0;
};

/// The CSV header of metrics.csv, and one row.
std::string metrics_header();
std::string metrics_row(const UpdateMetrics& m);

}  // namespace usv::rl

#pragma once
/// @file evaluate.hpp
/// Deterministic evaluation of a policy file: one episode per world, all worlds in lockstep,
/// counted by outcome. A world's episode is a pure function of (scenario, policy, seed, world),
/// so the result does not depend on the thread count or on how the worlds are chunked.

#include "usvrl/policy_file.hpp"
#include "usvrl/statistics.hpp"

#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

struct EvalResult {
  std::string scenario;  // the evaluated scenario's name
  int episodes = 0;
  int success = 0, collision = 0, lost = 0;  // success + collision + lost == episodes
  double mean_return = 0;                    // over the episodes
  double mean_steps = 0;
  Interval success_ci, collision_ci, lost_ci;  // 95 % Wilson intervals of the three rates
  MeanInterval time_to_goal_s;  // [s] over the successful episodes, with its 95 % t interval
  std::int64_t policy_parameters = 0;
};

/// Runs `episodes` worlds (global indices 0..episodes-1 of EnvConfig seed `seed`) of `scenario`
/// with the policy's deterministic action until each has finished its first episode; counts
/// that episode's outcome (lost: the step limit). At most `chunk_worlds` worlds share one
/// BatchEnv. Throws InputError if the policy's obs_dim is not the scenario's, naming `source`.
/// What one evaluated episode did, for trajectory pictures (Fig. 16).
struct EpisodeTrace {
  int world = 0;
  Outcome outcome = Outcome::kNone;
  std::vector<float> x, y;  // [m] the hull before every action, the start first
  float goal_x = 0, goal_y = 0;
  std::vector<float> obstacle_x, obstacle_y, obstacle_yaw;  // [m], [rad] at the episode's start
};

/// With `traces`, the first `traced_episodes` worlds are also recorded there, in world order.
EvalResult evaluate_policy(const ScenarioSpec& scenario, const Policy& policy, int episodes,
                           std::uint64_t seed, int threads, int chunk_worlds = 4096,
                           const std::string& source = "policy", int traced_episodes = 0,
                           std::vector<EpisodeTrace>* traces = nullptr);

}  // namespace usv::rl

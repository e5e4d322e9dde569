// Policy evaluation (usv eval): first episodes of independent worlds, counted by outcome.
#include "usvrl/evaluate.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <vector>

namespace usv::rl {

EvalResult evaluate_policy(const ScenarioSpec& scenario, const Policy& policy, int episodes,
                           std::uint64_t seed, int threads, int chunk_worlds,
                           const std::string& source, int traced_episodes,
                           std::vector<EpisodeTrace>* traces) {
  if (episodes < 1) throw InputError("evaluate: episodes: must be at least 1");
  if (chunk_worlds < 1) throw InputError("evaluate: chunk_worlds: must be at least 1");
  const int traced = traces != nullptr ? std::clamp(traced_episodes, 0, episodes) : 0;
  if (traces != nullptr) traces->assign(traced, EpisodeTrace{});
  EvalResult result;
  result.scenario = scenario.name;
  result.episodes = episodes;
  result.policy_parameters = policy.parameter_count();
  // per global world, summed in world order at the end so the means do not depend on chunking
  std::vector<double> returns(episodes), steps(episodes);
  std::vector<std::uint8_t> succeeded(episodes, 0);
  for (int first = 0; first < episodes; first += chunk_worlds) {
    const int n = std::min(chunk_worlds, episodes - first);
    EnvConfig config;
    config.num_worlds = n;
    config.num_threads = threads;
    config.seed = seed;
    config.first_world = static_cast<std::uint32_t>(first);  // global world indices
    BatchEnv env(scenario, config);
    if (env.obs_dim() != policy.obs_dim()) {
      throw InputError(source + ": obs_dim: " + std::to_string(policy.obs_dim()) +
                       " does not match scenario '" + scenario.name + "' observation size " +
                       std::to_string(env.obs_dim()));
    }
    env.reset();
    const int d = env.obs_dim();
    const int m = env.num_obstacles();
    for (int w = 0; w < n && first + w < traced; ++w) {
      EpisodeTrace& t = (*traces)[first + w];
      t.world = first + w;
      t.goal_x = env.goal_x()[w];
      t.goal_y = env.goal_y()[w];
      t.obstacle_x.assign(env.obstacle_x() + w * m, env.obstacle_x() + (w + 1) * m);
      t.obstacle_y.assign(env.obstacle_y() + w * m, env.obstacle_y() + (w + 1) * m);
      t.obstacle_yaw.assign(env.obstacle_yaw() + w * m, env.obstacle_yaw() + (w + 1) * m);
    }
    std::vector<float> actions(static_cast<std::size_t>(n) * 2, 0.0f);
    std::vector<float> active_obs(static_cast<std::size_t>(n) * d), active_actions(2 * n);
    std::vector<int> active(n);
    std::vector<std::uint8_t> done(n, 0);
    int remaining = n;
    while (remaining > 0) {
      // only unfinished worlds run the actor (each action depends on its own observation
      // alone, so this changes no result); finished worlds keep stepping with action (0, 0)
      // and their later episodes are ignored
      int k = 0;
      for (int w = 0; w < n; ++w) {
        if (done[w]) continue;
        std::copy_n(env.observations() + static_cast<std::size_t>(w) * d, d,
                    active_obs.data() + static_cast<std::size_t>(k) * d);
        active[k++] = w;
      }
      policy.act(active_obs.data(), k, active_actions.data(), threads);
      for (int i = 0; i < k; ++i) {
        actions[2 * active[i]] = active_actions[2 * i];
        actions[2 * active[i] + 1] = active_actions[2 * i + 1];
      }
      for (int w = 0; w < n && first + w < traced; ++w) {
        if (done[w]) continue;
        (*traces)[first + w].x.push_back(static_cast<float>(env.state().hull_x[w]));
        (*traces)[first + w].y.push_back(static_cast<float>(env.state().hull_y[w]));
      }
      env.step(actions.data());
      for (int w = 0; w < n; ++w) {
        if (done[w] || !(env.terminated()[w] || env.truncated()[w])) continue;
        const EpisodeRecord& e = env.episode_records()[w];
        done[w] = 1;
        actions[2 * w] = actions[2 * w + 1] = 0.0f;
        --remaining;
        result.success += e.outcome == Outcome::kSuccess;
        result.collision += e.outcome == Outcome::kCollision;
        // the step limit, and anything the env did not classify, is lost
        result.lost += e.outcome != Outcome::kSuccess && e.outcome != Outcome::kCollision;
        returns[first + w] = e.episode_return;
        steps[first + w] = e.length;
        succeeded[first + w] = e.outcome == Outcome::kSuccess;
        if (first + w < traced) (*traces)[first + w].outcome = e.outcome;
      }
    }
  }
  double return_sum = 0, step_sum = 0;
  for (int w = 0; w < episodes; ++w) {
    return_sum += returns[w];
    step_sum += steps[w];
  }
  result.mean_return = return_sum / episodes;
  result.mean_steps = step_sum / episodes;
  result.success_ci = wilson_interval(result.success, episodes);
  result.collision_ci = wilson_interval(result.collision, episodes);
  result.lost_ci = wilson_interval(result.lost, episodes);
  const double action_period = scenario.step.physics_dt * scenario.step.substeps;
  std::vector<double> times;
  for (int w = 0; w < episodes; ++w) {
    if (succeeded[w]) times.push_back(steps[w] * action_period);
  }
  result.time_to_goal_s = mean_interval(times);
  return result;
}

}  // namespace usv::rl

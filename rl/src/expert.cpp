// A scripted expert standing in for the paper's human operator (Sec. 3.2): it knows the goal and
// every obstacle's true position, and steers along an attractive-repulsive potential field with
// the same actuators and the same 0.1 s action period as a policy.
#include "usvrl/demos.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::rl {
namespace {

constexpr double kInfluence = 3.0;  // [m] obstacles farther than this are ignored
constexpr double kRepulsion = 1.5;  // [-] gain of the repulsive field
constexpr double kTurnGain = 2.0;   // [1/rad] turn command per heading error
constexpr double kSidestep = 0.5;   // [rad] rotation of the repulsion so the field goes around

struct ExpertAction {
  float push, turn;
};

ExpertAction expert_action(const BatchEnv& env, const std::vector<double>& radius, int w) {
  const State& s = env.state();
  const double x = s.hull_x[w], y = s.hull_y[w], psi = s.hull_psi[w];
  double gx = env.goal_x()[w] - x, gy = env.goal_y()[w] - y;
  const double goal = std::hypot(gx, gy);
  double vx = gx / goal, vy = gy / goal;
  const int n = env.num_obstacles();
  for (int i = 0; i < n; ++i) {
    const double ox = env.obstacle_x()[w * n + i] - x, oy = env.obstacle_y()[w * n + i] - y;
    const double centre = std::hypot(ox, oy);
    const double gap = std::max(0.05, centre - radius[i] - 0.3);
    // only what lies ahead or abeam, and nearer than the goal, pushes the boat
    if (gap > kInfluence || ox * std::cos(psi) + oy * std::sin(psi) < -0.3 * centre ||
        centre > goal + radius[i]) {
      continue;
    }
    const double strength = kRepulsion * (1.0 / gap - 1.0 / kInfluence);
    const double ax = -ox / centre, ay = -oy / centre;
    vx += strength * (ax * std::cos(kSidestep) - ay * std::sin(kSidestep));
    vy += strength * (ax * std::sin(kSidestep) + ay * std::cos(kSidestep));
  }
  const double error = std::remainder(std::atan2(vy, vx) - psi, 2 * kPi);
  const float turn = static_cast<float>(std::clamp(kTurnGain * error, -1.0, 1.0));
  const float push = std::fabs(error) > 1.2 ? 0.35f : 0.9f;
  return ExpertAction{push, turn};
}

}  // namespace

DemoSet generate_expert_demos(const ScenarioSpec& scenario, int episodes, std::uint64_t seed,
                              bool successes_only, int worlds) {
  if (episodes < 1) throw InputError("demos: episodes must be at least 1");
  EnvConfig config;
  config.num_worlds = worlds;
  config.seed = seed;
  BatchEnv env(scenario, config);
  std::vector<double> radius;
  for (const ObstacleSpec& o : scenario.obstacles) {
    radius.push_back(o.kind == ObstacleKind::kReef ? 0.5 * std::hypot(o.length, o.width)
                                                   : o.radius);
  }
  DemoSet set;
  set.scenario = scenario.name;
  set.obs_dim = env.obs_dim();
  std::vector<DemoEpisode> current(worlds);
  std::vector<float> actions(2 * worlds);
  const long long step_limit =
      40LL * episodes * scenario.episode.max_steps / worlds + scenario.episode.max_steps;
  for (long long step = 0; step < step_limit; ++step) {
    for (int w = 0; w < worlds; ++w) {
      const ExpertAction a = expert_action(env, radius, w);
      actions[2 * w] = a.push;
      actions[2 * w + 1] = a.turn;
      DemoEpisode& e = current[w];
      const float* obs = env.observations() + static_cast<std::size_t>(w) * set.obs_dim;
      e.observations.insert(e.observations.end(), obs, obs + set.obs_dim);
      e.actions.push_back(2.0f * a.push - 1.0f);  // policy space (to_env_action's inverse)
      e.actions.push_back(a.turn);
    }
    env.step(actions.data());
    for (int w = 0; w < worlds; ++w) {
      DemoEpisode& e = current[w];
      const bool ended = env.terminated()[w] || env.truncated()[w];
      e.rewards.push_back(env.rewards()[w]);
      e.dones.push_back(ended ? 1 : 0);
      if (!ended) continue;
      const Outcome outcome = env.episode_records()[w].outcome;
      e.outcome = outcome == Outcome::kSuccess     ? DemoOutcome::kSuccess
                  : outcome == Outcome::kCollision ? DemoOutcome::kCollision
                                                   : DemoOutcome::kLost;
      e.seed = seed;
      e.world = static_cast<std::uint32_t>(w);
      e.episode = env.state().world_episode[w] - 1;
      if ((!successes_only || e.outcome == DemoOutcome::kSuccess) &&
          static_cast<int>(set.episodes.size()) < episodes) {
        set.episodes.push_back(std::move(e));
      }
      e = DemoEpisode{};
    }
    if (static_cast<int>(set.episodes.size()) >= episodes) break;
  }
  // episodes still running are incomplete and never stored (Sec. 3.2)
  if (static_cast<int>(set.episodes.size()) < episodes) {
    throw InputError("demos: the expert completed only " + std::to_string(set.episodes.size()) +
                     " of " + std::to_string(episodes) + " episodes in " + scenario.name);
  }
  return set;
}

}  // namespace usv::rl

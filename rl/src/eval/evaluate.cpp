// Evaluation (usv eval, usv sweep): first episodes of independent worlds, counted by outcome.
#include "usvrl/eval/evaluate.hpp"

#include "usvrl/policy/traffic_pilots.hpp"
#include "world_outcomes.hpp"

#include "usv/env.hpp"
#include "usv/env_spec.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace usv::rl {
namespace detail {
namespace {

EvalCell resolve(const EvalCell& cell, const ScenarioSpec& scenario) {
  if (cell.wave_level < -1 || cell.wave_level > 3) {
    throw InputError("evaluate: wave_level: " + std::to_string(cell.wave_level) +
                     " is not a wave level 0..3");
  }
  if (!std::isfinite(cell.noise_variance) || cell.noise_variance > 100.0) {
    throw InputError("evaluate: noise_variance: must be in [0, 100] m^2");
  }
  const int capacity = scenario.traffic ? scenario.traffic->capacity() : 0;
  if (cell.vessels < -1 || cell.vessels > capacity) {
    throw InputError("evaluate: vessels: " + std::to_string(cell.vessels) + " per world, but " +
                     scenario.source + "'s [traffic] draws at most " + std::to_string(capacity));
  }
  if (!(cell.latency == -1 || (cell.latency >= 0 && cell.latency <= kMaxObservationDelay))) {
    throw InputError("evaluate: latency: " + std::to_string(cell.latency) + " s is not in [0, " +
                     std::to_string(kMaxObservationDelay) + "] s");
  }
  if (!(cell.vessel_spread == -1 ||
        (cell.vessel_spread >= 0 && cell.vessel_spread <= kMaxVesselSpread))) {
    throw InputError("evaluate: vessel_spread: " + std::to_string(cell.vessel_spread) +
                     " is not in [0, " + std::to_string(kMaxVesselSpread) + "]");
  }
  EvalCell resolved = cell;
  if (cell.noise_variance < 0) resolved.noise_variance = scenario.lidar.noise_variance;
  if (cell.vessels < 0) resolved.vessels = capacity;
  return resolved;
}

// The chunk [first, first + n) of the grid's worlds: world g is episode g % episodes of cell
// g / episodes, keyed by its episode so that every cell meets the same draws.
EnvConfig chunk_config(const std::vector<EvalCell>& cells, const EvalSpec& spec, int first, int n) {
  EnvConfig config;
  config.num_worlds = n;
  config.num_threads = spec.threads;
  config.seed = spec.seed;
  config.world_key.resize(n);
  config.world_wave_level.resize(n);
  config.world_noise_variance.resize(n);
  config.world_traffic_limit.resize(n);
  config.world_observation_delay.resize(n);
  config.world_vessel_spread.resize(n);
  for (int w = 0; w < n; ++w) {
    const int g = first + w;
    const EvalCell& cell = cells[g / spec.episodes];
    config.world_key[w] = static_cast<std::uint32_t>(g % spec.episodes);
    config.world_wave_level[w] = cell.wave_level;
    config.world_noise_variance[w] = cell.noise_variance;
    config.world_traffic_limit[w] = cell.vessels;
    config.world_observation_delay[w] = cell.latency;
    config.world_vessel_spread[w] = cell.vessel_spread;
  }
  return config;
}

void start_trace(const BatchEnv& env, int w, int world, EpisodeTrace& t) {
  const int m = env.num_obstacles(), used = env.obstacle_counts()[w];
  t.world = world;
  t.goal_x = env.goal_x()[w];
  t.goal_y = env.goal_y()[w];
  t.obstacle_x.assign(env.obstacle_x() + w * m, env.obstacle_x() + w * m + used);
  t.obstacle_y.assign(env.obstacle_y() + w * m, env.obstacle_y() + w * m + used);
  t.obstacle_yaw.assign(env.obstacle_yaw() + w * m, env.obstacle_yaw() + w * m + used);
  BatchEnv::WorldLayout layout = env.layout(w);
  t.arena_width = layout.arena_width;
  t.arena_height = layout.arena_height;
  t.obstacles = std::move(layout.obstacles);
  const int vessels = env.max_traffic() > 0 ? env.traffic_counts()[w] : 0;
  t.vessel_x.assign(vessels, {});
  t.vessel_y.assign(vessels, {});
}

void trace_step(const BatchEnv& env, int w, EpisodeTrace& t) {
  t.x.push_back(static_cast<float>(env.state().hull_x[w]));
  t.y.push_back(static_cast<float>(env.state().hull_y[w]));
  const std::size_t first = static_cast<std::size_t>(w) * env.num_obstacles() +
                            (t.vessel_x.empty() ? 0 : env.traffic_first()[w]);
  for (std::size_t k = 0; k < t.vessel_x.size(); ++k) {
    t.vessel_x[k].push_back(env.obstacle_x()[first + k]);
    t.vessel_y[k].push_back(env.obstacle_y()[first + k]);
  }
}

// Runs every world of `env` (global worlds first..) to the end of its first episode, writing
// outcomes[w] and, for w < traced, traces[w].
void run_chunk(BatchEnv& env, Controller& controller, int first, EpisodeTrace* traces, int traced,
               WorldOutcome* outcomes) {
  const int n = env.num_worlds();
  env.reset();
  for (int w = 0; w < n; ++w) controller.begin_episode(env, w);
  for (int w = 0; w < traced; ++w) start_trace(env, w, first + w, traces[w]);
  std::vector<float> actions(static_cast<std::size_t>(n) * kActionDim, 0.0f),
      active_actions(static_cast<std::size_t>(n) * kActionDim);
  std::vector<int> active(n);
  std::vector<std::uint8_t> done(n, 0);
  int remaining = n;
  while (remaining > 0) {
    // only unfinished worlds ask the controller (each action depends on its own world alone,
    // so this changes no result); finished worlds drift with action (0, 0) and their later
    // episodes are ignored
    int k = 0;
    for (int w = 0; w < n; ++w) {
      if (!done[w]) active[k++] = w;
    }
    controller.act(env, active.data(), k, active_actions.data());
    for (int i = 0; i < k; ++i) {
      for (int a = 0; a < kActionDim; ++a) {
        actions[kActionDim * active[i] + a] = active_actions[kActionDim * i + a];
      }
    }
    for (int w = 0; w < traced; ++w) {
      if (!done[w]) trace_step(env, w, traces[w]);
    }
    env.step(actions.data());
    for (int w = 0; w < n; ++w) {
      if (done[w] || !(env.terminated()[w] || env.truncated()[w])) continue;
      const EpisodeRecord& e = env.episode_records()[w];
      done[w] = 1;
      std::fill_n(&actions[kActionDim * w], kActionDim, 0.0f);
      --remaining;
      outcomes[w] = WorldOutcome{
          e.outcome, e.episode_return, static_cast<double>(e.length), e.path_length, -1, -1, {}};
      if (e.collision_obstacle >= 0) {
        outcomes[w].collision_kind = e.collision_kind;
        outcomes[w].collision_chart_kind = e.collision_chart_kind;
      }
      if (env.max_traffic() > 0) {
        outcomes[w].encounters = world_encounters(
            env.encounter_results() + static_cast<std::size_t>(w) * env.max_traffic(),
            env.encounter_counts()[w]);
      }
      if (w < traced) {
        traces[w].outcome = e.outcome;
        const colregs::Result* r =
            env.encounter_results() + static_cast<std::size_t>(w) * env.max_traffic();
        if (env.max_traffic() > 0) traces[w].encounters.assign(r, r + env.encounter_counts()[w]);
      }
    }
  }
}

EvalResult summarize(const ScenarioSpec& scenario, const EvalCell& cell, const WorldOutcome* w,
                     int episodes) {
  EvalResult r;
  r.scenario = scenario.name;
  r.cell = cell;
  r.episodes = episodes;
  double return_sum = 0, step_sum = 0;
  std::vector<double> times, paths;
  const double action_period = describe(scenario).action_period;
  for (int e = 0; e < episodes; ++e) {
    r.success += w[e].outcome == Outcome::kSuccess;
    r.collision += w[e].outcome == Outcome::kCollision;
    if (w[e].outcome == Outcome::kCollision && w[e].collision_kind >= 0) {
      r.collisions_by_kind[w[e].collision_kind] += 1;
    }
    if (w[e].outcome == Outcome::kCollision && w[e].collision_chart_kind >= 0) {
      r.collisions_by_chart_kind[w[e].collision_chart_kind] += 1;
    }
    r.diverged += w[e].outcome == Outcome::kDiverged;
    // the step limit, and anything the env did not classify, is lost
    r.lost += w[e].outcome != Outcome::kSuccess && w[e].outcome != Outcome::kCollision &&
              w[e].outcome != Outcome::kDiverged;
    return_sum += w[e].episode_return;
    step_sum += w[e].steps;
    if (w[e].outcome == Outcome::kSuccess) {
      times.push_back(w[e].steps * action_period);
      paths.push_back(w[e].path_length);
    }
  }
  r.mean_return = return_sum / episodes;
  r.mean_steps = step_sum / episodes;
  r.success_ci = wilson_interval(r.success, episodes);
  r.collision_ci = wilson_interval(r.collision, episodes);
  r.lost_ci = wilson_interval(r.lost, episodes);
  r.diverged_ci = wilson_interval(r.diverged, episodes);
  r.time_to_goal_s = mean_interval(times);
  r.path_length_m = mean_interval(paths);
  std::vector<WorldEncounters> encounters(episodes);
  for (int e = 0; e < episodes; ++e) encounters[e] = w[e].encounters;
  r.encounters = summarize_encounters(encounters.data(), episodes);
  return r;
}

}  // namespace

std::vector<EvalCell> resolve_cells(const ScenarioSpec& scenario,
                                    const std::vector<EvalCell>& cells, const EvalSpec& spec) {
  if (spec.episodes < 1) throw InputError("evaluate: episodes: must be at least 1");
  if (spec.chunk_worlds < 1) throw InputError("evaluate: chunk_worlds: must be at least 1");
  if (cells.empty()) throw InputError("evaluate: cells: the grid is empty");
  const std::int64_t total = static_cast<std::int64_t>(cells.size()) * spec.episodes;
  if (total > std::numeric_limits<std::int32_t>::max()) {
    throw InputError("evaluate: cells x episodes: more than 2^31 worlds");
  }
  std::vector<EvalCell> resolved;
  for (const EvalCell& cell : cells) resolved.push_back(resolve(cell, scenario));
  return resolved;
}

std::vector<WorldOutcome> run_worlds(const ScenarioSpec& scenario, Controller& controller,
                                     const std::vector<EvalCell>& resolved, const EvalSpec& spec,
                                     int first, int count, std::vector<EpisodeTrace>* traces) {
  const int traced = traces != nullptr ? std::clamp(spec.traced_episodes, 0, spec.episodes) : 0;
  const int range_traced = std::clamp(traced - first, 0, count);
  if (traces != nullptr) traces->assign(range_traced, EpisodeTrace{});
  std::vector<WorldOutcome> outcomes(count);
  for (int begin = 0; begin < count; begin += spec.chunk_worlds) {
    const int n = std::min(spec.chunk_worlds, count - begin);
    BatchEnv env(scenario, chunk_config(resolved, spec, first + begin, n));
    controller.check(env);
    attach_traffic_pilots(env, spec.threads);
    const int chunk_traced = std::clamp(range_traced - begin, 0, n);
    run_chunk(env, controller, first + begin, chunk_traced > 0 ? traces->data() + begin : nullptr,
              chunk_traced, outcomes.data() + begin);
  }
  return outcomes;
}

std::vector<EvalResult> summarize_cells(const ScenarioSpec& scenario,
                                        const std::vector<EvalCell>& resolved, const EvalSpec& spec,
                                        const std::vector<WorldOutcome>& outcomes,
                                        std::int64_t policy_parameters) {
  std::vector<EvalResult> results;
  for (std::size_t c = 0; c < resolved.size(); ++c) {
    results.push_back(
        summarize(scenario, resolved[c], outcomes.data() + c * spec.episodes, spec.episodes));
    results.back().policy_parameters = policy_parameters;
  }
  return results;
}

}  // namespace detail

std::vector<EvalResult> evaluate_cells(const ScenarioSpec& scenario, Controller& controller,
                                       const std::vector<EvalCell>& cells, const EvalSpec& spec,
                                       std::vector<EpisodeTrace>* traces) {
  const std::vector<EvalCell> resolved = detail::resolve_cells(scenario, cells, spec);
  const int total = static_cast<int>(resolved.size()) * spec.episodes;
  const std::vector<detail::WorldOutcome> outcomes =
      detail::run_worlds(scenario, controller, resolved, spec, 0, total, traces);
  return detail::summarize_cells(scenario, resolved, spec, outcomes, controller.parameter_count());
}

EvalResult evaluate(const ScenarioSpec& scenario, Controller& controller, const EvalSpec& spec,
                    std::vector<EpisodeTrace>* traces) {
  return evaluate_cells(scenario, controller, {EvalCell{}}, spec, traces).front();
}

EvalResult evaluate_policy(const ScenarioSpec& scenario, const Policy& policy, const EvalSpec& spec,
                           const std::string& source, std::vector<EpisodeTrace>* traces) {
  PolicyController controller(policy, spec.threads, source);
  return evaluate(scenario, controller, spec, traces);
}

}  // namespace usv::rl

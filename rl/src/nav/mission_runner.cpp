// N missions in lockstep (usvrl/nav/mission_runner.hpp).
#include "usvrl/nav/mission_runner.hpp"

#include "usvrl/nav/encounters.hpp"
#include "usvrl/nav/mission_guide.hpp"
#include "usvrl/nav/switching.hpp"

#include "usv/chart_scenario.hpp"
#include "usv/env_spec.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace usv::rl::nav {
namespace {

// [m] encounters are looked for while the lidar shows anything this near
constexpr double kEncounterRange = 10.0;

struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  template <class T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  }
};

}  // namespace

ScenarioSpec navigation_scenario(const ScenarioSpec& base, const ChartSpec& chart, int max_steps) {
  ScenarioSpec water_free = base;
  water_free.obstacles.clear();
  water_free.generator.reset();
  water_free.episode.max_steps = max_steps;
  return chart_scenario(water_free, chart);
}

int mission_budget_steps(const NavigationSettings& s, double planned_length, double top_speed,
                         double action_period) {
  const double seconds = s.budget_factor * planned_length / top_speed + s.budget_extra;
  return static_cast<int>(std::ceil(seconds / action_period));
}

NavigationRun run_missions(const ChartSpec& chart, const ScenarioSpec& base,
                           const OccupancyGrid& grid, const std::vector<PlannedMission>& missions,
                           Controller* policy, const RunOptions& options,
                           const RunProgress& progress) {
  const NavigationSettings& s = options.settings;
  const int n = static_cast<int>(missions.size());
  const EnvSpec base_spec = describe(base);
  const double period = base_spec.action_period;
  std::vector<int> budget(n);
  int longest = 0;
  for (int w = 0; w < n; ++w) {
    budget[w] = mission_budget_steps(s, missions[w].plan.length, base_spec.top_speed, period);
    longest = std::max(longest, budget[w]);
  }
  NavigationRun run;
  run.seed = options.seed;
  run.max_steps = longest + 1;  // the budget ends a mission before the env's limit does
  EnvConfig config;
  config.num_worlds = n;
  config.num_threads = options.threads;
  config.seed = options.seed;
  for (const PlannedMission& m : missions) {
    const ChartMission& c = m.mission;
    config.world_mission.push_back(
        WorldMission{c.start_x, c.start_y, c.start_heading, c.goal_x, c.goal_y});
  }
  BatchEnv env(navigation_scenario(base, chart, run.max_steps), config);
  const bool needs_policy = s.controller != ControllerKind::kPursuit;
  if (needs_policy && policy == nullptr) {
    throw InputError(std::string("navigate: the ") + controller_name(s.controller) +
                     " controller needs a policy");
  }
  if (needs_policy) policy->check(env);
  const EnvSpec& spec = env.spec();
  const int rings = spec.num_rings, sectors = spec.sectors;
  const std::vector<float>& reach = spec.ring_reach;
  const int hold = static_cast<int>(std::lround(s.switching_hold / period));

  std::vector<MissionGuide> guides;
  std::vector<SwitchingRule> switching(n, SwitchingRule(s.switching_range, hold));
  std::vector<std::vector<ChartObstacle>> uncharted(n), on_path(n);
  run.missions.resize(n);
  for (int w = 0; w < n; ++w) {
    const PlannedMission& m = missions[w];
    guides.emplace_back(m.plan, m.mission.goal_x, m.mission.goal_y, s, period);
    // drums drift once a boat wakes them: their charted place says nothing of where they were
    for (const ChartObstacle& o : world_uncharted(chart, options.seed, std::uint32_t(w))) {
      if (o.kind != ChartKind::kDrum) uncharted[w].push_back(o);
    }
    on_path[w] = obstacles_on_path(uncharted[w], m.plan.waypoints);
    MissionRecord& r = run.missions[w];
    r.mission = m.mission;
    r.planned_path = m.plan.length;
    r.planned = m.plan.waypoints;
    r.uncharted_on_path = static_cast<std::int32_t>(on_path[w].size());
    r.track.push_back({m.mission.start_x, m.mission.start_y});
  }
  if (options.record_mission >= 0 && options.record_mission < n) {
    MissionReplay& replay = run.replay;
    replay.seed = options.seed;
    replay.world_key = static_cast<std::uint32_t>(options.record_mission);
    replay.max_steps = run.max_steps;
    replay.mission = missions[options.record_mission].mission;
    replay.controller = controller_name(s.controller);
    replay.planned = missions[options.record_mission].plan.waypoints;
  }

  GlobalPlanner planner(grid);
  env.reset();
  std::vector<std::uint8_t> ended(n, 0);
  std::vector<int> policy_worlds;
  policy_worlds.reserve(n);
  std::vector<float> actions(2 * static_cast<std::size_t>(n)), chosen(actions.size());
  std::vector<std::uint8_t> under_policy(n, 0);
  std::vector<double> before_x(n), before_y(n), before_psi(n);  // [m], [rad] before the action
  ReplayStep pending;
  int ended_count = 0;
  const State& state = env.state();
  while (ended_count < n) {
    // guidance: every running mission's local target, then who drives toward it
    policy_worlds.clear();
    for (int w = 0; w < n; ++w) {
      float* a = &actions[2 * static_cast<std::size_t>(w)];
      a[0] = a[1] = 0;  // a mission that ended leaves its world adrift
      if (ended[w]) continue;
      MissionRecord& r = run.missions[w];
      const double x = state.hull_x[w], y = state.hull_y[w], u = state.hull_u[w];
      const MissionGuide::Guidance g = guides[w].update(planner, grid, x, y, u);
      r.planning_seconds += g.planning_seconds;
      env.set_goal(w, g.target.x, g.target.y, g.terminal);
      if (r.steps % options.target_interval == 0) r.targets.push_back(g.target);
      const float* features = env.true_features() + static_cast<std::size_t>(w) * rings * sectors;
      const double nearest = nearest_return(features, rings, sectors, reach.data());
      bool use_policy = s.controller == ControllerKind::kPolicy;
      if (s.controller == ControllerKind::kSwitching) {
        use_policy = switching[w].policy_drives(nearest);
      }
      under_policy[w] = use_policy;
      if (use_policy) {
        policy_worlds.push_back(w);
      } else {
        const JetCommand c = pursuit_command(s.pursuit, x, y, state.hull_psi[w], u, g.target);
        a[0] = static_cast<float>(c.push);
        a[1] = static_cast<float>(c.turn);
      }
      if (w == options.record_mission) {
        pending = ReplayStep{};
        pending.target_x = g.target.x;
        pending.target_y = g.target.y;
        pending.terminal = g.terminal;
        pending.policy = use_policy;
      }
    }
    if (!policy_worlds.empty()) {
      const int count = static_cast<int>(policy_worlds.size());
      policy->act(env, policy_worlds.data(), count, chosen.data());
      for (int k = 0; k < count; ++k) {
        const std::size_t w = static_cast<std::size_t>(policy_worlds[k]);
        actions[2 * w] = chosen[2 * static_cast<std::size_t>(k)];
        actions[2 * w + 1] = chosen[2 * static_cast<std::size_t>(k) + 1];
      }
    }
    for (int w = 0; w < n; ++w) {
      before_x[w] = state.hull_x[w];
      before_y[w] = state.hull_y[w];
      before_psi[w] = state.hull_psi[w];
    }
    env.step(actions.data());
    ++run.steps;

    // bookkeeping: lengths, tracks, encounters and the missions that ended
    for (int w = 0; w < n; ++w) {
      if (ended[w]) continue;
      MissionRecord& r = run.missions[w];
      ++r.steps;
      r.policy_steps += under_policy[w];
      const bool done = env.terminated()[w] || env.truncated()[w];
      // an episode that ended was reset in the same step: its last pose known is the one
      // before the action
      const double x = done ? before_x[w] : state.hull_x[w];
      const double y = done ? before_y[w] : state.hull_y[w];
      if (!done) {
        r.driven_path += std::hypot(x - before_x[w], y - before_y[w]);
        const float* features = env.true_features() + static_cast<std::size_t>(w) * rings * sectors;
        if (nearest_return(features, rings, sectors, reach.data()) < kEncounterRange) {
          update_encounter(r.closest_uncharted, uncharted[w], x, y, under_policy[w]);
          update_encounter(r.on_path, on_path[w], x, y, under_policy[w]);
        }
        if (r.steps % options.track_interval == 0) r.track.push_back({x, y});
      }
      if (w == options.record_mission) {
        pending.push = actions[2 * static_cast<std::size_t>(w)];
        pending.turn = actions[2 * static_cast<std::size_t>(w) + 1];
        pending.x = x;
        pending.y = y;
        pending.psi = done ? before_psi[w] : state.hull_psi[w];
        run.replay.steps.push_back(pending);
      }
      Outcome outcome = Outcome::kNone;
      if (done) {
        const EpisodeRecord& e = env.episode_records()[w];
        outcome = e.outcome;
        // the env's own sum, which includes the final action
        r.driven_path = e.path_length;
        r.collision_chart_obstacle = e.collision_chart_obstacle;
        r.collision_chart_kind = e.collision_chart_kind;
        r.collision_charted = e.collision_charted;
        if (outcome == Outcome::kCollision && r.collision_charted == 0) {
          update_encounter(r.closest_uncharted, uncharted[w], x, y, under_policy[w]);
          update_encounter(r.on_path, on_path[w], x, y, under_policy[w]);
        }
      } else if (r.steps >= budget[w]) {
        outcome = Outcome::kLost;
      }
      if (outcome == Outcome::kNone) continue;
      r.outcome = outcome;
      r.time = r.steps * period;
      r.replans = guides[w].replans();
      r.failed_replans = guides[w].failed_replans();
      if (!done) r.track.push_back({x, y});
      if (w == options.record_mission) run.replay.outcome = outcome;
      ended[w] = 1;
      ++ended_count;
    }
    if (progress && (run.steps % 100 == 0 || ended_count == n)) {
      progress(ended_count, n, run.steps, longest);
    }
  }

  Fnv fnv;
  for (const MissionRecord& r : run.missions) {
    fnv.add(r.outcome);
    fnv.add(r.steps);
    fnv.add(r.driven_path);
    fnv.add(r.policy_steps);
    fnv.add(r.replans);
    fnv.add(r.collision_chart_obstacle);
    fnv.add(r.collision_charted);
    fnv.add(r.closest_uncharted.gap);
    fnv.add(r.on_path.gap);
    for (const polygon::Point& p : r.track) fnv.add(p);
  }
  fnv.add(env.state_hash());
  run.hash = fnv.h;
  return run;
}

}  // namespace usv::rl::nav

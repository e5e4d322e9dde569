// N missions in lockstep (usvrl/nav/mission_runner.hpp).
#include "usvrl/nav/mission_runner.hpp"

#include "usvrl/nav/encounters.hpp"
#include "usvrl/nav/mission_guide.hpp"
#include "usvrl/nav/switching.hpp"

#include "usv/chart_scenario.hpp"
#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/fnv.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

namespace usv::rl::nav {
namespace {

// [m] encounters are looked for while the lidar shows anything this near
constexpr double kEncounterRange = 10.0;

struct Fnv {
  std::uint64_t h = kFnvOffset;
  template <class T>
  void add(const T& value) {
    fnv1a_add(h, &value, sizeof(T));
  }
};

// The lockstep run beside its records: each mission's step budget, guide, switching rule and
// the uncharted obstacles it may meet; who drives this action, and every pose before it.
struct Lockstep {
  Lockstep(const RunOptions& run_options, const EnvSpec& spec, int missions, double action_period)
      : s(run_options.settings),
        options(run_options),
        n(missions),
        rings(spec.num_rings),
        sectors(spec.sectors),
        reach(spec.ring_reach),
        period(action_period),
        switching(n,
                  SwitchingRule(s.switching_range,
                                static_cast<int>(std::lround(s.switching_hold / action_period)))),
        uncharted(n),
        on_path(n),
        ended(n, 0),
        actions(2 * static_cast<std::size_t>(n)),
        chosen(actions.size()),
        under_policy(n, 0),
        before_x(n),
        before_y(n),
        before_psi(n) {
    policy_worlds.reserve(n);
  }

  const NavigationSettings& s;
  const RunOptions& options;
  const int n, rings, sectors;
  const std::vector<float>& reach;
  const double period;
  std::vector<int> budget;
  std::vector<MissionGuide> guides;
  std::vector<SwitchingRule> switching;
  std::vector<std::vector<ChartObstacle>> uncharted, on_path;
  std::vector<std::uint8_t> ended;
  std::vector<int> policy_worlds;
  std::vector<float> actions, chosen;
  std::vector<std::uint8_t> under_policy;
  std::vector<double> before_x, before_y, before_psi;  // [m], [rad] before the action
  ReplayStep pending;
  int ended_count = 0;

  double nearest(const BatchEnv& env, int w) const {
    const float* features = env.true_features() + static_cast<std::size_t>(w) * rings * sectors;
    return nearest_return(features, rings, sectors, reach.data());
  }
};

// Every mission's guide, uncharted obstacles and the start of its record.
void start_missions(const ChartSpec& chart, const std::vector<PlannedMission>& missions,
                    Lockstep& l, NavigationRun& run) {
  run.missions.resize(l.n);
  for (int w = 0; w < l.n; ++w) {
    const PlannedMission& m = missions[w];
    l.guides.emplace_back(m.plan, m.mission.goal_x, m.mission.goal_y, l.s, l.period);
    // drums drift once a boat wakes them: their charted place says nothing of where they were
    for (const ChartObstacle& o : world_uncharted(chart, l.options.seed, std::uint32_t(w))) {
      if (o.kind != ChartKind::kDrum) l.uncharted[w].push_back(o);
    }
    l.on_path[w] = obstacles_on_path(l.uncharted[w], m.plan.waypoints);
    MissionRecord& r = run.missions[w];
    r.mission = m.mission;
    r.planned_path = m.plan.length;
    r.planned = m.plan.waypoints;
    r.uncharted_on_path = static_cast<std::int32_t>(l.on_path[w].size());
    r.track.push_back({m.mission.start_x, m.mission.start_y});
  }
}

void start_replay(const std::vector<PlannedMission>& missions, const RunOptions& options,
                  NavigationRun& run) {
  if (options.record_mission < 0 || options.record_mission >= static_cast<int>(missions.size())) {
    return;
  }
  MissionReplay& replay = run.replay;
  replay.seed = options.seed;
  replay.world_key = static_cast<std::uint32_t>(options.record_mission);
  replay.max_steps = run.max_steps;
  replay.mission = missions[options.record_mission].mission;
  replay.controller = controller_name(options.settings.controller);
  replay.planned = missions[options.record_mission].plan.waypoints;
}

// Guidance: every running mission's local target, then who drives toward it (pursuit's
// actions are set here, the policy's worlds listed).
void guide_missions(BatchEnv& env, GlobalPlanner& planner, const OccupancyGrid& grid, Lockstep& l,
                    NavigationRun& run) {
  const State& state = env.state();
  l.policy_worlds.clear();
  for (int w = 0; w < l.n; ++w) {
    float* a = &l.actions[2 * static_cast<std::size_t>(w)];
    a[0] = a[1] = 0;  // a mission that ended leaves its world adrift
    if (l.ended[w]) continue;
    MissionRecord& r = run.missions[w];
    const double x = state.hull_x[w], y = state.hull_y[w], u = state.hull_u[w];
    const MissionGuide::Guidance g = l.guides[w].update(planner, grid, x, y, u);
    r.planning_seconds += g.planning_seconds;
    env.set_goal(w, g.target.x, g.target.y, g.terminal);
    if (r.steps % l.options.target_interval == 0) r.targets.push_back(g.target);
    const double nearest = l.nearest(env, w);
    bool use_policy = l.s.controller == ControllerKind::kPolicy;
    if (l.s.controller == ControllerKind::kSwitching) {
      use_policy = l.switching[w].policy_drives(nearest);
    }
    l.under_policy[w] = use_policy;
    if (use_policy) {
      l.policy_worlds.push_back(w);
    } else {
      const JetCommand c = pursuit_command(l.s.pursuit, x, y, state.hull_psi[w], u, g.target);
      a[0] = static_cast<float>(c.push);
      a[1] = static_cast<float>(c.turn);
    }
    if (w == l.options.record_mission) {
      l.pending = ReplayStep{};
      l.pending.target_x = g.target.x;
      l.pending.target_y = g.target.y;
      l.pending.terminal = g.terminal;
      l.pending.policy = use_policy;
    }
  }
}

// The policy's actions in the worlds it drives.
void drive_by_policy(BatchEnv& env, Controller* policy, Lockstep& l) {
  if (l.policy_worlds.empty()) return;
  const int count = static_cast<int>(l.policy_worlds.size());
  policy->act(env, l.policy_worlds.data(), count, l.chosen.data());
  for (int k = 0; k < count; ++k) {
    const std::size_t w = static_cast<std::size_t>(l.policy_worlds[k]);
    l.actions[2 * w] = l.chosen[2 * static_cast<std::size_t>(k)];
    l.actions[2 * w + 1] = l.chosen[2 * static_cast<std::size_t>(k) + 1];
  }
}

// How a running mission stands after the action: the env's outcome of an episode that ended,
// lost past its budget, or kNone.
Outcome outcome_of(const BatchEnv& env, int w, bool done, double x, double y, Lockstep& l,
                   MissionRecord& r) {
  if (done) {
    const EpisodeRecord& e = env.episode_records()[w];
    // the env's own sum, which includes the final action
    r.driven_path = e.path_length;
    r.collision_chart_obstacle = e.collision_chart_obstacle;
    r.collision_chart_kind = e.collision_chart_kind;
    r.collision_charted = e.collision_charted;
    if (e.outcome == Outcome::kCollision && r.collision_charted == 0) {
      update_encounter(r.closest_uncharted, l.uncharted[w], x, y, l.under_policy[w]);
      update_encounter(r.on_path, l.on_path[w], x, y, l.under_policy[w]);
    }
    return e.outcome;
  }
  return r.steps >= l.budget[w] ? Outcome::kLost : Outcome::kNone;
}

// Bookkeeping of one running mission after the action: length, track, encounters, replay, and
// its end.
void record_world(const BatchEnv& env, int w, Lockstep& l, NavigationRun& run) {
  const State& state = env.state();
  MissionRecord& r = run.missions[w];
  ++r.steps;
  r.policy_steps += l.under_policy[w];
  const bool done = env.terminated()[w] || env.truncated()[w];
  // an episode that ended was reset in the same step: its last pose known is the one before the
  // action
  const double x = done ? l.before_x[w] : state.hull_x[w];
  const double y = done ? l.before_y[w] : state.hull_y[w];
  if (!done) {
    r.driven_path += std::hypot(x - l.before_x[w], y - l.before_y[w]);
    if (l.nearest(env, w) < kEncounterRange) {
      update_encounter(r.closest_uncharted, l.uncharted[w], x, y, l.under_policy[w]);
      update_encounter(r.on_path, l.on_path[w], x, y, l.under_policy[w]);
    }
    if (r.steps % l.options.track_interval == 0) r.track.push_back({x, y});
  }
  if (w == l.options.record_mission) {
    l.pending.push = l.actions[2 * static_cast<std::size_t>(w)];
    l.pending.turn = l.actions[2 * static_cast<std::size_t>(w) + 1];
    l.pending.x = x;
    l.pending.y = y;
    l.pending.psi = done ? l.before_psi[w] : state.hull_psi[w];
    run.replay.steps.push_back(l.pending);
  }
  const Outcome outcome = outcome_of(env, w, done, x, y, l, r);
  if (outcome == Outcome::kNone) return;
  r.outcome = outcome;
  r.time = r.steps * l.period;
  r.replans = l.guides[w].replans();
  r.failed_replans = l.guides[w].failed_replans();
  if (!done) r.track.push_back({x, y});
  if (w == l.options.record_mission) run.replay.outcome = outcome;
  l.ended[w] = 1;
  ++l.ended_count;
}

std::uint64_t run_hash(const NavigationRun& run, const BatchEnv& env) {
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
  return fnv.h;
}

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
  std::vector<int> budget(n);
  int longest = 0;
  for (int w = 0; w < n; ++w) {
    budget[w] = mission_budget_steps(s, missions[w].plan.length, base_spec.top_speed,
                                     base_spec.action_period);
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
  Lockstep l(options, env.spec(), n, base_spec.action_period);
  l.budget = std::move(budget);
  start_missions(chart, missions, l, run);
  start_replay(missions, options, run);

  GlobalPlanner planner(grid);
  env.reset();
  const State& state = env.state();
  while (l.ended_count < n) {
    guide_missions(env, planner, grid, l, run);
    drive_by_policy(env, policy, l);
    for (int w = 0; w < n; ++w) {
      l.before_x[w] = state.hull_x[w];
      l.before_y[w] = state.hull_y[w];
      l.before_psi[w] = state.hull_psi[w];
    }
    env.step(l.actions.data());
    ++run.steps;
    // bookkeeping: lengths, tracks, encounters and the missions that ended
    for (int w = 0; w < n; ++w) {
      if (!l.ended[w]) record_world(env, w, l, run);
    }
    if (progress && (run.steps % 100 == 0 || l.ended_count == n)) {
      progress(l.ended_count, n, run.steps, longest);
    }
  }
  run.hash = run_hash(run, env);
  return run;
}

}  // namespace usv::rl::nav

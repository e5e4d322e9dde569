// A scripted expert standing in for the paper's human operator (Sec. 3.2): it knows the goal and
// every obstacle's true position and drives the same actuators with the same 0.1 s action period
// as a policy. It runs at full push, and picks each turn command by predictive rollouts scored on
// a cost-to-go field of the map (expert_planner.hpp), rebuilt as the drums drift.
#include "usvrl/planners/expert.hpp"

#include "planners/expert_planner.hpp"
#include "planners/expert_seen.hpp"
#include "planners/expert_traffic.hpp"
#include "usvrl/demos/demos.hpp"
#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/trials.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::rl {
namespace {

constexpr double kRebuildDrift = 1.0;   // [m] a drum that drifted this far gets a new field
constexpr double kVelocityBlend = 0.3;  // [-] weight of the newest drift-velocity estimate
constexpr double kNearSlack = 2.0;      // [m] beyond what a rollout can reach
// The view-limited expert's field waits this many steps after new returns before it is built
// again (the Dijkstra pass is the expert's largest cost); the rollouts avoid every return at once.
constexpr int kSeenRebuild = 5;

expert::Footprint footprint_of(const ObstacleSpec& o) {
  expert::Footprint f;
  f.kind = o.kind;
  f.x = o.x;
  f.y = o.y;
  f.yaw = o.yaw;
  f.cos_yaw = std::cos(f.yaw);
  f.sin_yaw = std::sin(f.yaw);
  f.radius = o.radius;
  f.half_length = 0.5 * o.length;
  f.half_width = 0.5 * o.width;
  f.bound = is_box(o.kind) ? std::hypot(f.half_length, f.half_width) : o.radius;
  return f;
}

}  // namespace

struct ExpertPilot::Plans {
  // What the expert remembers about one world between steps.
  struct WorldPlan {
    bool started = false;
    std::uint32_t episode = 0;  // the env episode this plan belongs to
    std::vector<expert::Footprint> obstacles;
    std::vector<double> built_x, built_y;  // obstacle positions the field was built on
    expert::GoalField field;
    double turn = 0;                           // last command
    double arena_width = 0, arena_height = 0;  // [m] of this episode
    std::vector<expert::Footprint> near;       // scratch: the obstacles a rollout can reach
    // traffic: the vessels' slots after the layout, and what the expert knows of each
    int traffic_first = 0;
    std::vector<expert::Vessel> vessels;
    std::vector<std::uint8_t> passed;  // the encounter with the vessel is over
    int steps = 0;                     // turns chosen this episode: the expert's clock
    // view-limited: the returns seen so far, whether the field lags them, and since which step
    expert::SeenMap seen;
    std::vector<float> ranges;  // (rings x beams) [m] scratch of this world's scan
    bool seen_dirty = false;
    int built_step = 0;
  };

  Plans(const BatchEnv& env, const ScenarioSpec& s, ExpertView v) : scenario(s), view(v) {
    worlds.resize(env.num_worlds());
    lidar.beam_angles = env.beam_angles();
    lidar.rings = static_cast<int>(scenario.lidar.ring_elevations.size());
    lidar.max_range = scenario.lidar.max_range;
    spec.period = env.spec().action_period;
    spec.top_speed = env.spec().top_speed;
    spec.goal_radius = scenario.reward.goal_radius;
    rules.own_length = scenario.vessel.hull.length;
    if (scenario.traffic) rules.detection_range = scenario.traffic->detection_range;
  }

  void begin(const BatchEnv& env, int w) {
    WorldPlan& p = worlds[w];
    p.started = true;
    p.episode = env.state().world_episode[w];
    p.turn = 0;
    p.steps = 0;
    p.obstacles.clear();
    // the world's own layout: a generator draws one per episode
    const BatchEnv::WorldLayout layout = env.layout(w);
    p.arena_width = layout.arena_width;
    p.arena_height = layout.arena_height;
    // the layout's slots, then the traffic's: vessels move, so they stay out of the field
    p.traffic_first =
        env.max_traffic() > 0 ? env.traffic_first()[w] : static_cast<int>(layout.obstacles.size());
    p.vessels.clear();
    for (std::size_t i = 0; i < layout.obstacles.size(); ++i) {
      // the file's obstacles keep their sizes as written (the layout's are rounded to Real)
      const bool file = i < scenario.obstacles.size();
      ObstacleSpec o = file ? scenario.obstacles[i] : layout.obstacles[i];
      o.x = layout.obstacles[i].x, o.y = layout.obstacles[i].y, o.yaw = layout.obstacles[i].yaw;
      if (static_cast<int>(i) >= p.traffic_first) {
        p.vessels.push_back(expert::Vessel{footprint_of(o)});
      } else if (view == ExpertView::kMap) {
        p.obstacles.push_back(footprint_of(o));
      }
    }
    p.passed.assign(p.vessels.size(), 0);
    p.seen.clear();
    p.seen_dirty = false;
    build(env, w);
  }

  // What the plan avoids: the layout (map), or the returns seen so far.
  const std::vector<expert::Footprint>& known(const WorldPlan& p) const {
    return view == ExpertView::kMap ? p.obstacles : p.seen.footprints();
  }

  // The view-limited expert's look around: this step's returns join the seen map, and the field
  // is built again on them once kSeenRebuild steps have passed since the last build.
  void look(const BatchEnv& env, int w) {
    WorldPlan& p = worlds[w];
    const State& s = env.state();
    p.ranges.resize(static_cast<std::size_t>(lidar.rings) * lidar.beam_angles.size());
    env.cast_beams(w, p.ranges.data());
    p.seen_dirty |=
        p.seen.add_scan(lidar, p.ranges.data(), s.hull_x[w], s.hull_y[w], s.hull_psi[w], p.vessels);
    if (p.seen_dirty && (p.steps - p.built_step >= kSeenRebuild || p.steps == 0)) build(env, w);
  }

  void build(const BatchEnv& env, int w) {
    WorldPlan& p = worlds[w];
    p.built_x.clear();
    p.built_y.clear();
    for (const expert::Footprint& f : p.obstacles) {
      p.built_x.push_back(f.x);
      p.built_y.push_back(f.y);
    }
    p.seen_dirty = false;
    p.built_step = p.steps;
    const State& s = env.state();
    p.field.build(p.arena_width, p.arena_height, known(p), s.hull_x[w], s.hull_y[w],
                  env.goal_x()[w], env.goal_y()[w]);
  }

  // The vessels as they are now (the expert knows the map: positions and ground velocities), and
  // the boat's role in each encounter, detected and latched as the scoring does it, until the
  // two have passed.
  void update_vessels(const BatchEnv& env, int w) {
    WorldPlan& p = worlds[w];
    const State& s = env.state();
    const colregs::Ship own = own_ship(s, w);
    const expert::Pose boat{s.hull_x[w], s.hull_y[w], s.hull_psi[w], s.hull_u[w], s.hull_r[w]};
    const double time = p.steps * spec.period;
    const int n = env.num_obstacles();
    for (std::size_t k = 0; k < p.vessels.size(); ++k) {
      expert::Vessel& v = p.vessels[k];
      const std::size_t o = static_cast<std::size_t>(w) * n + p.traffic_first + k;
      expert::Footprint& f = v.hull;
      f.x = env.obstacle_x()[o], f.y = env.obstacle_y()[o], f.yaw = env.obstacle_yaw()[o];
      f.cos_yaw = std::cos(f.yaw), f.sin_yaw = std::sin(f.yaw);
      f.vx = env.obstacle_vx()[o], f.vy = env.obstacle_vy()[o];
      const colregs::Ship target{f.x, f.y, f.yaw, f.vx, f.vy};
      v.detected |= std::hypot(f.x - own.x, f.y - own.y) <= rules.detection_range;
      if (p.passed[k]) continue;
      if (v.role == colregs::Encounter::kNone) {
        v.role = colregs::detect(own, target, rules);
        v.hold_heading = s.hull_psi[w];
        v.x0 = own.x, v.y0 = own.y, v.vx0 = own.vx, v.vy0 = own.vy, v.t0 = time;
      } else if (colregs::closest_approach(own, target).tcpa < 0) {
        // over at the closest approach, not at the scoring's pass a margin later: waiting for
        // that cost as many step-limit losses on the training generator as it saved violations
        v.role = colregs::Encounter::kNone;
        p.passed[k] = 1;
        continue;
      }
      v.binds = expert::role_binds(v, boat, env.goal_x()[w], env.goal_y()[w], spec.top_speed, time,
                                   rules.stand_on_dcpa_lengths * rules.own_length);
    }
  }

  static colregs::Ship own_ship(const State& s, int w) {
    const double c = std::cos(s.hull_psi[w]), sn = std::sin(s.hull_psi[w]);
    return colregs::Ship{s.hull_x[w], s.hull_y[w], s.hull_psi[w],
                         s.hull_u[w] * c - s.hull_v[w] * sn, s.hull_u[w] * sn + s.hull_v[w] * c};
  }

  const ScenarioSpec scenario;
  const ExpertView view;
  expert::ScanGeometry lidar;  // the view-limited expert's
  expert::PilotSpec spec;
  colregs::Params rules;  // the scoring's detection (its range, the boat's length)
  std::vector<WorldPlan> worlds;
};

ExpertPilot::ExpertPilot(const BatchEnv& env, const ScenarioSpec& scenario, ExpertView view)
    : plans_(std::make_unique<Plans>(env, scenario, view)) {}

ExpertPilot::~ExpertPilot() = default;

double ExpertPilot::turn(const BatchEnv& env, int w) {
  Plans& all = *plans_;
  const expert::PilotSpec& spec = all.spec;
  Plans::WorldPlan& p = all.worlds[w];
  const State& s = env.state();
  if (!p.started || p.episode != s.world_episode[w]) all.begin(env, w);
  const int n = env.num_obstacles();  // slots per world, of which the plan's are in use
  bool drifted = false;  // only drums move; reefs keep the yaw read at the episode start
  for (int i = 0; i < static_cast<int>(p.obstacles.size()); ++i) {
    expert::Footprint& f = p.obstacles[i];
    const double x = env.obstacle_x()[w * n + i], y = env.obstacle_y()[w * n + i];
    f.vx += kVelocityBlend * ((x - f.x) / spec.period - f.vx);
    f.vy += kVelocityBlend * ((y - f.y) / spec.period - f.vy);
    f.x = x;
    f.y = y;
    const double moved_sq =
        (x - p.built_x[i]) * (x - p.built_x[i]) + (y - p.built_y[i]) * (y - p.built_y[i]);
    drifted |= moved_sq > kRebuildDrift * kRebuildDrift;
  }
  if (drifted) all.build(env, w);
  if (!p.vessels.empty()) all.update_vessels(env, w);
  if (all.view == ExpertView::kSeen) all.look(env, w);
  const expert::Pose pose{s.hull_x[w], s.hull_y[w], s.hull_psi[w], s.hull_u[w], s.hull_r[w]};
  const double reach = expert::kHorizon * spec.period * spec.top_speed + kNearSlack;
  p.near.clear();
  for (const expert::Footprint& f : all.known(p)) {
    const double r = reach + f.bound;
    if ((f.x - pose.x) * (f.x - pose.x) + (f.y - pose.y) * (f.y - pose.y) < r * r) {
      p.near.push_back(f);
    }
  }
  p.turn = expert::choose_turn(spec, p.field, p.near, p.vessels, pose, env.goal_x()[w],
                               env.goal_y()[w], p.turn);
  p.steps += 1;
  return p.turn;
}

void ExpertController::begin_episode(const BatchEnv& env, int w) {
  if (w == 0 || !pilot_) pilot_ = std::make_unique<ExpertPilot>(env, scenario_, view_);
}

void ExpertController::act(const BatchEnv& env, const int* worlds, int count, float* actions) {
  if (!pilot_) pilot_ = std::make_unique<ExpertPilot>(env, scenario_, view_);
  for (int i = 0; i < count; ++i) {
    actions[2 * i] = 1.0f;
    actions[2 * i + 1] = static_cast<float>(pilot_->turn(env, worlds[i]));
  }
}

DemoSet generate_expert_demos(const ScenarioSpec& scenario, int episodes, std::uint64_t seed,
                              bool successes_only, int worlds, ExpertStats* stats) {
  if (episodes < 1) throw InputError("demos: episodes must be at least 1");
  require_demo_memory(scenario, episodes, "", "demos: episodes");
  EnvConfig config;
  config.num_worlds = worlds;
  config.seed = seed;
  BatchEnv env(scenario, config);
  attach_traffic_pilots(env, 1);
  ExpertPilot expert(env, scenario);
  DemoSet set;
  set.scenario = scenario.name;
  set.obs_dim = env.obs_dim();
  ExpertStats counts;
  std::vector<DemoEpisode> current(worlds);
  std::vector<float> actions(2 * worlds);
  const long long step_limit =
      40LL * episodes * scenario.episode.max_steps / worlds + scenario.episode.max_steps;
  for (long long step = 0; step < step_limit; ++step) {
    for (int w = 0; w < worlds; ++w) {
      float* env_action = &actions[2 * w];
      env_action[0] = 1.0f;  // full push
      env_action[1] = static_cast<float>(expert.turn(env, w));
      DemoEpisode& e = current[w];
      const float* obs = env.observations() + static_cast<std::size_t>(w) * set.obs_dim;
      e.observations.insert(e.observations.end(), obs, obs + set.obs_dim);
      float policy_action[kActionDim];
      env_to_policy_action(env_action, policy_action);
      e.actions.insert(e.actions.end(), policy_action, policy_action + kActionDim);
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
      counts.episodes += 1;
      counts.successes += e.outcome == DemoOutcome::kSuccess;
      counts.collisions += e.outcome == DemoOutcome::kCollision;
      counts.lost += e.outcome == DemoOutcome::kLost;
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
  if (stats != nullptr) *stats = counts;
  // episodes still running are incomplete and never stored (Sec. 3.2)
  if (static_cast<int>(set.episodes.size()) < episodes) {
    throw InputError("demos: the expert completed only " + std::to_string(set.episodes.size()) +
                     " of " + std::to_string(episodes) + " episodes in " + scenario.name);
  }
  return set;
}

}  // namespace usv::rl

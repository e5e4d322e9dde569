// Episodes of one world: the start drawn at a reset, and after each step the reward facts
// (Eqs. 13-18), termination, the episode record and the same-step auto-reset
// (docs/environment.md).
#include "env/env_impl.hpp"
#include "scene/scene_contact.hpp"
#include "tasks/reward.hpp"

#include "usv/fast_math.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace usv {

const char* outcome_name(Outcome o) {
  switch (o) {
    case Outcome::kSuccess:
      return "success";
    case Outcome::kCollision:
      return "collision";
    case Outcome::kLost:
      return "lost";
    case Outcome::kDiverged:
      return "diverged";
    default:
      return "none";
  }
}

// A generator world's episode: its water, then its layout, start and goal, redrawn until
// solvable (tasks/layout.hpp); where the generator keeps a quantity, the world keeps its own.
detail::EpisodeStart BatchEnv::Impl::draw_generated(int w, std::uint32_t episode, Scratch& s,
                                                    WorldStart& start) {
  const detail::GeneratorModel& g = *env.generator;
  const std::uint32_t key = state.world_key[w];
  const detail::WorldWater water = detail::draw_water(g, env.seed, key, episode);
  if (water.wave_level >= 0)
    world_sea[w] = static_cast<std::uint8_t>(env.sea_of_level[water.wave_level]);
  if (g.spec.noise_variance) world_noise_sigma[w] = water.noise_sigma;
  start.own_water = true;
  start.current_x = water.current_x, start.current_y = water.current_y;
  start.wind_x = water.wind_x, start.wind_y = water.wind_y;
  start.wave_direction = water.wave_direction;
  drum_windage_x[w] = water.drum_windage_x;
  drum_windage_y[w] = water.drum_windage_y;
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  const detail::LayoutSlots slots{obstacle_shape.data() + o, obstacle_x.data() + o,
                                  obstacle_y.data() + o, obstacle_yaw.data() + o};
  const detail::DrawnLayout d =
      detail::draw_layout(g, reset_context(), env.seed, key, episode, slots, s.grid);
  obstacle_count[w] = d.count;
  drum_count[w] = d.drums;
  layout_attempts[w] = d.attempts;
  arena_width[w] = d.arena_width;
  arena_height[w] = d.arena_height;
  return d.start;
}

void BatchEnv::Impl::begin_episode(int w, Scratch& s) {
  const int stride = env.dims.num_obstacles;
  const std::size_t o = static_cast<std::size_t>(w) * stride;
  const std::uint32_t episode = state.world_episode[w] + 1;  // reset_world increments it
  WorldStart start;
  detail::EpisodeStart e{};
  if (env.scene) {
    begin_chart_episode(w, episode, s, e);
  } else if (env.generator) {
    e = draw_generated(w, episode, s, start);
  } else {
    e = detail::sample_episode(reset_context(), env.seed, state.world_key[w], episode,
                               obstacle_x.data() + o, obstacle_y.data() + o,
                               obstacle_yaw.data() + o);
  }
  if (!config.world_mission.empty()) {
    const WorldMission& mission = config.world_mission[w];
    e.start_x = static_cast<Real>(mission.start_x), e.start_y = static_cast<Real>(mission.start_y);
    e.start_heading = static_cast<Real>(mission.start_heading);
    e.goal_x = static_cast<Real>(mission.goal_x), e.goal_y = static_cast<Real>(mission.goal_y);
  }
  std::fill_n(obstacle_vx.data() + o, stride, 0.0f);
  std::fill_n(obstacle_vy.data() + o, stride, 0.0f);
  if (env.traffic) begin_traffic(w, e);
  start.x = e.start_x;
  start.y = e.start_y;
  start.psi = e.start_heading;
  if (env.resets.episode.start_underway) {
    start.u = static_cast<Real>(env.model.top_speed);
    start.push = 1;
  }
  draw_vessel(w, episode, start);
  reset_world(env.sea_models[world_sea[w]], state, w, start);
  if (env.dims.pilot_lanes > 0) begin_pilots(w);
  goal_x[w] = e.goal_x;
  goal_y[w] = e.goal_y;
  goal_distance[w] = std::hypot(e.goal_x - e.start_x, e.goal_y - e.start_y);
  last_x[w] = e.start_x;
  last_y[w] = e.start_y;
  goal_terminal[w] = 1;
  if (env.scene) wake_drums(w);  // the drums the first observation can see
  steps[w] = 0;
  running[w] = EpisodeRecord{};
  if (env.dims.history > 0) draw_delays(w, episode);
}

int BatchEnv::Impl::obstacle_in_contact(int w, Scratch& s) {
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  for (int i = 0; i < obstacle_count[w]; ++i) {
    const detail::ObstacleShape& shape = obstacle_shape[o + i];
    const Real x = state.hull_x[w], y = state.hull_y[w], psi = state.hull_psi[w];
    bool contact = false;
    if (i < env.dims.num_fixed) {
      contact = detail::hull_contact(env.collision, shape, i, x, y, psi, obstacle_x[o + i],
                                     obstacle_y[o + i], obstacle_yaw[o + i], s.contact);
    } else {
      // a generated obstacle: FCL's shape of its size, in this thread's scratch, resized only
      // where the bounding circles meet (hull_contact's own first test)
      const Real dx = obstacle_x[o + i] - x, dy = obstacle_y[o + i] - y;
      const Real reach = env.collision.hull_bound_radius + shape.bound_radius;
      if (dx * dx + dy * dy > reach * reach) continue;
      const double vertical = shape.height + detail::kObstacleDepth;
      fcl::CollisionGeometryd* geometry = &s.cylinder;
      if (is_box(shape.kind)) {
        s.box.side = fcl::Vector3d(2.0 * shape.half_length, 2.0 * shape.half_width, vertical);
        geometry = &s.box;
      } else {
        s.cylinder.radius = shape.radius;
        s.cylinder.lz = vertical;
      }
      geometry->computeLocalAABB();
      contact = detail::hull_contact(
          env.collision, shape, *geometry, 0.5 * (shape.height - detail::kObstacleDepth), x, y, psi,
          obstacle_x[o + i], obstacle_y[o + i], obstacle_yaw[o + i], s.contact);
    }
    if (contact) return i;
  }
  if (env.scene) {
    // the near list holds all the hull can touch: observe() updated it at this pose
    const Real x = state.hull_x[w], y = state.hull_y[w], psi = state.hull_psi[w];
    const int e =
        near_count[w] < 0
            ? detail::scene_contact(env.collision, *env.scene, x, y, psi, s.query, s.contact)
            : detail::contact_elements(
                  env.collision, *env.scene, x, y, psi,
                  near_list.data() + static_cast<std::size_t>(w) * kNearCapacity, near_count[w],
                  s.contact);
    if (e >= 0) return env.dims.num_obstacles + e;
  }
  return -1;
}

// A collision by the lidar rule (Eq. 14) has no contact to name: it is the obstacle whose
// footprint is nearest the lidar, at the hull centre.
int BatchEnv::Impl::nearest_obstacle(int w, Scratch& s) {
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  int nearest = -1;
  Real best = std::numeric_limits<Real>::max();
  for (int i = 0; i < obstacle_count[w]; ++i) {
    const Real gap =
        detail::footprint_gap(obstacle_shape[o + i], obstacle_x[o + i], obstacle_y[o + i],
                              obstacle_yaw[o + i], state.hull_x[w], state.hull_y[w]);
    if (gap < best) best = gap, nearest = i;
  }
  if (env.scene) {
    int element = -1;
    const Real reach = std::min(best, env.lidar.max_range);
    const Real gap =
        detail::scene_gap(*env.scene, state.hull_x[w], state.hull_y[w], reach, s.query, &element);
    if (element >= 0 && gap < best) nearest = env.dims.num_obstacles + element;
  }
  return nearest;
}

// What a collision hit: a slot of the world's, or (chart scenes) an element of the scene, named
// by its chart obstacle.
void BatchEnv::Impl::record_collision(int w, int hit, EpisodeRecord& episode) const {
  const int slots = env.dims.num_obstacles;
  episode.collision_obstacle = hit;
  if (hit < 0) return;
  if (hit >= slots) {
    const detail::SceneElement& e = env.scene->elements[hit - slots];
    episode.collision_obstacle = slots + e.chart_index;
    episode.collision_kind =
        e.shape == detail::SceneShape::kConvex ? -1 : static_cast<std::int32_t>(e.footprint.kind);
    episode.collision_chart_obstacle = e.chart_index;
    episode.collision_chart_kind = static_cast<std::int32_t>(e.chart_kind);
    episode.collision_charted = e.charted ? 1 : 0;
    return;
  }
  const std::size_t o = static_cast<std::size_t>(w) * slots + hit;
  episode.collision_kind = static_cast<std::int32_t>(obstacle_shape[o].kind);
  if (!env.scene) return;
  const int chart_index = obstacle_chart[o];
  episode.collision_chart_obstacle = chart_index;
  episode.collision_chart_kind = obstacle_chart_kind[o];
  episode.collision_charted =
      chart_index >= 0 && scenario.chart->obstacles[chart_index].charted ? 1 : 0;
}

// Written so that a NaN fails every bound: !(|a| <= max) holds for NaN.
bool BatchEnv::Impl::diverged(int w) const {
  const DivergenceLimits& l = env.limits;
  const bool sane =
      std::abs(state.hull_u[w]) <= l.max_speed && std::abs(state.hull_v[w]) <= l.max_speed &&
      std::abs(state.hull_r[w]) <= l.max_yaw_rate && state.hull_x[w] >= l.min_x &&
      state.hull_x[w] <= l.max_x && state.hull_y[w] >= l.min_y && state.hull_y[w] <= l.max_y &&
      std::isfinite(state.hull_psi[w]) && std::isfinite(state.jet_thrust_port[w]) &&
      std::isfinite(state.jet_thrust_starboard[w]) && std::isfinite(state.jet_nozzle_angle[w]);
  if (!sane) return true;
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  const auto finite = [&](int i) {
    return std::isfinite(obstacle_x[o + i]) && std::isfinite(obstacle_y[o + i]) &&
           std::isfinite(obstacle_vx[o + i]) && std::isfinite(obstacle_vy[o + i]);
  };
  for (const int i : env.drums) {
    if (!finite(i)) return true;
  }
  for (int j = 0; j < drum_count[w]; ++j) {
    if (!finite(drum_first[w] + j)) return true;
  }
  return env.dims.pilot_lanes > 0 && pilots_diverged(w);
}

// Nothing of the diverged state reaches the outputs: reward 0, terminated (a learner must not
// bootstrap from it), the final observation the last finite one, i.e. the previous step's, which
// obs still holds; then the same-step reset of every other outcome.
void BatchEnv::Impl::end_diverged(int w, Scratch& s) {
  const int obs_dim = env.dims.obs_dim;
  EpisodeRecord& episode = running[w];
  episode.length = steps[w];
  episode.outcome = Outcome::kDiverged;
  episode.collision_obstacle = -1;
  reward[w] = 0;
  std::fill_n(terms.data() + static_cast<std::size_t>(w) * kNumRewardTerms, kNumRewardTerms, 0.0f);
  terminated[w] = 1;
  truncated[w] = 0;
  records[w] = episode;
  if (env.traffic) close_encounters(w);
  std::memcpy(final_obs.data() + static_cast<std::size_t>(w) * obs_dim,
              obs.data() + static_cast<std::size_t>(w) * obs_dim, sizeof(float) * obs_dim);
  begin_episode(w, s);
  observe(w, s);
}

void BatchEnv::Impl::step_world(int w, bool valid_action, Scratch& s) {
  steps[w] += 1;
  if (!valid_action || diverged(w)) {
    end_diverged(w, s);
    return;
  }
  if (env.scene) wake_drums(w);
  const detail::ColregsStep colregs = env.traffic ? step_traffic(w) : detail::ColregsStep{};
  observe(w, s);

  // Eqs. 13-18 on the noise-free ranges and the true geometry
  const int num_features = env.dims.num_features, obs_dim = env.dims.obs_dim;
  const float* truth = true_features.data() + static_cast<std::size_t>(w) * num_features;
  const Real dx = goal_x[w] - state.hull_x[w], dy = goal_y[w] - state.hull_y[w];
  detail::StepFacts facts;
  facts.goal_distance = std::sqrt(dx * dx + dy * dy);
  facts.previous_distance = goal_distance[w];
  facts.goal_bearing = math::wrap_angle<Real>(math::atan2(dy, dx) - state.hull_psi[w]);
  facts.min_range = *std::min_element(truth, truth + num_features);
  const int contact = obstacle_in_contact(w, s);
  facts.hull_contact = contact >= 0;
  facts.colregs_closeness = colregs.closeness;
  facts.colregs_violations = colregs.violations;
  detail::StepReward r = detail::compute_reward(env.reward, env.collision_rule, facts);
  if (r.success && !goal_terminal[w]) {  // a waypoint (set_goal): passed, not reached
    r.total -= r.terms[kGoalTerm];
    r.terms[kGoalTerm] = 0;
    r.success = false;
  }
  goal_distance[w] = static_cast<float>(facts.goal_distance);
  reward[w] = r.total;
  EpisodeRecord& episode = running[w];
  episode.episode_return += r.total;
  episode.length = steps[w];
  float* step_terms = terms.data() + static_cast<std::size_t>(w) * kNumRewardTerms;
  for (int t = 0; t < kNumRewardTerms; ++t) {
    episode.terms[t] += r.terms[t];
    step_terms[t] = r.terms[t];
  }
  const float x = state.hull_x[w], y = state.hull_y[w];
  episode.path_length += std::hypot(x - last_x[w], y - last_y[w]);
  last_x[w] = x;
  last_y[w] = y;

  const bool ended_by_limit = steps[w] >= env.max_steps;
  terminated[w] = r.success || r.collision;
  truncated[w] = !terminated[w] && ended_by_limit;
  if (terminated[w] || truncated[w]) {
    episode.outcome = r.success     ? Outcome::kSuccess
                      : r.collision ? Outcome::kCollision
                                    : Outcome::kLost;
    if (r.collision) record_collision(w, contact >= 0 ? contact : nearest_obstacle(w, s), episode);
    records[w] = episode;
    if (env.traffic) close_encounters(w);
    std::memcpy(final_obs.data() + static_cast<std::size_t>(w) * obs_dim,
                obs.data() + static_cast<std::size_t>(w) * obs_dim, sizeof(float) * obs_dim);
    begin_episode(w, s);
    observe(w, s);
  }
}

void BatchEnv::reset() {
  Impl& m = *impl_;
  const int n = m.config.num_worlds;
#pragma omp parallel for schedule(static) num_threads(m.config.num_threads)
  for (int w = 0; w < n; ++w) {
    Impl::Scratch& s = m.scratch[omp_get_thread_num()];
    m.begin_episode(w, s);
    m.observe(w, s);
    m.terminated[w] = m.truncated[w] = 0;
    m.reward[w] = 0;
    std::fill_n(m.terms.data() + static_cast<std::size_t>(w) * kNumRewardTerms, kNumRewardTerms,
                0.0f);
  }
}

}  // namespace usv

// The batched step: the lane-block loop (dynamics/block_loop.hpp), then per block the drums'
// drift and per world lidar, contact, reward, observation and same-step auto-reset
// (docs/environment.md); the accessors and the env state hash.
#include "dynamics/block_loop.hpp"
#include "env/env_impl.hpp"

#include "usv/error.hpp"
#include "usv/fast_math.hpp"
#include "usv/fnv.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace usv {

void BatchEnv::Impl::drift_block(const detail::LaneBlock& block) {
  const int stride = env.dims.num_obstacles;
  Lanes windage_x, windage_y;
  for (int l = 0; l < kLanes; ++l) {
    const int w = block.first + (l < block.count ? l : 0);
    windage_x[l] = drum_windage_x[w], windage_y[l] = drum_windage_y[w];
  }
  // the file's drums in every world, then the generated (or woken) ones, slot drum_first + j
  // of the worlds that hold more than j
  const int num_fixed_drums = static_cast<int>(env.drums.size());
  int held_at_most = 0;  // most generated or woken drums a world of the block holds
  for (int w = block.first; w < block.first + block.count; ++w) {
    held_at_most = std::max(held_at_most, drum_count[w]);
  }
  for (int k = 0; k < num_fixed_drums + held_at_most; ++k) {
    const bool generated = k >= num_fixed_drums;
    const int j = k - num_fixed_drums;
    const auto slot = [&](int w) { return generated ? drum_first[w] + j : env.drums[k]; };
    Lanes x, y, vx, vy;
    bool any = !generated;
    for (int l = 0; l < kLanes; ++l) {
      const int w = block.first + (l < block.count ? l : 0);
      const bool held = !generated || j < drum_count[w];
      const std::size_t o = static_cast<std::size_t>(w) * stride + (held ? slot(w) : 0);
      x[l] = obstacle_x[o], y[l] = obstacle_y[o], vx[l] = obstacle_vx[o], vy[l] = obstacle_vy[o];
      any |= l < block.count && held;
    }
    if (!any) continue;
    detail::drift_drums(env.model, block, env.drift, windage_x, windage_y, x, y, vx, vy);
    for (int l = 0; l < block.count; ++l) {
      const int w = block.first + l;
      if (generated && j >= drum_count[w]) continue;
      const std::size_t o = static_cast<std::size_t>(w) * stride + slot(w);
      obstacle_x[o] = x[l], obstacle_y[o] = y[l], obstacle_vx[o] = vx[l], obstacle_vy[o] = vy[l];
    }
  }
}

void BatchEnv::step(const float* actions) {
  Impl& m = *impl_;
  if (m.env.dims.pilot_lanes > 0) m.drive_pilots();
  detail::step_lane_blocks(m.env.model, m.state, actions, m.config.num_threads,
                           [&m, actions](const detail::LaneBlock& block) {
                             m.drift_block(block);
                             Impl::Scratch& scratch = m.scratch[omp_get_thread_num()];
                             for (int w = block.first; w < block.first + block.count; ++w) {
                               const bool valid = std::isfinite(actions[2 * w]) &&
                                                  std::isfinite(actions[2 * w + 1]);
                               m.step_world(w, valid, scratch);
                             }
                           });
}

namespace {

void hash_record(std::uint64_t& h, const EpisodeRecord& r) {
  fnv1a_add(h, &r.episode_return, sizeof r.episode_return);
  fnv1a_add(h, &r.length, sizeof r.length);
  fnv1a_add(h, &r.outcome, sizeof r.outcome);
  fnv1a_add(h, r.terms, sizeof r.terms);
  fnv1a_add(h, &r.path_length, sizeof r.path_length);
  fnv1a_add(h, &r.collision_obstacle, sizeof r.collision_obstacle);
  fnv1a_add(h, &r.collision_kind, sizeof r.collision_kind);
  fnv1a_add(h, &r.collision_chart_obstacle, sizeof r.collision_chart_obstacle);
  fnv1a_add(h, &r.collision_chart_kind, sizeof r.collision_chart_kind);
  fnv1a_add(h, &r.collision_charted, sizeof r.collision_charted);
}

}  // namespace

std::uint64_t BatchEnv::state_hash() const {
  const Impl& m = *impl_;
  std::uint64_t h = hash_state(m.state);
#define USV_HASH_ENV_FIELD(name, type, width) \
  fnv1a_add(h, m.name.data(), m.name.size() * sizeof(type));
  USV_ENV_FIELDS(USV_HASH_ENV_FIELD)
#undef USV_HASH_ENV_FIELD
  for (const EpisodeRecord& r : m.records) hash_record(h, r);
  for (const EpisodeRecord& r : m.running) hash_record(h, r);
  if (m.env.dims.pilot_lanes > 0) {
    const std::uint64_t lanes = hash_state(m.pilots);
    fnv1a_add(h, &lanes, sizeof lanes);
  }
  return h;
}

std::uint64_t BatchEnv::world_hash(int w) const {
  const Impl& m = *impl_;
  const EnvDims& dims = m.env.dims;
  std::uint64_t h = hash_world(m.state, w);
#define USV_HASH_ENV_WORLD(name, type, width)                         \
  fnv1a_add(h, m.name.data() + static_cast<std::size_t>(w) * (width), \
            static_cast<std::size_t>(width) * sizeof(type));
  USV_ENV_FIELDS(USV_HASH_ENV_WORLD)
#undef USV_HASH_ENV_WORLD
  hash_record(h, m.records[w]);
  hash_record(h, m.running[w]);
  for (int j = 0; j < dims.pilot_lanes; ++j) {
    const std::uint64_t lane = hash_world(m.pilots, w * dims.pilot_lanes + j);
    fnv1a_add(h, &lane, sizeof lane);
  }
  return h;
}

void BatchEnv::set_goal(int w, double x, double y, bool terminal) {
  Impl& m = *impl_;
  if (w < 0 || w >= m.config.num_worlds || !std::isfinite(x) || !std::isfinite(y)) {
    throw InputError("env: set_goal: world " + std::to_string(w) + " of " +
                     std::to_string(m.config.num_worlds) + ", goal (" + std::to_string(x) + ", " +
                     std::to_string(y) + ") m: a world of the batch and a finite goal");
  }
  m.goal_x[w] = static_cast<float>(x);
  m.goal_y[w] = static_cast<float>(y);
  m.goal_terminal[w] = terminal ? 1 : 0;
  // Eq. 17's previous distance, and the observation's goal entries as observe() writes them (at
  // the delayed pose where the pose is delayed)
  const Real dx = m.goal_x[w] - m.state.hull_x[w], dy = m.goal_y[w] - m.state.hull_y[w];
  m.goal_distance[w] = static_cast<float>(std::sqrt(dx * dx + dy * dy));
  float* out = m.obs.data() + static_cast<std::size_t>(w) * m.env.dims.obs_dim;
  const std::array<Real, kPoseEntries> pose = m.navigation_pose(w);
  const Real ox = m.goal_x[w] - pose[0], oy = m.goal_y[w] - pose[1];
  const ObservationScale& scale = m.env.spec.scale;
  out[kObsGoalDistance] = std::sqrt(ox * ox + oy * oy) * scale.goal_distance;
  out[kObsGoalBearing] = math::wrap_angle<Real>(math::atan2(oy, ox) - pose[2]) * scale.goal_bearing;
}

int BatchEnv::num_worlds() const { return impl_->config.num_worlds; }
int BatchEnv::obs_dim() const { return impl_->env.dims.obs_dim; }
const EnvSpec& BatchEnv::spec() const { return impl_->env.spec; }
const ScenarioSpec& BatchEnv::scenario() const { return impl_->scenario; }
const Model& BatchEnv::model() const { return impl_->env.model; }
const float* BatchEnv::observations() const { return impl_->obs.data(); }
const float* BatchEnv::final_observations() const { return impl_->final_obs.data(); }
const float* BatchEnv::rewards() const { return impl_->reward.data(); }
const std::uint8_t* BatchEnv::terminated() const { return impl_->terminated.data(); }
const std::uint8_t* BatchEnv::truncated() const { return impl_->truncated.data(); }
const EpisodeRecord* BatchEnv::episode_records() const { return impl_->records.data(); }
const float* BatchEnv::true_features() const { return impl_->true_features.data(); }
const float* BatchEnv::goal_x() const { return impl_->goal_x.data(); }
const float* BatchEnv::goal_y() const { return impl_->goal_y.data(); }
const float* BatchEnv::obstacle_x() const { return impl_->obstacle_x.data(); }
const float* BatchEnv::obstacle_y() const { return impl_->obstacle_y.data(); }
const float* BatchEnv::obstacle_yaw() const { return impl_->obstacle_yaw.data(); }
int BatchEnv::num_obstacles() const { return impl_->env.dims.num_obstacles; }
const std::int32_t* BatchEnv::obstacle_counts() const { return impl_->obstacle_count.data(); }
const float* BatchEnv::obstacle_vx() const { return impl_->obstacle_vx.data(); }
const float* BatchEnv::obstacle_vy() const { return impl_->obstacle_vy.data(); }
const std::int32_t* BatchEnv::traffic_first() const { return impl_->traffic_first.data(); }
const std::int32_t* BatchEnv::traffic_counts() const { return impl_->traffic_count.data(); }
int BatchEnv::max_traffic() const { return impl_->env.dims.max_traffic; }
const colregs::Result* BatchEnv::encounter_results() const {
  return impl_->encounter_result.data();
}
const std::int32_t* BatchEnv::encounter_counts() const { return impl_->encounter_count.data(); }
const State& BatchEnv::state() const { return impl_->state; }
const std::int32_t* BatchEnv::episode_steps() const { return impl_->steps.data(); }
const float* BatchEnv::step_terms() const { return impl_->terms.data(); }

}  // namespace usv

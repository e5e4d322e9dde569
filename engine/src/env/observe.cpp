// The observation of one world (docs/environment.md#observation-sec-34): the lidar cast and
// pooled into sectors, noise on what the policy sees only, and the navigation entries, scaled per
// the spec.
#include "env/env_impl.hpp"
#include "scene/scene_lidar.hpp"
#include "sensors/lidar_faults.hpp"

#include "usv/fast_math.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace usv {

void BatchEnv::Impl::update_near_list(int w, Scratch& s) {
  const Real x = state.hull_x[w], y = state.hull_y[w];
  const Real dx = x - near_x[w], dy = y - near_y[w];
  if (dx * dx + dy * dy < kNearSkin * kNearSkin) return;
  near_x[w] = x, near_y[w] = y;
  detail::gather_elements(*env.scene, x, y, env.lidar.max_range + kNearSkin, s.query);
  const int n = static_cast<int>(s.query.candidates.size());
  near_count[w] = n <= kNearCapacity ? n : -1;
  if (n <= kNearCapacity) {
    std::copy_n(s.query.candidates.data(), n,
                near_list.data() + static_cast<std::size_t>(w) * kNearCapacity);
  }
}

void BatchEnv::Impl::cast_world(int w, Scratch& s) {
  const Real x = state.hull_x[w], y = state.hull_y[w], psi = state.hull_psi[w];
  if (env.scene) update_near_list(w, s);  // the hull contact test after it reads it too
  if (env.lidar_backend == LidarBackend::kBox2D) {
    s.box2d->set_poses(obstacles_of(w));
    s.box2d->cast(x, y, psi, s.scan);
    return;
  }
  detail::cast_lidar(env.lidar, obstacles_of(w), x, y, psi, s.scan);
  if (!env.scene) return;
  if (near_count[w] < 0) {
    detail::cast_scene(env.lidar, *env.scene, x, y, psi, s.query, s.scan);
  } else {
    detail::cast_elements(env.lidar, *env.scene, x, y, psi,
                          near_list.data() + static_cast<std::size_t>(w) * kNearCapacity,
                          near_count[w], s.scan);
  }
}

void BatchEnv::Impl::observe(int w, Scratch& s) {
  const detail::LidarModel& lidar = env.lidar;
  cast_world(w, s);
  const int num_features = env.dims.num_features;
  float* truth = true_features.data() + static_cast<std::size_t>(w) * num_features;
  detail::pool_sectors(lidar, s.scan, s.scan.ranges.data(), truth);
  const float* seen = truth;
  // Noise changes what the policy observes only: returns are perturbed before pooling, beams
  // without a return stay at max range (there is no point to perturb).
  // the returns themselves change under noise, dropouts and quantisation: pooled again; the
  // water's returns land on the pooled sectors
  const SensorSpec& sensors = env.sensors;
  const bool noisy = world_noise_sigma[w] > 0;
  const bool per_return = noisy || sensors.lidar_dropout > 0 || sensors.lidar_resolution > 0;
  if (per_return) {
    if (noisy) {
      Rng rng(env.seed, state.world_key[w], state.world_episode[w],
              static_cast<std::uint32_t>(steps[w]), RngStream::kSensorNoise);
      detail::add_noise(lidar, world_noise_sigma[w], s.scan, [&rng] { return rng.normal(); });
    } else {
      detail::copy_returns(lidar, s.scan);
    }
    if (sensors.lidar_dropout > 0 || sensors.lidar_resolution > 0) lose_returns(w, s);
    detail::pool_sectors(lidar, s.scan, s.scan.noisy.data(), s.noisy_features.data());
    seen = s.noisy_features.data();
  }
  if (sensors.surface_returns > 0) {
    if (!per_return) std::copy_n(truth, num_features, s.noisy_features.data());
    add_water_returns(w, s.noisy_features.data());
    seen = s.noisy_features.data();
  }
  float* out = obs.data() + static_cast<std::size_t>(w) * env.dims.obs_dim;
  // with delays the fresh observation joins the history, and the policy reads a delayed one
  const int history = env.dims.history;
  const std::size_t slot = static_cast<std::size_t>(w) * history + steps[w] % std::max(1, history);
  float* fresh = history > 0 ? obs_history.data() + slot * env.dims.obs_dim : out;
  if (env.memory.sectors > 0) {
    const Real* ranges = per_return ? s.scan.noisy.data() : s.scan.ranges.data();
    observe_memory(w, ranges, s.scan, fresh + env.spec.memory_offset);
  }
  detail::clear_scan(lidar, s.scan);
  const std::array<Real, kPoseEntries> pose = measure_pose(w);
  if (history > 0) {
    write_ranges(fresh, seen);  // the navigation entries come from the pose history
  } else {
    write_observation(fresh, pose[0], pose[1], pose[2], pose[3], pose[4], goal_x[w], goal_y[w],
                      seen);
  }
  if (env.spec.targets > 0) observe_targets(w, fresh + env.spec.target_offset);
  if (history > 0) {
    std::copy(pose.begin(), pose.end(), pose_history.data() + slot * kPoseEntries);
    delay_observation(w, out);
  }
  if (env.dims.pilot_lanes > 0) observe_pilots(w, s);
}

// The returns the lidar loses (dark or wet targets) and its range quantisation, before pooling.
void BatchEnv::Impl::lose_returns(int w, Scratch& s) {
  Rng rng(env.seed, state.world_key[w], state.world_episode[w],
          static_cast<std::uint32_t>(steps[w]), RngStream::kLidarFaults);
  detail::drop_and_quantise(env.lidar, env.dropout_rate,
                            static_cast<Real>(env.sensors.lidar_resolution), s.scan,
                            [&rng] { return rng.uniform(); });
}

// The water's returns at this world's sea state, on the pooled features the policy sees.
void BatchEnv::Impl::add_water_returns(int w, Real* seen) {
  Rng rng(env.seed, state.world_key[w], state.world_episode[w],
          static_cast<std::uint32_t>(steps[w]), RngStream::kSurfaceReturns);
  const int sea = world_sea[w];
  const double hs = env.sea_models[sea].water.waves.significant_height;
  detail::add_surface_returns(
      env.lidar, env.surface_rate[sea], static_cast<Real>(hs), seen,
      [&rng] { return rng.uniform(); }, [&rng] { return rng.normal(); });
}

detail::MemoryView BatchEnv::Impl::memory_of(int w) {
  return {memory_stamp.data() + static_cast<std::size_t>(w) * env.dims.memory_cells,
          memory_centre.data() + static_cast<std::size_t>(w) * 2};
}

// The returns the policy sees join the memory (noise included: a real boat remembers what its
// lidar told it), then the memory is read in the body frame.
void BatchEnv::Impl::observe_memory(int w, const Real* ranges, const detail::LidarScan& scan,
                                    float* out) {
  const detail::MemoryModel& m = env.memory;
  const Real x = state.hull_x[w], y = state.hull_y[w], psi = state.hull_psi[w];
  const detail::MemoryView view = memory_of(w);
  if (steps[w] == 0) {
    detail::memory_clear(m, view, x, y);
  } else {
    detail::memory_follow(m, view, x, y);
  }
  detail::memory_insert(m, env.lidar, scan, ranges, x, y, psi, steps[w], view);
  std::array<Real, kMaxMemorySectors> sectors;
  detail::memory_pool(m, view, x, y, psi, steps[w], sectors.data());
  for (int k = 0; k < m.sectors; ++k) {
    out[k] = static_cast<float>(sectors[k]) * env.spec.memory_scale;
  }
}

void BatchEnv::Impl::write_navigation(float* out, Real x, Real y, Real psi, Real u, Real r,
                                      Real to_x, Real to_y) const {
  const Real dx = to_x - x, dy = to_y - y;
  const ObservationScale& scale = env.spec.scale;
  out[kObsGoalDistance] = std::sqrt(dx * dx + dy * dy) * scale.goal_distance;
  out[kObsGoalBearing] = math::wrap_angle<Real>(math::atan2(dy, dx) - psi) * scale.goal_bearing;
  out[kObsSurge] = u * scale.surge;
  out[kObsYawRate] = r * scale.yaw_rate;
}

void BatchEnv::Impl::write_ranges(float* out, const float* ranges) const {
  const Real scale = env.spec.scale.range;
  for (int f = 0; f < env.dims.num_features; ++f) out[kObsLidar + f] = ranges[f] * scale;
}

void BatchEnv::Impl::write_observation(float* out, Real x, Real y, Real psi, Real u, Real r,
                                       Real to_x, Real to_y, const float* ranges) const {
  write_navigation(out, x, y, psi, u, r, to_x, to_y);
  write_ranges(out, ranges);
}

}  // namespace usv

// Policy traffic vessels (docs/traffic.md#policy-vessels): second boats of the scenario's vessel
// model in lanes of a State of their own, stepped by the same dynamics in the same sea, observed
// as the boat is observed (the boat then one of the obstacles they see), and steered by the
// pilot of their entry (usv/traffic_pilot.hpp). A policy vessel that arrives at its goal or comes
// within the collision range of anything stops where it is, as an anchored boat.
#include "env/env_impl.hpp"
#include "sensors/lidar.hpp"

#include "usv/dynamics.hpp"
#include "usv/error.hpp"
#include "usv/fast_math.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace usv {
namespace {

bool piloted(const detail::TrafficVessel& v) { return v.lane >= 0; }
bool steering(const detail::TrafficVessel& v) {
  return piloted(v) && v.mode != detail::TrafficMode::kDone;
}

}  // namespace

// After the world's own reset: every lane of the world begins an episode in its water, a drawn
// policy vessel at its start and speed (jets settled at full push), an undrawn lane at rest.
void BatchEnv::Impl::begin_pilots(int w) {
  const int lanes = env.dims.pilot_lanes;
  const Model& sea = env.sea_models[world_sea[w]];
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles + traffic_first[w];
  const detail::TrafficVessel* vessels =
      traffic_vessel.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
  int vessel_of_lane[kMaxTrafficVessels];
  std::fill_n(vessel_of_lane, lanes, -1);
  for (int k = 0; k < traffic_count[w]; ++k) {
    if (piloted(vessels[k])) vessel_of_lane[vessels[k].lane] = k;
  }
  for (int j = 0; j < lanes; ++j) {
    WorldStart start;
    const int k = vessel_of_lane[j];
    if (k >= 0) {
      start.x = obstacle_x[o + k], start.y = obstacle_y[o + k], start.psi = obstacle_yaw[o + k];
      start.u = vessels[k].speed;
      start.push = vessels[k].speed > 0 ? 1 : 0;
    }
    reset_companion(sea, pilots, w * lanes + j, start, state, w);
  }
  std::fill_n(pilot_obs.data() + static_cast<std::size_t>(w) * lanes * env.dims.obs_dim,
              static_cast<std::size_t>(lanes) * env.dims.obs_dim, 0.0f);
}

// The vessels' slots follow their boats: pose and velocity over ground (hull_u, hull_v are over
// ground); a stopped one keeps its slot, at rest.
void BatchEnv::Impl::place_piloted(int w) {
  const int lanes = env.dims.pilot_lanes;
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles + traffic_first[w];
  const detail::TrafficVessel* vessels =
      traffic_vessel.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
  for (int k = 0; k < traffic_count[w]; ++k) {
    if (!piloted(vessels[k])) continue;
    if (!steering(vessels[k])) {
      obstacle_vx[o + k] = obstacle_vy[o + k] = 0;
      continue;
    }
    const int a = w * lanes + vessels[k].lane;
    const Real psi = pilots.hull_psi[a], u = pilots.hull_u[a], v = pilots.hull_v[a];
    Real s, c;
    math::sincos<Real>(psi, s, c);
    obstacle_x[o + k] = pilots.hull_x[a];
    obstacle_y[o + k] = pilots.hull_y[a];
    obstacle_yaw[o + k] = math::wrap_angle<Real>(psi);
    obstacle_vx[o + k] = u * c - v * s;
    obstacle_vy[o + k] = u * s + v * c;
  }
}

// Each steering vessel's observation as observe() writes the boat's: the lidar cast from its
// pose against the world's obstacles with its own slot holding the boat, noise on its returns,
// its goal, surge and yaw rate, and the target channel with the boat among the targets. Its
// noise comes from a key of its own per (world, episode, step), drawn in vessel order.
void BatchEnv::Impl::observe_pilots(int w, Scratch& s) {
  const int lanes = env.dims.pilot_lanes, obs_dim = env.dims.obs_dim;
  const std::size_t base = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  detail::TrafficVessel* vessels =
      traffic_vessel.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
  Rng rng(env.seed, state.world_key[w], state.world_episode[w],
          static_cast<std::uint32_t>(steps[w]), RngStream::kPilotSensors);
  const detail::LidarModel& lidar = env.lidar;
  const int num_features = env.dims.num_features;
  for (int k = 0; k < traffic_count[w]; ++k) {
    detail::TrafficVessel& vessel = vessels[k];
    if (!steering(vessel)) continue;
    const int a = w * lanes + vessel.lane;
    const Real x = pilots.hull_x[a], y = pilots.hull_y[a], psi = pilots.hull_psi[a];
    // its own slot holds the boat for the cast, then itself again: the world is this thread's
    const std::size_t own = base + traffic_first[w] + k;
    const detail::ObstacleShape own_shape = obstacle_shape[own];
    const Real own_x = obstacle_x[own], own_y = obstacle_y[own], own_yaw = obstacle_yaw[own];
    obstacle_shape[own] = env.traffic->boat;
    obstacle_x[own] = state.hull_x[w], obstacle_y[own] = state.hull_y[w];
    obstacle_yaw[own] = state.hull_psi[w];
    detail::cast_lidar(lidar, obstacles_of(w), x, y, psi, s.scan);
    obstacle_shape[own] = own_shape;
    obstacle_x[own] = own_x, obstacle_y[own] = own_y, obstacle_yaw[own] = own_yaw;
    detail::pool_sectors(lidar, s.scan, s.scan.ranges.data(), s.view_features.data());
    const Real nearest =
        *std::min_element(s.view_features.data(), s.view_features.data() + num_features);
    const Real* seen = s.view_features.data();
    if (world_noise_sigma[w] > 0) {
      detail::add_noise(lidar, world_noise_sigma[w], s.scan, [&rng] { return rng.normal(); });
      detail::pool_sectors(lidar, s.scan, s.scan.noisy.data(), s.noisy_features.data());
      seen = s.noisy_features.data();
    }
    detail::clear_scan(lidar, s.scan);
    float* out = pilot_obs.data() + static_cast<std::size_t>(a) * obs_dim;
    write_observation(out, x, y, psi, pilots.hull_u[a], pilots.hull_r[a], vessel.goal_x,
                      vessel.goal_y, seen);
    if (env.spec.targets > 0) {
      const colregs::Ship self = detail::own_ship(x, y, psi, pilots.hull_u[a], pilots.hull_v[a]);
      fill_targets(w, self, psi, k, true, rng, out + env.spec.target_offset);
    }
    const Real to_goal = std::hypot(vessel.goal_x - x, vessel.goal_y - y);
    if (nearest < env.reward.collision_range || to_goal < env.reward.goal_radius) {
      vessel.mode = detail::TrafficMode::kDone;
    }
  }
}

// Written as diverged() is, so that a NaN fails every bound.
bool BatchEnv::Impl::pilots_diverged(int w) const {
  const DivergenceLimits& l = env.limits;
  const detail::TrafficVessel* vessels =
      traffic_vessel.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
  for (int k = 0; k < traffic_count[w]; ++k) {
    if (!steering(vessels[k])) continue;
    const int a = w * env.dims.pilot_lanes + vessels[k].lane;
    const bool sane = std::abs(pilots.hull_u[a]) <= l.max_speed &&
                      std::abs(pilots.hull_v[a]) <= l.max_speed &&
                      std::abs(pilots.hull_r[a]) <= l.max_yaw_rate && pilots.hull_x[a] >= l.min_x &&
                      pilots.hull_x[a] <= l.max_x && pilots.hull_y[a] >= l.min_y &&
                      pilots.hull_y[a] <= l.max_y && std::isfinite(pilots.hull_psi[a]);
    if (!sane) return true;
  }
  return false;
}

// Before the step: every entry's pilot acts on its lanes' observations of the last step (one
// call over all worlds), lanes without a steering vessel hold (0, 0), and the boats move one
// action period in their own State.
void BatchEnv::Impl::drive_pilots() {
  const int lanes = env.dims.pilot_lanes, obs_dim = env.dims.obs_dim;
  const int worlds = config.num_worlds;
  const std::vector<TrafficVesselSpec>& entries = env.traffic->spec.vessels;
  for (std::size_t e = 0; e < entries.size(); ++e) {
    if (entries[e].motion != TrafficMotion::kPolicy) continue;
    if (!pilot_of_entry[e]) {
      throw InputError(entries[e].policy_where +
                       ": no pilot steers this policy vessel: the env was built without one "
                       "(BatchEnv::set_traffic_pilot; usv's commands attach the policy file)");
    }
    const int first = env.traffic->first_lane[e], width = entries[e].count.max;
    const std::size_t row = static_cast<std::size_t>(obs_dim);
#pragma omp parallel for schedule(static) num_threads(config.num_threads)
    for (int w = 0; w < worlds; ++w) {
      std::memcpy(pilot_rows.data() + static_cast<std::size_t>(w) * width * row,
                  pilot_obs.data() + (static_cast<std::size_t>(w) * lanes + first) * row,
                  sizeof(float) * width * row);
    }
    pilot_of_entry[e]->act(pilot_rows.data(), worlds * width, obs_dim, pilot_entry_actions.data());
#pragma omp parallel for schedule(static) num_threads(config.num_threads)
    for (int w = 0; w < worlds; ++w) {
      std::memcpy(pilot_actions.data() + (static_cast<std::size_t>(w) * lanes + first) * 2,
                  pilot_entry_actions.data() + static_cast<std::size_t>(w) * width * 2,
                  sizeof(float) * width * 2);
    }
  }
#pragma omp parallel for schedule(static) num_threads(config.num_threads)
  for (int w = 0; w < worlds; ++w) {
    bool held[kMaxTrafficVessels] = {};
    const detail::TrafficVessel* vessels =
        traffic_vessel.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
    for (int k = 0; k < traffic_count[w]; ++k) {
      if (steering(vessels[k])) held[vessels[k].lane] = true;
    }
    for (int j = 0; j < lanes; ++j) {
      if (held[j]) continue;
      float* action = pilot_actions.data() + (static_cast<std::size_t>(w) * lanes + j) * 2;
      action[0] = action[1] = 0;
    }
  }
  step_dynamics(env.model, pilots, pilot_actions.data(), config.num_threads);
}

void BatchEnv::set_traffic_pilot(int entry, std::shared_ptr<TrafficPilot> pilot) {
  Impl& m = *impl_;
  const int entries = m.env.traffic ? static_cast<int>(m.env.traffic->spec.vessels.size()) : 0;
  if (entry < 0 || entry >= entries ||
      m.env.traffic->spec.vessels[entry].motion != TrafficMotion::kPolicy || !pilot) {
    throw InputError("env: set_traffic_pilot: entry " + std::to_string(entry) + " of " +
                     std::to_string(entries) +
                     " [[traffic.vessels]] is not a policy vessel's, or the pilot is null");
  }
  m.pilot_of_entry[entry] = std::move(pilot);
}

int BatchEnv::pilot_lanes() const { return impl_->env.dims.pilot_lanes; }
const State& BatchEnv::pilot_state() const { return impl_->pilots; }
const float* BatchEnv::pilot_observations() const { return impl_->pilot_obs.data(); }

}  // namespace usv

// A world's traffic in the env (docs/traffic.md): vessels drawn after the layout into the
// world's obstacle slots, moved before each observation, the boat's encounter with each scored
// every step (usv/colregs.hpp), and the target channel of the observation.
#include "env/env_impl.hpp"

#include "usv/fast_math.hpp"
#include "usv/rng.hpp"
#include "usv/target_channel.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace usv {

detail::TrafficSlots BatchEnv::Impl::traffic_slots(int w) {
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles + traffic_first[w];
  const std::size_t t = static_cast<std::size_t>(w) * env.dims.max_traffic;
  return detail::TrafficSlots{{obstacle_shape.data() + o, obstacle_x.data() + o,
                               obstacle_y.data() + o, obstacle_yaw.data() + o},
                              obstacle_vx.data() + o,
                              obstacle_vy.data() + o,
                              traffic_vessel.data() + t};
}

// After the layout: the vessels follow its slots, and encounters are placed from the boat's
// start and its course to the goal.
void BatchEnv::Impl::begin_traffic(int w, const detail::EpisodeStart& e) {
  const int layout_count = env.generator ? obstacle_count[w] : env.dims.num_fixed;
  traffic_first[w] = layout_count;
  const detail::TrafficFrame frame{e.start_x, e.start_y,
                                   math::atan2(e.goal_y - e.start_y, e.goal_x - e.start_x)};
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  const detail::ObstacleView layout{obstacle_shape.data() + o, obstacle_x.data() + o,
                                    obstacle_y.data() + o, obstacle_yaw.data() + o, layout_count};
  const int limit = config.world_traffic_limit.empty() ? -1 : config.world_traffic_limit[w];
  const int n =
      detail::draw_traffic(*env.traffic, env.seed, state.world_key[w], state.world_episode[w],
                           frame, layout, limit, traffic_slots(w));
  traffic_count[w] = n;
  obstacle_count[w] = layout_count + n;
  const std::size_t t = static_cast<std::size_t>(w) * env.dims.max_traffic;
  std::fill_n(encounter.data() + t, env.dims.max_traffic, colregs::Tracker{});
}

namespace {

// gym-auv's COLREG closeness (Meyer et al., IEEE Access 8:165344, 2020) decays by gamma = 0.07
// per unit of range in the starboard sector (0 to 112.5 deg, where the boat gives way) and 0.09
// elsewhere: the starboard length is 0.09 / 0.07 times the other.
constexpr double kStarboardSector = 112.5 * kPi / 180;  // [rad] clockwise from the bow
constexpr double kStarboardLength = 0.09 / 0.07;        // [-] of colregs_closeness_length

double closeness(const RewardSpec& r, const colregs::Ship& own, const colregs::Ship& target) {
  if (colregs::closest_approach(own, target).tcpa <= 0) return 0;  // opening: no threat
  const double bearing = colregs::relative_bearing(own, target);
  const double length =
      r.colregs_closeness_length * (bearing <= kStarboardSector ? kStarboardLength : 1.0);
  return std::exp(-std::hypot(target.x - own.x, target.y - own.y) / length);
}

}  // namespace

detail::ColregsStep BatchEnv::Impl::step_traffic(int w) {
  const colregs::Ship own = detail::own_ship(state.hull_x[w], state.hull_y[w], state.hull_psi[w],
                                             state.hull_u[w], state.hull_v[w]);
  const Real time = static_cast<Real>(steps[w]) * env.traffic->dt;
  const detail::TrafficSlots slots = traffic_slots(w);
  if (env.dims.pilot_lanes > 0) place_piloted(w);
  detail::move_traffic(*env.traffic, time, own, state.water_current_x[w], state.water_current_y[w],
                       traffic_count[w], slots);
  colregs::Tracker* trackers =
      encounter.data() + static_cast<std::size_t>(w) * env.dims.max_traffic;
  const RewardSpec& r = env.reward;
  const colregs::Params& rules = env.traffic->rules;
  const bool scored = r.colregs_violation_reward != 0 || r.colregs_closeness_reward != 0;
  detail::ColregsStep out;
  for (int k = 0; k < traffic_count[w]; ++k) {
    const colregs::Ship target = detail::vessel_ship(slots, k);
    const std::uint32_t before = scored ? colregs::committed_violations(trackers[k], rules) : 0;
    colregs::track(trackers[k], rules, time, own, target);
    if (!scored) continue;
    const std::uint32_t fresh = colregs::committed_violations(trackers[k], rules) & ~before;
    out.violations += std::popcount(fresh);
    out.closeness += closeness(r, own, target);
  }
  return out;
}

void BatchEnv::Impl::close_encounters(int w) {
  const std::size_t t = static_cast<std::size_t>(w) * env.dims.max_traffic;
  for (int k = 0; k < traffic_count[w]; ++k) {
    encounter_result[t + k] = colregs::finish(encounter[t + k], env.traffic->rules);
  }
  encounter_count[w] = traffic_count[w];
}

// The target channel: the nearest vessels in range, nearest first, in the body frame; noise and
// dropout from the world's (episode, step) key, on what the policy sees only.
void BatchEnv::Impl::observe_targets(int w, float* out) const {
  const colregs::Ship own = detail::own_ship(state.hull_x[w], state.hull_y[w], state.hull_psi[w],
                                             state.hull_u[w], state.hull_v[w]);
  Rng rng(env.seed, state.world_key[w], state.world_episode[w],
          static_cast<std::uint32_t>(steps[w]), RngStream::kTargetNoise);
  fill_targets(w, own, state.hull_psi[w], -1, false, rng, out);
}

void BatchEnv::Impl::fill_targets(int w, const colregs::Ship& own, Real psi, int skip,
                                  bool with_boat, Rng& rng, float* out) const {
  const TargetChannelSpec& channel = scenario.observation.targets;
  const int slots = channel.count;
  std::fill_n(out, slots * kTargetFeatures, 0.0f);
  if (!env.traffic || (traffic_count[w] == 0 && !with_boat)) return;
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles + traffic_first[w];
  // the candidates: the world's vessels, then (for a policy vessel) the boat
  colregs::Ship ships[kMaxTrafficVessels + 1];
  int candidates = 0;
  for (int k = 0; k < traffic_count[w]; ++k) {
    if (k == skip) continue;
    ships[candidates++] = colregs::Ship{obstacle_x[o + k], obstacle_y[o + k], obstacle_yaw[o + k],
                                        obstacle_vx[o + k], obstacle_vy[o + k]};
  }
  if (with_boat) {
    ships[candidates++] = detail::own_ship(state.hull_x[w], state.hull_y[w], state.hull_psi[w],
                                           state.hull_u[w], state.hull_v[w]);
  }
  int order[kMaxTrafficVessels + 1];
  Real distance[kMaxTrafficVessels + 1];
  const int n = detail::nearest_targets(own, ships, candidates, channel.range, order, distance);
  const TargetScale& scale = env.spec.target_scale;
  Real s, c;
  math::sincos<Real>(psi, s, c);
  int filled = 0;
  for (int j = 0; j < n && filled < slots; ++j) {
    if (channel.dropout > 0 && rng.uniform() < channel.dropout) continue;
    colregs::Ship target = ships[order[j]];
    if (channel.position_sigma > 0) {
      target.x += channel.position_sigma * rng.normal();
      target.y += channel.position_sigma * rng.normal();
    }
    if (channel.velocity_sigma > 0) {
      target.vx += channel.velocity_sigma * rng.normal();
      target.vy += channel.velocity_sigma * rng.normal();
    }
    detail::target_entries(own, s, c, target, scale, channel.tcpa_horizon,
                           out + filled * kTargetFeatures);
    ++filled;
  }
}

}  // namespace usv

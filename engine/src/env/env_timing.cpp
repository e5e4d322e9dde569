// The deployed system's observation delays (docs/environment.md#timing): each world keeps the
// fresh observations and hull poses of its last dims.history steps; the policy reads the ranges
// and the target channel of the step their delay ago, and the navigation entries of the pose
// interpolated at the pose delay (the pose comes at 50 Hz, between the action periods' samples).
#include "env/env_impl.hpp"

#include "usv/fast_math.hpp"

#include <algorithm>
#include <cmath>

namespace usv {

void compile_timing(const ScenarioSpec& scenario, const EnvConfig& config, EnvModel& m) {
  const double period = m.spec.action_period;
  const TimingSpec& t = scenario.timing;
  const auto periods = [period](const Range& r) { return Range{r.min / period, r.max / period}; };
  m.timing = TimingModel{periods(t.lidar_delay), periods(t.pose_delay), periods(t.targets_delay)};
  double longest = std::max({t.lidar_delay.max, t.pose_delay.max, t.targets_delay.max});
  // the worlds' own delays, checked before the env is compiled (check_world_overrides)
  for (const double d : config.world_observation_delay) longest = std::max(longest, d);
  // the slots of the delay rounded to whole periods, and one more for the pose's interpolation;
  // a noisy pose without delays keeps this step's measurement for set_goal
  const int measured = scenario.sensors.noisy_pose() ? 1 : 0;
  m.dims.history =
      longest > 0 ? static_cast<int>(std::ceil(longest / period - 1e-9)) + 2 : measured;
}

void BatchEnv::Impl::draw_delays(int w, std::uint32_t episode) {
  float* d = observation_delay.data() + static_cast<std::size_t>(w) * 3;
  if (!config.world_observation_delay.empty() && config.world_observation_delay[w] >= 0) {
    const double periods = config.world_observation_delay[w] / env.spec.action_period;
    d[0] = static_cast<float>(std::round(periods));
    d[1] = static_cast<float>(periods);
    d[2] = d[0];
    return;
  }
  Rng rng(env.seed, state.world_key[w], episode, 0, RngStream::kTiming);
  const auto draw = [&rng](const Range& r) {
    return r.max > r.min ? rng.uniform(r.min, r.max) : r.min;
  };
  d[0] = static_cast<float>(std::round(draw(env.timing.lidar)));
  d[1] = static_cast<float>(draw(env.timing.pose));
  d[2] = static_cast<float>(std::round(draw(env.timing.targets)));
}

std::array<Real, kPoseEntries> BatchEnv::Impl::navigation_pose(int w) const {
  if (env.dims.history == 0) {
    return {state.hull_x[w], state.hull_y[w], state.hull_psi[w], state.hull_u[w], state.hull_r[w]};
  }
  const int k = steps[w], history = env.dims.history;
  const double at = std::max(0.0, k - static_cast<double>(observation_delay[3 * w + 1]));
  const int i = static_cast<int>(at);
  const Real f = static_cast<Real>(at - i);
  const auto slot = [&](int step) {
    return pose_history.data() +
           (static_cast<std::size_t>(w) * history + step % history) * kPoseEntries;
  };
  const Real* a = slot(i);
  const Real* b = slot(std::min(i + 1, k));
  std::array<Real, kPoseEntries> pose;
  for (int e = 0; e < kPoseEntries; ++e) pose[e] = a[e] + f * (b[e] - a[e]);
  pose[2] = a[2] + f * math::wrap_angle<Real>(b[2] - a[2]);  // the heading the short way round
  return pose;
}

void BatchEnv::Impl::delay_observation(int w, float* out) const {
  const int k = steps[w], history = env.dims.history, obs_dim = env.dims.obs_dim;
  const float* delay = observation_delay.data() + static_cast<std::size_t>(w) * 3;
  const auto fresh = [&](float periods) {
    const int step = std::max(0, k - static_cast<int>(periods));
    return obs_history.data() + (static_cast<std::size_t>(w) * history + step % history) * obs_dim;
  };
  const EnvSpec& spec = env.spec;
  const float* ranges = fresh(delay[0]);
  std::copy_n(ranges + kObsLidar, env.dims.num_features, out + kObsLidar);
  if (env.memory.sectors > 0) {
    std::copy_n(ranges + spec.memory_offset, spec.memory_sectors, out + spec.memory_offset);
  }
  if (spec.targets > 0) {
    std::copy_n(fresh(delay[2]) + spec.target_offset, spec.targets * kTargetFeatures,
                out + spec.target_offset);
  }
  const std::array<Real, kPoseEntries> p = navigation_pose(w);
  write_navigation(out, p[0], p[1], p[2], p[3], p[4], goal_x[w], goal_y[w]);
}

}  // namespace usv

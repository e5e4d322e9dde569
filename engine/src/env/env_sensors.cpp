// The boat's own sensors as the observation sees them (docs/environment.md#sensors): GNSS
// position with white noise and a drifting bias, compass heading, speed over ground and gyro
// yaw rate, each with its noise; the true pose stays the reward's and the expert's. And the
// vessel itself drawn per episode (docs/environment.md#vessel-variation).
#include "env/env_impl.hpp"

#include <cmath>

namespace usv {

void compile_sensors(const ScenarioSpec& scenario, EnvModel& m) {
  m.sensors = scenario.sensors;
  // the bias's first-order Gauss-Markov step over one action period
  m.gnss_bias_decay = std::exp(-m.spec.action_period / scenario.sensors.gnss_bias_time);
  m.dims.gnss_bias = scenario.sensors.gnss_bias_sigma > 0 ? 2 : 0;
  m.dropout_rate = detail::event_rate(scenario.sensors.lidar_dropout);
  m.vessel_variation = scenario.vessel_variation;
}

void compile_surface_rates(EnvModel& m) {
  m.surface_rate.clear();
  for (const Model& sea : m.sea_models) {
    m.surface_rate.push_back(detail::surface_sector_rate(m.lidar, m.sensors.surface_returns,
                                                         sea.water.waves.significant_height));
  }
}

std::array<Real, kPoseEntries> BatchEnv::Impl::measure_pose(int w) {
  std::array<Real, kPoseEntries> pose = {state.hull_x[w], state.hull_y[w], state.hull_psi[w],
                                         state.hull_u[w], state.hull_r[w]};
  const SensorSpec& s = env.sensors;
  if (!s.noisy_pose()) return pose;
  Rng rng(env.seed, state.world_key[w], state.world_episode[w],
          static_cast<std::uint32_t>(steps[w]), RngStream::kPoseNoise);
  // Box-Muller pairs in single precision: both normals of each pair of uniforms
  std::array<Real, 8> n;
  for (int i = 0; i < 8; i += 2) {
    const Real radius = std::sqrt(Real(-2) * std::log(Real(1) - static_cast<Real>(rng.uniform())));
    const Real angle = static_cast<Real>(2 * kPi) * static_cast<Real>(rng.uniform());
    n[i] = radius * std::cos(angle);
    n[i + 1] = radius * std::sin(angle);
  }
  if (s.gnss_bias_sigma > 0) {
    Real* bias = gnss_bias.data() + static_cast<std::size_t>(w) * 2;
    // an episode starts with the bias drawn from its stationary spread, then it wanders
    const double kept = steps[w] == 0 ? 0.0 : env.gnss_bias_decay;
    const double fresh = std::sqrt(1 - kept * kept) * s.gnss_bias_sigma;
    for (int i = 0; i < 2; ++i) bias[i] = static_cast<Real>(kept * bias[i] + fresh * n[5 + i]);
    pose[0] += bias[0], pose[1] += bias[1];
  }
  const double sigma[kPoseEntries] = {s.gnss_sigma, s.gnss_sigma, s.heading_sigma, s.speed_sigma,
                                      s.yaw_rate_sigma};
  for (int e = 0; e < kPoseEntries; ++e) pose[e] += static_cast<Real>(sigma[e] * n[e]);
  return pose;
}

void BatchEnv::Impl::draw_vessel(int w, std::uint32_t episode, WorldStart& start) const {
  VesselVariationSpec v = env.vessel_variation;
  if (!config.world_vessel_spread.empty() && config.world_vessel_spread[w] >= 0) {
    const double s = config.world_vessel_spread[w];
    v.thrust = v.damping = v.mass = v.nozzle = v.lag = Range{1 - s, 1 + s};
  }
  if (!v.varies()) return;
  Rng rng(env.seed, state.world_key[w], episode, 0, RngStream::kVesselVariation);
  const auto draw = [&rng](const Range& r) { return static_cast<Real>(rng.uniform(r.min, r.max)); };
  start.thrust_scale = draw(v.thrust);
  start.damping_scale = draw(v.damping);
  start.mass_scale = draw(v.mass);
  start.nozzle_scale = draw(v.nozzle);
  start.lag_scale = draw(v.lag);
}

}  // namespace usv

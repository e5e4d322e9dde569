// The deployed boat's tables of a scenario file: [timing], [sensors] and [vessel_variation]
// (docs/scenario-format.md#timing-optional, #sensors-optional, #vessel_variation-optional).
#include "scenario/realism_file.hpp"

#include "scenario/generator_file.hpp"

#include <cmath>
#include <string>
#include <string_view>

namespace usv::detail {

// After [step] and [observation]: the command delay is a whole number of physics steps, and the
// target channel's delay needs the channel.
void read_timing(TomlFields t, ScenarioSpec& s) {
  TimingSpec& timing = s.timing;
  timing.lidar_delay = read_range(t, "lidar_delay_s", {}, 0.0, kMaxObservationDelay);
  timing.pose_delay = read_range(t, "pose_delay_s", {}, 0.0, kMaxObservationDelay);
  timing.targets_delay = read_range(t, "targets_delay_s", {}, 0.0, kMaxObservationDelay);
  if (timing.targets_delay.max > 0 && s.observation.targets.count == 0) {
    t.fail("targets_delay_s", "needs the target channel ([observation.targets])");
  }
  const double period = s.step.physics_dt * s.step.substeps;
  timing.command_delay = t.number_or("command_delay_s", 0.0, 0.0, period);
  const long held = std::lround(timing.command_delay / s.step.physics_dt);
  if (held >= s.step.substeps) {
    t.fail("command_delay_s", "rounds to " + std::to_string(held) + " physics steps of " +
                                  std::to_string(s.step.physics_dt) +
                                  " s: must be fewer than the action period's " +
                                  std::to_string(s.step.substeps));
  }
  s.step.command_delay_substeps = static_cast<int>(held);
  t.finish();
}

void read_sensors(TomlFields t, SensorSpec& s) {
  s.gnss_sigma = t.number_or("gnss_sigma_m", 0.0, 0.0, 100.0);
  s.gnss_bias_sigma = t.number_or("gnss_bias_sigma_m", 0.0, 0.0, 100.0);
  s.gnss_bias_time = t.number_or("gnss_bias_time_s", s.gnss_bias_time, 0.1, 1e5);
  s.heading_sigma = t.number_or("heading_sigma_deg", 0.0, 0.0, 90.0) * kDegree;
  s.yaw_rate_sigma = t.number_or("yaw_rate_sigma_dps", 0.0, 0.0, 90.0) * kDegree;
  s.speed_sigma = t.number_or("speed_sigma_mps", 0.0, 0.0, 10.0);
  s.lidar_dropout = t.number_or("lidar_dropout", 0.0, 0.0, 1.0);
  s.lidar_resolution = t.number_or("lidar_resolution_m", 0.0, 0.0, 1.0);
  s.surface_returns = t.number_or("lidar_surface_returns_per_m", 0.0, 0.0, 100.0);
  t.finish();
}

void read_vessel_variation(TomlFields t, VesselVariationSpec& v) {
  const auto factor = [&t](std::string_view key) {
    return read_range(t, key, Range{1, 1}, 0.25, 4.0);
  };
  v.thrust = factor("thrust_scale");
  v.damping = factor("damping_scale");
  v.mass = factor("mass_scale");
  v.nozzle = factor("nozzle_scale");
  v.lag = factor("lag_scale");
  t.finish();
}

}  // namespace usv::detail

// The observation contract a policy file carries for deployment (docs/policy-format.md): the
// scenario's lidar geometry and describe(scenario)'s scales and ring reach.
#include "usvrl/policy/policy_file.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace usv::rl {

ObservationContract observation_contract(const ScenarioSpec& scenario) {
  const EnvSpec env = describe(scenario);
  const LidarSpec& lidar = scenario.lidar;
  ObservationContract c;
  c.present = true;
  c.ring_elevations = lidar.ring_elevations;
  c.sectors = env.sectors;
  c.beams = env.beams;
  c.fan = lidar.fan;
  c.beam_spacing = lidar.beam_spacing;
  c.max_range = env.max_range;
  c.mount_height = lidar.mount_height;
  c.action_period = env.action_period;
  c.ring_reach = env.ring_reach;
  c.scale = env.scale;
  const TargetChannelSpec& targets = scenario.observation.targets;
  if (targets.count > 0) {
    c.target_count = targets.count;
    c.target_range = targets.range;
    c.target_tcpa_horizon = targets.tcpa_horizon;
    c.target_scale = env.target_scale;
  }
  return c;
}

namespace {

bool near(double a, double b) { return std::fabs(a - b) <= 1e-9; }

bool same_lidar(const ObservationContract& c, const LidarSpec& l) {
  if (c.ring_elevations.size() != l.ring_elevations.size()) return false;
  for (std::size_t i = 0; i < c.ring_elevations.size(); ++i) {
    if (!near(c.ring_elevations[i], l.ring_elevations[i])) return false;
  }
  return c.sectors == l.sectors && near(c.fan, l.fan) && near(c.beam_spacing, l.beam_spacing) &&
         near(c.max_range, l.max_range) && near(c.mount_height, l.mount_height);
}

// `lidar` with the contract's geometry; its noise is the scenario's, not the policy's.
LidarSpec with_geometry(const ObservationContract& c, LidarSpec lidar) {
  lidar.ring_elevations = c.ring_elevations;
  lidar.sectors = c.sectors;
  lidar.fan = c.fan;
  lidar.beam_spacing = c.beam_spacing;
  lidar.max_range = c.max_range;
  lidar.mount_height = c.mount_height;
  return lidar;
}

}  // namespace

bool adopt_policy_lidar(const Policy& policy, ScenarioSpec& scenario) {
  const ObservationContract& c = policy.contract;
  if (!c.present || same_lidar(c, scenario.lidar)) return false;
  scenario.lidar = with_geometry(c, scenario.lidar);
  return true;
}

std::vector<std::string> lidar_overrides(const LidarSpec& lidar) {
  const auto text = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", v);
    return std::string(buffer);
  };
  const double degrees = 180 / kPi;
  std::string rings = "lidar.rings_deg = [";
  for (std::size_t i = 0; i < lidar.ring_elevations.size(); ++i) {
    rings += (i > 0 ? ", " : "") + text(lidar.ring_elevations[i] * degrees);
  }
  return {rings + "]",
          "lidar.fan_deg = " + text(lidar.fan * degrees),
          "lidar.beam_spacing_deg = " + text(lidar.beam_spacing * degrees),
          "lidar.sectors = " + std::to_string(lidar.sectors),
          "lidar.max_range_m = " + text(lidar.max_range),
          "lidar.mount_height_m = " + text(lidar.mount_height)};
}

std::vector<std::string> lidar_overrides(const Policy& policy) {
  const ObservationContract& c = policy.contract;
  if (!c.present) return {};
  return lidar_overrides(with_geometry(c, LidarSpec{}));
}

}  // namespace usv::rl

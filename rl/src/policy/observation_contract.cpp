// The observation contract a policy file carries for deployment (docs/policy-format.md): the
// scenario's lidar geometry and describe(scenario)'s scales and ring reach.
#include "usvrl/policy/policy_file.hpp"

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

}  // namespace usv::rl

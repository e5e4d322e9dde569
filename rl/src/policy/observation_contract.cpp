// The observation contract a policy file carries for deployment (docs/policy-format.md): the
// scenario's lidar geometry and describe(scenario)'s scales and ring reach.
#include "usvrl/policy/policy_file.hpp"

#include <cmath>

namespace usv::rl {

ObservationContract observation_contract(const ScenarioSpec& scenario) {
  const EnvSpec env = describe(scenario);
  const LidarSpec& lidar = scenario.lidar;
  ObservationContract c;
  c.present = true;
  c.ring_elevations = lidar.ring_elevations;
  c.sectors = env.sectors;
  // the engine's beam count (sensors/lidar.cpp compile_lidar); the point-cloud tests compare
  // against the engine's own beams, so a drift here fails them
  c.beams = static_cast<int>(std::lround(lidar.fan / lidar.beam_spacing));
  c.fan = lidar.fan;
  c.beam_spacing = lidar.beam_spacing;
  c.max_range = env.max_range;
  c.mount_height = lidar.mount_height;
  c.action_period = env.action_period;
  c.ring_reach = env.ring_reach;
  c.scale = env.scale;
  return c;
}

}  // namespace usv::rl

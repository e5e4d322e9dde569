// The env's contract (usv/env_spec.hpp): observation scaling, action period, ring reach and top
// speed, derived from a scenario once, for the env and every consumer alike.
#include "usv/env_spec.hpp"

#include "sensors/lidar.hpp"

#include <cmath>

namespace usv {

namespace {

ObservationScale observation_scale(const ScenarioSpec& scenario, double top_speed) {
  ObservationScale s;
  if (!scenario.observation.normalize) return s;
  // docs/environment.md#observation-sec-34: each entry about unit size at its typical extreme; the
  // goal distance by the arena's diagonal unless the scenario fixes the scale (a policy that
  // moves between arenas then reads one distance alike in all of them)
  const double distance_scale = scenario.observation.goal_distance_scale > 0
                                    ? scenario.observation.goal_distance_scale
                                    : std::hypot(scenario.arena_width, scenario.arena_height);
  s.goal_distance = static_cast<float>(1.0 / distance_scale);
  s.goal_bearing = static_cast<float>(1.0 / kPi);
  s.surge = static_cast<float>(1.0 / top_speed);
  s.yaw_rate = 1.0f;
  s.range = static_cast<float>(1.0 / scenario.lidar.max_range);
  return s;
}

TargetScale target_scale(const ScenarioSpec& scenario, double top_speed) {
  TargetScale s;
  if (!scenario.observation.normalize) return s;
  const TargetChannelSpec& targets = scenario.observation.targets;
  s.range = static_cast<float>(1.0 / targets.range);
  s.velocity = static_cast<float>(1.0 / top_speed);
  s.time = static_cast<float>(1.0 / targets.tcpa_horizon);
  return s;
}

std::string target_line(const TargetChannelSpec& targets) {
  if (targets.count == 0) return "";
  return "; then " + std::to_string(targets.count) +
         " targets, nearest first, each present, x, y, vx, vy (body frame, relative), dcpa, "
         "tcpa per docs/traffic.md#target-channel";
}

std::string memory_line(const MemorySpec& memory) {
  if (memory.sectors == 0) return "";
  const auto number = [](double v) {
    std::string text = std::to_string(v);
    text.erase(text.find_last_not_of('0') + 1);
    if (text.back() == '.') text.pop_back();
    return text;
  };
  return "; then memory[" + std::to_string(memory.sectors) +
         "]: the nearest lidar return of the last " + number(memory.age) + " s within " +
         number(memory.range) + " m per sector of the full circle, sector 0 astern, on a " +
         number(memory.cell) + " m grid per docs/environment.md#obstacle-memory";
}

std::string layout_line(const ScenarioSpec& scenario) {
  const std::string rings = std::to_string(scenario.lidar.ring_elevations.size());
  const std::string sectors = std::to_string(scenario.lidar.sectors);
  const std::string scaled = scenario.observation.normalize ? "scaled" : "unscaled";
  return "d,theta,u,r,lidar[" + rings + "x" + sectors +
         "]: goal distance, goal bearing (>0 to port), surge speed, yaw rate, then the shortest "
         "range per sector, index 4 + ring * " +
         sectors + " + sector, sector 0 at the starboard edge; " + scaled +
         " per docs/environment.md#observation" + target_line(scenario.observation.targets) +
         memory_line(scenario.observation.memory);
}

// The target fields of entry k (usv/env_spec.hpp kTargetFeatures order).
void add_target_fields(EnvSpec& e, int k) {
  const std::string name = "target" + std::to_string(k) + "_";
  const int at = e.target_offset + k * kTargetFeatures;
  const TargetScale& s = e.target_scale;
  e.observation.push_back({name + "present", "-", at, 1, 1.0f});
  e.observation.push_back({name + "position", "m", at + 1, 2, s.range});
  e.observation.push_back({name + "velocity", "m/s", at + 3, 2, s.velocity});
  e.observation.push_back({name + "dcpa", "m", at + 5, 1, s.range});
  e.observation.push_back({name + "tcpa", "s", at + 6, 1, s.time});
}

}  // namespace

EnvSpec describe(const ScenarioSpec& scenario) {
  const Model model = compile_model(scenario.vessel, scenario.water, scenario.step);
  const detail::LidarModel lidar = detail::compile_lidar(scenario.lidar);
  EnvSpec e;
  e.num_rings = lidar.num_rings;
  e.sectors = lidar.sectors;
  e.beams = lidar.beams;
  e.obs_dim = kObsLidar + e.num_rings * e.sectors;
  e.action_period = scenario.step.physics_dt * scenario.step.substeps;
  e.top_speed = model.top_speed;
  e.max_range = scenario.lidar.max_range;
  e.ring_reach.assign(lidar.ring_limit.begin(), lidar.ring_limit.end());
  e.scale = observation_scale(scenario, model.top_speed);
  e.observation = {
      {"goal_distance", "m", kObsGoalDistance, 1, e.scale.goal_distance},
      {"goal_bearing", "rad", kObsGoalBearing, 1, e.scale.goal_bearing},
      {"surge", "m/s", kObsSurge, 1, e.scale.surge},
      {"yaw_rate", "rad/s", kObsYawRate, 1, e.scale.yaw_rate},
  };
  for (int k = 0; k < e.num_rings; ++k) {
    e.observation.push_back({"lidar_ring" + std::to_string(k), "m", kObsLidar + k * e.sectors,
                             e.sectors, e.scale.range});
  }
  e.targets = scenario.observation.targets.count;
  e.target_scale = target_scale(scenario, model.top_speed);
  e.target_offset = e.obs_dim;
  e.obs_dim += e.targets * kTargetFeatures;
  for (int k = 0; k < e.targets; ++k) add_target_fields(e, k);
  const MemorySpec& memory = scenario.observation.memory;
  e.memory_sectors = memory.sectors;
  e.memory_offset = e.obs_dim;
  e.memory_scale = scenario.observation.normalize ? static_cast<float>(1.0 / memory.range) : 1.0f;
  e.obs_dim += e.memory_sectors;
  if (e.memory_sectors > 0) {
    e.observation.push_back({"memory", "m", e.memory_offset, e.memory_sectors, e.memory_scale});
  }
  e.observation_layout = layout_line(scenario);
  return e;
}

}  // namespace usv

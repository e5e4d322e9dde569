#pragma once
// Shared test scenes: the shipped vessel file and small helpers to drive worlds.

#include "usv/usv.hpp"

#include <string>
#include <vector>

namespace usv::test {

/// The shipped, calibrated USV100 vessel file.
inline VesselSpec usv100() { return load_vessel_file(USV_DEFAULT_VESSEL); }

/// A model of the USV100 in the given wave level (0 = calm).
inline Model usv100_model(int level = 0) {
  WaterSpec water;
  water.waves = wave_level(level);
  return compile_model(usv100(), water);
}

/// A state of `worlds` worlds reset at the origin with `start`.
inline State started_state(const Model& model, int worlds, std::uint64_t seed,
                           const WorldStart& start = {}) {
  State state = make_state(worlds, seed);
  for (int w = 0; w < worlds; ++w) reset_world(model, state, w, start);
  return state;
}

/// The same (push, turn) for every world.
inline std::vector<Real> uniform_actions(int worlds, Real push, Real turn) {
  std::vector<Real> actions(2 * static_cast<std::size_t>(worlds));
  for (int w = 0; w < worlds; ++w) {
    actions[2 * w] = push;
    actions[2 * w + 1] = turn;
  }
  return actions;
}

}  // namespace usv::test

namespace usv::test {

/// The shipped traffic scenarios' folder (scenarios/traffic/).
inline const std::string kTrafficDir = std::string(USV_SCENARIO_DIR) + "/traffic";

/// A shipped scenario by name ("phase1", "phase2", "test"), then `overrides` ("key = value").
inline ScenarioSpec scenario(const std::string& name,
                             const std::vector<std::string>& overrides = {}) {
  return load_scenario_file(resolve_scenario_path(name), overrides);
}

/// Phase 1 emptied of obstacles, in calm water: a blank scene to place things in.
inline ScenarioSpec open_water() {
  ScenarioSpec s = scenario("phase1");
  s.obstacles.clear();
  s.water.waves = wave_level(0);
  return s;
}

inline ObstacleSpec buoy(double x, double y, double radius = 0.3, double height = 0.6) {
  ObstacleSpec o;
  o.kind = ObstacleKind::kBuoy;
  o.x = x, o.y = y, o.radius = radius, o.height = height;
  return o;
}

inline ObstacleSpec reef(double x, double y, double length, double width, double yaw,
                         double height = 0.08) {
  ObstacleSpec o;
  o.kind = ObstacleKind::kReef;
  o.x = x, o.y = y, o.length = length, o.width = width, o.yaw = yaw, o.height = height;
  return o;
}

}  // namespace usv::test

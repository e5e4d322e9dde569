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

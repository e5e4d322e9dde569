#pragma once
/// @file dynamics.hpp
/// The batched vessel step: water-jets, strip-theory hull and wave forces, Eq. (3) with the
/// Munk moment and current, integrated by semi-implicit Euler (docs/physics.md).

#include "usv/model.hpp"
#include "usv/state.hpp"

#include <cstdint>

namespace usv {

/// Applies one action to world w: clips push to [0, 1] and turn to [-1, 1]; a NaN or infinite
/// component refuses the whole action, counts it in world_invalid_actions and keeps the last
/// valid command. Returns false when refused.
bool apply_action(State& state, int w, Real push, Real turn);

/// Advances every world by one action period (model.substeps physics steps). `actions` holds
/// (push, turn) per world, world-major [num_worlds x 2]. Blocks of kLanes worlds go out in
/// dynamic chunks over `num_threads` OpenMP threads, by the loop BatchEnv::step runs too; results
/// are bitwise identical for any thread count and any batch size. Allocates nothing.
void step_dynamics(const Model& model, State& state, const Real* actions, int num_threads);

/// Calm-water surge resistance [N] at surge speed u (the lumped law alone).
Real surge_resistance(const Model& model, Real u);

}  // namespace usv

#pragma once
// Sampling a world's wave components (dynamics/wave_field.cpp).

#include "usv/model.hpp"
#include "usv/state.hpp"

namespace usv::detail {

/// Draws the wave components and Stokes drift of world w for its current episode
/// (state.world_episode[w]) into the state's wave fields, about the mean `direction` [rad].
void sample_waves(const Model& model, State& state, int w, double direction);

}  // namespace usv::detail

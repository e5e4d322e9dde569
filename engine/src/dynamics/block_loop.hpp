#pragma once
// The one loop over lane blocks that advances worlds by an action period: apply each world's
// action, load the block, run the substeps, store it back, then hand the block to the caller
// (the env's drums, lidar, reward and resets). step_dynamics and BatchEnv::step both run it, so
// the determinism tests exercise the env's own path.

#include "dynamics/lane_block.hpp"

#include "usv/dynamics.hpp"

#include <omp.h>

#include <algorithm>

namespace usv::detail {

/// Advances every world of `state` by one action period; `actions` holds (push, turn) per world.
/// `after_block(block)` runs on the thread that stepped the block, right after it is stored.
/// Blocks go out in dynamic chunks of 4 (blocks with resets or hull contacts cost more); each
/// block's arithmetic is the same whichever thread runs it, so results are bitwise identical for
/// any thread count.
template <class Action, class AfterBlock>
void step_lane_blocks(const Model& model, State& state, const Action* actions, int num_threads,
                      AfterBlock&& after_block) {
  const int n = state.num_worlds;
  const int num_blocks = (n + kLanes - 1) / kLanes;
  // more threads than blocks would only add fork/join cost
  const int team = std::max(1, std::min(num_threads, num_blocks));
#pragma omp parallel for schedule(dynamic, 4) num_threads(team)
  for (int block_index = 0; block_index < num_blocks; ++block_index) {
    const int first = block_index * kLanes;
    const int count = std::min(kLanes, n - first);
    LaneBlock block;
    // the previous command acts until the control computer has the new one out
    const int held = model.step.command_delay_substeps;
    if (held > 0) {
      load_block(model, state, first, count, block);
      for (int sub = 0; sub < held; ++sub) substep_block(model, block);
      store_block(block, state);
    }
    for (int w = first; w < first + count; ++w) {
      apply_action(state, w, actions[2 * w], actions[2 * w + 1]);
    }
    load_block(model, state, first, count, block);
    for (int sub = held; sub < model.substeps; ++sub) substep_block(model, block);
    store_block(block, state);
    after_block(block);
  }
}

}  // namespace usv::detail

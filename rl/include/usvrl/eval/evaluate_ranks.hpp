#pragma once
/// @file evaluate_ranks.hpp
/// An evaluation shared out over MPI ranks (docs/distributed.md): the grid's worlds (cells x
/// episodes, evaluate.hpp) split into one contiguous block per rank, whatever the cell count, so
/// one cell's episodes spread over the ranks as well as a sweep's cells. Every rank receives the
/// outcomes of all worlds and sums them in world order, so each result is bitwise the one a
/// single process computes.

#include "usvrl/dist/communicator.hpp"
#include "usvrl/eval/evaluate.hpp"

#include <vector>

namespace usv::rl {

/// evaluate_cells over the ranks of `comm`; every rank returns every cell's result. Traces (of
/// the grid's first spec.traced_episodes worlds, which rank 0 always evaluates) fill `traces` on
/// rank 0 and are left empty elsewhere.
std::vector<EvalResult> evaluate_cells_over_ranks(const ScenarioSpec& scenario,
                                                  Controller& controller,
                                                  const std::vector<EvalCell>& cells,
                                                  const EvalSpec& spec,
                                                  const dist::Communicator& comm,
                                                  std::vector<EpisodeTrace>* traces = nullptr);

/// The first grid world of each rank and the end: rank r evaluates [b[r], b[r + 1]). Even
/// blocks, except that rank 0 keeps at least the first `traced` worlds.
std::vector<int> rank_world_blocks(int total_worlds, int ranks, int traced);

}  // namespace usv::rl

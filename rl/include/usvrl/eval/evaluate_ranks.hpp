#pragma once
/// @file evaluate_ranks.hpp
/// A sweep's cells shared out over MPI ranks (docs/distributed.md): rank r evaluates the r-th of
/// R contiguous blocks of cells, and every rank receives all results in cell order. A cell's
/// episodes are keyed by the episode alone (evaluate.hpp), so each result is bitwise the one a
/// single process computes.

#include "usvrl/dist/communicator.hpp"
#include "usvrl/eval/evaluate.hpp"

#include <string>
#include <vector>

namespace usv::rl {

std::vector<EvalResult> evaluate_cells_over_ranks(const ScenarioSpec& scenario,
                                                  Controller& controller,
                                                  const std::vector<EvalCell>& cells,
                                                  const EvalSpec& spec,
                                                  const dist::Communicator& comm);

/// The results as bytes, and back (every field, exactly).
std::string encode_results(const std::vector<EvalResult>& results);
std::vector<EvalResult> decode_results(const std::string& bytes);

}  // namespace usv::rl

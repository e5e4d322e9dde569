#pragma once
// The evaluation's per-world layer (evaluate.cpp, evaluate_ranks.cpp): what the first episode of
// each world of a grid did, computed for any contiguous range of the grid's worlds, and the
// cells' results summed from all of them in world order. Any split of the worlds (chunks of a
// BatchEnv, MPI ranks) therefore gives the same bits.

#include "usvrl/eval/encounters.hpp"
#include "usvrl/eval/evaluate.hpp"

#include <type_traits>
#include <vector>

namespace usv::rl::detail {

struct WorldOutcome {
  Outcome outcome = Outcome::kNone;
  double episode_return = 0, steps = 0, path_length = 0;
  int collision_kind = -1;        // ObstacleKind of the obstacle hit
  int collision_chart_kind = -1;  // chart scenes: the ChartKind of what was hit
  WorldEncounters encounters;     // with traffic: the boat's encounters (usvrl/eval/encounters.hpp)
};
static_assert(std::is_trivially_copyable_v<WorldOutcome>);  // exchanged as bytes between ranks

/// The cells with the scenario's settings filled in; throws InputError for a bad spec or cell.
std::vector<EvalCell> resolve_cells(const ScenarioSpec& scenario,
                                    const std::vector<EvalCell>& cells, const EvalSpec& spec);

/// Grid worlds [first, first + count) of the resolved cells (world g: episode g % episodes of
/// cell g / episodes), in chunks of spec.chunk_worlds. `traces`, when given, receives the first
/// spec.traced_episodes worlds of the grid that lie in the range, from grid world 0 on.
std::vector<WorldOutcome> run_worlds(const ScenarioSpec& scenario, Controller& controller,
                                     const std::vector<EvalCell>& resolved, const EvalSpec& spec,
                                     int first, int count, std::vector<EpisodeTrace>* traces);

/// Every cell's result from the outcomes of all the grid's worlds, in world order.
std::vector<EvalResult> summarize_cells(const ScenarioSpec& scenario,
                                        const std::vector<EvalCell>& resolved, const EvalSpec& spec,
                                        const std::vector<WorldOutcome>& outcomes,
                                        std::int64_t policy_parameters);

}  // namespace usv::rl::detail

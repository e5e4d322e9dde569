// An evaluation's worlds over ranks (usvrl/eval/evaluate_ranks.hpp).
#include "usvrl/eval/evaluate_ranks.hpp"

#include "world_outcomes.hpp"

#include <algorithm>
#include <cstring>

namespace usv::rl {

std::vector<int> rank_world_blocks(int total_worlds, int ranks, int traced) {
  std::vector<int> b(static_cast<std::size_t>(ranks) + 1);
  for (int r = 0; r <= ranks; ++r) {
    const int even = static_cast<int>(static_cast<long long>(r) * total_worlds / ranks);
    b[r] = r == 0 ? 0 : std::max(even, std::min(traced, total_worlds));
  }
  return b;
}

std::vector<EvalResult> evaluate_cells_over_ranks(
    const ScenarioSpec& scenario, Controller& controller, const std::vector<EvalCell>& cells,
    const EvalSpec& spec, const dist::Communicator& comm, std::vector<EpisodeTrace>* traces) {
  if (comm.size() == 1) return evaluate_cells(scenario, controller, cells, spec, traces);
  const std::vector<EvalCell> resolved = detail::resolve_cells(scenario, cells, spec);
  const int total = static_cast<int>(resolved.size()) * spec.episodes;
  const int traced = traces != nullptr ? std::clamp(spec.traced_episodes, 0, spec.episodes) : 0;
  const std::vector<int> blocks = rank_world_blocks(total, comm.size(), traced);
  const int first = blocks[comm.rank()];
  const std::vector<detail::WorldOutcome> own =
      detail::run_worlds(scenario, controller, resolved, spec, first,
                         blocks[comm.rank() + 1] - first, comm.root() ? traces : nullptr);
  if (!comm.root() && traces != nullptr) traces->clear();
  const std::string bytes(reinterpret_cast<const char*>(own.data()),
                          own.size() * sizeof(detail::WorldOutcome));
  std::vector<detail::WorldOutcome> all;
  all.reserve(static_cast<std::size_t>(total));
  for (const std::string& part : comm.allgather_variable(bytes)) {
    const std::size_t n = part.size() / sizeof(detail::WorldOutcome);
    all.resize(all.size() + n);
    std::memcpy(all.data() + all.size() - n, part.data(), part.size());
  }
  return detail::summarize_cells(scenario, resolved, spec, all, controller.parameter_count());
}

}  // namespace usv::rl

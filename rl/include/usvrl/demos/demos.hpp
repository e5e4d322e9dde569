#pragma once
/// @file demos.hpp
/// Demonstration datasets (Sec. 3.2): complete episodes of (observation, action, reward, done),
/// with the scenario and seed they came from. JSON as the paper stores them, or a compact
/// binary form with a checksum for large sets. Both are validated on load (a truncated,
/// malformed or mismatched file is refused whole, with file and field named) and written
/// atomically. Incomplete episodes are never stored.

#include "usv/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

enum class DemoOutcome : std::uint8_t { kSuccess = 1, kCollision = 2, kLost = 3 };

struct DemoEpisode {
  std::uint64_t seed = 0;
  std::uint32_t world = 0, episode = 0;
  DemoOutcome outcome = DemoOutcome::kSuccess;
  std::vector<float> observations;  // (steps x obs_dim), one row per step
  std::vector<float> actions;       // (steps x 2) policy space: push = (a0 + 1) / 2, turn = a1
  std::vector<float> rewards;       // (steps)
  std::vector<std::uint8_t> dones;  // (steps) 1 on the last step only
  int steps() const { return static_cast<int>(rewards.size()); }
};

struct DemoSet {
  std::string scenario;  // name of the scenario the episodes ran in
  int obs_dim = 0;
  int action_dim = 2;
  std::vector<DemoEpisode> episodes;
  long long transitions() const;
};

/// Checks shapes, finiteness, action bounds and completeness; throws InputError naming
/// `source` and the episode and field.
void validate_demos(const DemoSet& demos, const std::string& source);

/// Writes atomically: JSON for a ".json" path, binary otherwise (docs/demos.md).
void save_demos(const DemoSet& demos, const std::string& path);

/// Reads either form (by content: binary files start with "USVDEMO1"); validates; throws
/// InputError for anything wrong, with nothing returned half-loaded. `expected_obs_dim` > 0
/// refuses a set of another observation size.
DemoSet load_demos(const std::string& path, int expected_obs_dim = 0);

/// Refuses `episodes` expert episodes of `scenario` that the machine cannot hold, before any is
/// run (usv/memory.hpp's require_memory): each counted as long as the scenario's step limit, and
/// with the file image save_demos makes of the set when `file` is not empty (a ".json" file's
/// tree and text, the binary bytes otherwise). InputError names `what`, the flag or argument
/// that asked ("--episodes"), the estimate and what is available. Returns the estimate [B].
std::uint64_t require_demo_memory(const ScenarioSpec& scenario, int episodes,
                                  const std::string& file, const std::string& what);

/// How the expert's episodes ended: every episode that finished while generating, kept or not.
struct ExpertStats {
  int episodes = 0, successes = 0, collisions = 0, lost = 0;
  double success_rate() const {
    return episodes > 0 ? static_cast<double>(successes) / episodes : 0;
  }
};

/// Runs a scripted expert with full knowledge of the map (goal and obstacle positions) through
/// the scenario, driving the same actuators with the same 0.1 s action period, and keeps
/// `episodes` complete episodes (successful ones only when `successes_only`). It plans on a
/// grid of the map and picks each turn by short rollouts of a model of the boat
/// (docs/demos.md). `stats`, when given, receives the outcome counts. Refuses a set the machine
/// cannot hold first (require_demo_memory, naming "demos: episodes").
DemoSet generate_expert_demos(const ScenarioSpec& scenario, int episodes, std::uint64_t seed,
                              bool successes_only = true, int worlds = 16,
                              ExpertStats* stats = nullptr);

}  // namespace usv::rl

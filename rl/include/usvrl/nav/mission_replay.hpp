#pragma once
/// @file mission_replay.hpp
/// One mission recorded for `usv view --replay` (docs/navigation.md#replay): what it needs to
/// rebuild the mission's world (chart and scenario files, seed, world key, mission, step limit)
/// and, per action, the local target it was given, the action taken and the pose it led to. The
/// engine's determinism makes a replay exact: the player re-runs the world with the recorded
/// targets and actions and compares each pose with the recorded one.

#include "usv/chart.hpp"
#include "usv/env.hpp"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace usv::rl::nav {

struct ReplayStep {
  float push = 0, turn = 0;           // env action
  double target_x = 0, target_y = 0;  // [m] the local target set before the action
  bool terminal = false;              // the target was the goal
  bool policy = false;                // the policy chose the action
  double x = 0, y = 0, psi = 0;       // [m], [rad] the hull after the action
};

struct MissionReplay {
  std::string map;       // chart file
  std::string scenario;  // base scenario file
  std::uint64_t seed = 0;
  std::uint32_t world_key = 0;  // RNG key of the mission's world (its index in the run)
  std::int32_t max_steps = 0;   // the run's step limit (episode.max_steps of its scene)
  ChartMission mission;
  std::string controller;
  Outcome outcome = Outcome::kNone;
  std::vector<polygon::Point> planned;  // [m] the first plan
  std::vector<ReplayStep> steps;
};

/// Writes the replay as JSON, atomically.
void save_replay(const MissionReplay& replay, const std::string& path);
/// Reads a replay; InputError naming the file and the field for anything missing or malformed.
MissionReplay load_replay(const std::string& path);

/// Re-runs a replay in a one-world env of `scene` (navigation_scenario of its files).
class ReplayPlayer {
 public:
  ReplayPlayer(const ScenarioSpec& scene, const MissionReplay& replay);
  ~ReplayPlayer();
  /// Sets the next step's target, applies its action; false when the replay is over.
  bool step();
  const BatchEnv& env() const { return *env_; }
  int steps_done() const { return next_; }
  /// [m] the largest distance so far between a replayed and a recorded pose.
  double max_pose_error() const { return max_error_; }
  /// The outcome of the replayed episode (kNone until it ends).
  Outcome outcome() const { return outcome_; }

 private:
  const MissionReplay& replay_;
  std::unique_ptr<BatchEnv> env_;
  int next_ = 0;
  double max_error_ = 0;
  Outcome outcome_ = Outcome::kNone;
};

}  // namespace usv::rl::nav

#pragma once
/// @file mission_runner.hpp
/// `usv navigate`'s engine room (Sec. 4.3): N missions as the N worlds of one BatchEnv stepped
/// in lockstep, each world's episode starting at its mission (EnvConfig::world_mission). Every
/// action each mission's guide tracks its path and sets the world's goal to the local target
/// (BatchEnv::set_goal, terminal only for the mission's goal); the controller then drives:
/// the policy toward that target, pure pursuit at it, or the switching hybrid choosing between
/// them. A mission ends with its world's first episode (success, collision, the step limit) or
/// when its time budget is spent (lost). Everything but the wall-clock planning time is a pure
/// function of the inputs, whatever the thread count.

#include "usvrl/nav/mission_record.hpp"
#include "usvrl/nav/mission_replay.hpp"
#include "usvrl/nav/navigation_settings.hpp"
#include "usvrl/policy/controller.hpp"

#include <functional>

namespace usv::rl::nav {

/// The scene of a run: `base` (vessel, lidar, reward, episode rules) without its own obstacles
/// and generator (the chart is the water), episode.max_steps = `max_steps`, on `chart`
/// (chart_scenario).
ScenarioSpec navigation_scenario(const ScenarioSpec& base, const ChartSpec& chart, int max_steps);

/// Actions mission `m` may take: budget_factor x planned length / top speed + budget_extra.
int mission_budget_steps(const NavigationSettings& settings, double planned_length,
                         double top_speed, double action_period);

struct RunOptions {
  NavigationSettings settings;
  std::uint64_t seed = 1;
  int threads = 1;
  int track_interval = 5;    // [actions] between the track's points
  int target_interval = 50;  // [actions] between the recorded local targets
  int record_mission = -1;   // >= 0: keep this mission's replay
};

struct NavigationRun {
  std::vector<MissionRecord> missions;
  std::uint64_t seed = 0;      // of the run (the worlds' uncharted draws)
  MissionReplay replay;        // of options.record_mission (its steps empty otherwise)
  std::int32_t max_steps = 0;  // the scene's step limit
  std::int64_t steps = 0;      // lockstep actions until the last mission ended
  std::uint64_t hash = 0;      // FNV-1a of every record's outcome and figures and the env state
};

/// Called every 100 lockstep actions: missions ended, of `missions`; the action and the longest
/// budget.
using RunProgress =
    std::function<void(int ended, int missions, std::int64_t step, std::int64_t max_steps)>;

/// Runs `missions` (planned) on `chart` in the scene of `base`; `policy` may be null for the
/// pursuit controller and is checked against the env (InputError for another observation).
NavigationRun run_missions(const ChartSpec& chart, const ScenarioSpec& base,
                           const OccupancyGrid& grid, const std::vector<PlannedMission>& missions,
                           Controller* policy, const RunOptions& options,
                           const RunProgress& progress = {});

}  // namespace usv::rl::nav

#pragma once
/// @file evaluate.hpp
/// Deterministic evaluation of a controller (policy or planner): one episode per world, all
/// worlds in lockstep, counted by outcome (Sec. 4.2). A world's episode is a pure function of
/// (scenario, controller, seed, world key, cell), so results depend neither on the thread count
/// nor on how the worlds are chunked. A sweep evaluates a grid of cells as one batch: cell c's
/// episode e is world c * episodes + e, keyed by e, so every cell meets the same starts, goals,
/// obstacles and wave phases (common random numbers), and a cell equals `usv eval` run with the
/// cell's settings.

#include "usvrl/eval/encounters.hpp"
#include "usvrl/eval/statistics.hpp"
#include "usvrl/policy/controller.hpp"

#include "usv/chart.hpp"
#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

struct EvalSpec {
  int episodes = 100;  // per cell
  std::uint64_t seed = 1;
  int threads = 1;
  int chunk_worlds = 4096;  // at most this many worlds share one BatchEnv
  int traced_episodes = 0;  // of the first cell, recorded when traces are asked for
};

/// One setting of a sweep grid; a negative field keeps the scenario's.
struct EvalCell {
  int wave_level = -1;         // 0..3 (wave_level())
  double noise_variance = -1;  // [m^2] lidar noise per beam
  int vessels = -1;            // traffic vessels per world at most (EnvConfig::world_traffic_limit)
  double latency = -1;  // [s] sensing delay of the observation (EnvConfig::world_observation_delay)
  double vessel_spread = -1;  // [-] of the vessel factors (EnvConfig::world_vessel_spread)
};

struct EvalResult {
  std::string scenario;  // the evaluated scenario's name
  EvalCell cell;         // the setting, resolved: the scenario's where the cell kept it
  int episodes = 0;
  int success = 0, collision = 0, lost = 0;  // success + collision + lost + diverged == episodes
  int diverged = 0;                          // Outcome::kDiverged (docs/environment.md)
  /// collisions by the kind of obstacle hit, indexed by ObstacleKind (buoy, drum, reef, vessel)
  int collisions_by_kind[kNumObstacleKinds] = {};
  // chart scenes: by what the chart calls it (a coastline or pier has no ObstacleKind)
  int collisions_by_chart_kind[kChartKinds] = {};
  double mean_return = 0;  // over the episodes
  double mean_steps = 0;
  Interval success_ci, collision_ci, lost_ci, diverged_ci;  // 95 % Wilson intervals of the rates
  MeanInterval time_to_goal_s;  // [s] over the successful episodes, with its 95 % t interval
  MeanInterval path_length_m;   // [m] over the successful episodes: the hull's travelled path
  std::int64_t policy_parameters = 0;
  /// The boat's COLREG encounters over the episodes (a scenario with [traffic]).
  EncounterSummary encounters;
};

/// What one evaluated episode did, for trajectory pictures (Fig. 16).
struct EpisodeTrace {
  int world = 0;
  Outcome outcome = Outcome::kNone;
  std::vector<float> x, y;  // [m] the hull before every action, the start first
  float goal_x = 0, goal_y = 0;
  std::vector<float> obstacle_x, obstacle_y, obstacle_yaw;  // [m], [rad] at the episode's start
  /// The world's layout at the episode's start (a generator draws one per world and episode).
  double arena_width = 0, arena_height = 0;  // [m]
  std::vector<ObstacleSpec> obstacles;
  /// Traffic: each vessel's position [vessel][step] [m] beside the hull's, and the boat's
  /// encounter with it (usv/colregs.hpp) when the episode ended.
  std::vector<std::vector<float>> vessel_x, vessel_y;
  std::vector<colregs::Result> encounters;
};

/// Runs spec.episodes worlds of each cell with `controller` until each has finished its first
/// episode, and counts that episode's outcome (lost: the step limit). Throws InputError for a
/// bad spec or cell, or when the controller cannot drive the scenario.
std::vector<EvalResult> evaluate_cells(const ScenarioSpec& scenario, Controller& controller,
                                       const std::vector<EvalCell>& cells, const EvalSpec& spec,
                                       std::vector<EpisodeTrace>* traces = nullptr);

/// The scenario as it is: one cell.
EvalResult evaluate(const ScenarioSpec& scenario, Controller& controller, const EvalSpec& spec,
                    std::vector<EpisodeTrace>* traces = nullptr);

/// A policy file's deterministic action; `source` names it in errors.
EvalResult evaluate_policy(const ScenarioSpec& scenario, const Policy& policy, const EvalSpec& spec,
                           const std::string& source = "policy",
                           std::vector<EpisodeTrace>* traces = nullptr);

}  // namespace usv::rl

#pragma once
// Episode starts: obstacle jitter, start pose and goal, drawn from the counter-based RNG keyed by
// (seed, world, episode) with bounded rejection sampling (Sec. 4.2).

#include "geometry/shapes.hpp"

#include "usv/scenario.hpp"

namespace usv {
class Rng;
}

namespace usv::detail {

struct EpisodeStart {
  Real start_x, start_y, start_heading;  // [m], [m], [rad]
  Real goal_x, goal_y;                   // [m]
  bool fallback;                         // rejection sampling failed: the scenario's fallback
};

/// The episode rules and arena that the resets read, compiled from the scenario once.
struct ResetRules {
  EpisodeSpec episode;
  double arena_width = 0, arena_height = 0;  // [m]
  double half_hull = 0;                      // [m] half the hull length (start clearance)
  double half_beam = 0;                      // [m] half the hull beam (feasibility grid)
  double goal_radius = 0;                    // [m] success radius (feasibility)
  std::string source;                        // scenario file, for messages
};
ResetRules compile_reset_rules(const ScenarioSpec& scenario);

/// One draw of start and goal for `layout` in a w x h arena [m] under the episode rules;
/// false after 256 rejected draws.
bool draw_start_goal(const ResetRules& rules, double w, double h, const ObstacleView& layout,
                     Rng& rng, EpisodeStart& out);

struct ResetContext {
  const ResetRules& rules;
  const ObstacleShape* shapes;
  const Real* base_x;  // obstacle positions of the scenario file
  const Real* base_y;
  const Real* base_yaw;
  int num_obstacles;
  EpisodeStart fallback;  // a valid pair for the file's layout (find_fallback)
};

/// A valid start and goal for the file's own layout, searched at compile time; throws InputError
/// naming the scenario when the clearance and distance rules leave none.
EpisodeStart find_fallback(const ResetContext& context);

/// Draws the obstacle layout into (x, y, yaw) and the start and goal for `episode` of `world`.
/// Falls back to the file's layout and a fixed valid pair after 256 rejected draws.
EpisodeStart sample_episode(const ResetContext& context, std::uint64_t seed, std::uint32_t world,
                            std::uint32_t episode, Real* x, Real* y, Real* yaw);

/// The fraction of `samples` reset draws whose goal a boat at `speed` [m/s] can reach within
/// the step limit along the shortest 8-connected grid path around the obstacles (inflated by
/// half the beam), and their mean path-to-straight-line ratio.
struct Feasibility {
  double feasible_fraction = 0;
  double mean_detour = 0;
  double fallback_fraction = 0;
};
Feasibility reset_feasibility(const ResetContext& context, double speed, double action_period,
                              int samples, std::uint64_t seed);

}  // namespace usv::detail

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
  double path_clearance = 0;                 // [m] of a passable path (passage_clearance)
  double goal_radius = 0;                    // [m] success radius (feasibility)
  std::string source;                        // scenario file, for messages
};
ResetRules compile_reset_rules(const ScenarioSpec& scenario);

/// How far a path's centre line must keep off every footprint for a boat to pass [m]: half the
/// beam, or under the hull_or_lidar rule the collision range eta_c (Eq. 14) where that is more,
/// since a lidar beam shorter than it ends the episode: two buoys 0.6 m apart let the hull
/// through, not the rule.
double passage_clearance(const ScenarioSpec& scenario);

/// One draw of start and goal for `layout` in a w x h arena [m] under the episode rules;
/// false after 256 rejected draws.
bool draw_start_goal(const ResetRules& rules, double w, double h, const ObstacleView& layout,
                     Rng& rng, EpisodeStart& out);

/// Whether `start` keeps the episode rules' clearance from every obstacle of `layout`: the
/// start its clearance plus half the hull, the goal its clearance.
bool start_goal_clear(const ResetRules& rules, const ObstacleView& layout,
                      const EpisodeStart& start);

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

/// A path longer than this many straight lines is a detour: the draw asks the boat to go around
/// (a line's gap, a large object), not merely to weave (`usv scenario check`).
inline constexpr double kDetoured = 1.25;

/// The fraction of `samples` reset draws whose goal a boat at `speed` [m/s] can reach within
/// the step limit along the shortest 8-connected grid path around the obstacles (inflated by
/// passage_clearance), and their mean path-to-straight-line ratio.
struct Feasibility {
  double feasible_fraction = 0;
  double mean_detour = 0;
  double detoured_fraction = 0;  // of draws whose path is over kDetoured x the straight line
  double fallback_fraction = 0;
};
Feasibility reset_feasibility(const ResetContext& context, double speed, double action_period,
                              int samples, std::uint64_t seed);

}  // namespace usv::detail

#pragma once
/// @file traffic_targets.hpp
/// The traffic vessels a planner may know of, as an AIS/ARPA-like target list gives them
/// (docs/traffic.md#target-channel): each vessel within a range of the boat, its position,
/// heading and ground velocity, in the boat's body frame. The planners that read traffic
/// (VoPlanner, DwaPlanner with [traffic] predict) read the env's traffic slots through this and
/// nothing else of the map. Hull sizes are not per vessel: a target list carries a ship's
/// dimensions, and here they are bounded by the largest hull the scenario's [traffic] section can
/// draw, so no per-step read of the layout (which allocates) is needed.

#include "usv/env.hpp"
#include "usv/scenario.hpp"
#include "usv/traffic.hpp"

namespace usv::rl {

/// One traffic vessel seen from the boat. Body frame: x forward, y to port, angles CCW.
struct TrafficTarget {
  float x = 0, y = 0;                    // [m] its centre relative to the boat's
  float vx = 0, vy = 0;                  // [m/s] its ground velocity
  float cos_yaw = 1, sin_yaw = 0;        // its heading, from the boat's
  float half_length = 0, half_beam = 0;  // [m] its hull box
  int slot = 0;                          // [-] index among the world's vessels
};

/// The largest hull box [m] the scenario's traffic can draw (0 x 0 without [traffic]).
struct TrafficHull {
  double half_length = 0, half_beam = 0;
};
TrafficHull largest_traffic_hull(const ScenarioSpec& scenario);

/// Writes to `out` (room for kMaxTrafficVessels) the vessels of world w of `env` whose centre is
/// within `range` [m] of the boat's, in slot order, and returns how many. Reads the boat's pose
/// and the vessels' obstacle slots (positions, yaws, ground velocities) only. No allocation.
int gather_traffic(const BatchEnv& env, int w, double range, const TrafficHull& hull,
                   TrafficTarget* out);

/// A lidar return within this [m] of a reported vessel's box is that vessel's: its returns lie on
/// the hull, up to the pooling's spread across a sector and the hull bound's excess.
inline constexpr double kTargetReturnTolerance = 0.3;

/// Drops the points of `x`, `y` (body frame, `count` of them) that lie within `tolerance` [m]
/// of a target's hull box: lidar returns of a vessel the target list already reports, which a
/// planner that predicts the vessel must not keep as a stationary copy. Keeps the order of the
/// rest; returns how many remain.
int drop_target_returns(const TrafficTarget* targets, int num_targets, double tolerance, float* x,
                        float* y, int count);

}  // namespace usv::rl

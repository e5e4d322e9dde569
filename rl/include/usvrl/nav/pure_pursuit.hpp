#pragma once
/// @file pure_pursuit.hpp
/// Local targets along the global path (Sec. 4.3, Fig. 19(b)): a pure-pursuit tracker keeps the
/// boat's progress along the path and picks the point one look-ahead distance further on, the
/// look-ahead growing with speed. The same target steers the jets in the "pursuit alone"
/// controller, by the pure-pursuit law (Coulter, "Implementation of the pure pursuit path
/// tracking algorithm", CMU-RI-TR-92-01, 1992).

#include "usv/polygon.hpp"

#include <vector>

namespace usv::rl::nav {

struct PursuitSettings {
  // L = clamp(L0 + k u): Nav2's regulated pure pursuit scales with speed the same way (2 s of
  // travel); the clamp keeps targets within the 3-20 m goal distances of training (phase 2)
  double look_ahead_min = 3.0;   // [m] L0, also the lower clamp
  double look_ahead_gain = 2.0;  // [s] k
  double look_ahead_max = 12.0;  // [m]
  double search_window = 30.0;   // [m] of path beyond the progress searched for the boat
  // steering: the USV100 settles on 0.72 rad/s of yaw rate per unit of turn at full push
  // (rl/src/planners/expert_planner.cpp's fitted model)
  double yaw_rate_per_turn = 0.72;  // [rad/s]
  double push = 1.0;                // [-] the jets steer only with thrust: always full
  double min_speed = 0.3;           // [m/s] floor of u in the curvature law, from rest
};

/// L = clamp(L0 + k u, L0, L_max) [m] at surge speed u [m/s].
double look_ahead(const PursuitSettings& settings, double u);

/// Where the tracker stands after an update.
struct TrackPoint {
  polygon::Point target;       // [m] the local target
  double progress = 0;         // [m] arc length of the boat's projection on the path
  double target_progress = 0;  // [m] arc length of the target
  double cross_track = 0;      // [m] distance from the boat to the path near its progress
  bool at_end = false;         // the target is the path's last point (the goal)
};

/// Follows one polyline. Progress and target only advance: the boat's projection is searched
/// from the current segment forward, within the search window, so a path that doubles back
/// near itself never pulls the target back.
class PathTracker {
 public:
  /// `path` has at least one point (the waypoints of a Plan).
  PathTracker(std::vector<polygon::Point> path, PursuitSettings settings);

  /// Projects the boat at (x, y) [m], moving at surge speed u [m/s], and picks its target.
  const TrackPoint& update(double x, double y, double u);
  const TrackPoint& last() const { return last_; }
  /// The point at arc length s [m], clamped to the path.
  polygon::Point point_at(double s) const;
  double length() const { return cumulative_.back(); }
  const std::vector<polygon::Point>& path() const { return path_; }

 private:
  std::vector<polygon::Point> path_;
  std::vector<double> cumulative_;  // (points) [m] arc length at each point
  PursuitSettings settings_;
  int segment_ = 0;  // the segment holding the progress
  TrackPoint last_;
};

/// The jets' command (push in [0, 1], turn in [-1, 1], > 0 to port) of the pure-pursuit law:
/// curvature kappa = 2 sin(alpha) / D toward a target at distance D and bearing alpha off the
/// bow, yaw rate r = u kappa, turn = r / yaw_rate_per_turn, clipped; a target abaft the beam
/// turns fully toward it.
struct JetCommand {
  double push = 0, turn = 0;
};
JetCommand pursuit_command(const PursuitSettings& settings, double x, double y, double heading,
                           double u, polygon::Point target);

}  // namespace usv::rl::nav

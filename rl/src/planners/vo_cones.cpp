// The velocity-obstacle planner's candidates (vo.hpp, docs/vo.md#design): each candidate
// velocity against the traffic's velocity obstacles and Kuwata's COLREG constraint, and against
// the lidar's returns as stationary velocity obstacles; the admissible one closest to the
// preferred velocity wins.
#include "usvrl/planners/vo.hpp"

#include "usv/env_spec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::rl {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
// Kuwata's hierarchy as costs: a velocity inside a velocity obstacle ranks below every other,
// and one that breaks a COLREG constraint below every compliant one. The preference cost is at
// most 4 (opposite velocities at top speed) + speed_weight + change_weight (each at most 5).
constexpr double kVoPenalty = 100.0;
constexpr double kColregsPenalty = 20.0;

// Whether moving at w relative to a vessel at p (the line of sight) closes to within `dcpa` of
// it: the constant-velocity CPA test of docs/colregs.md#conventions.
bool at_risk(double px, double py, double wx, double wy, double dcpa) {
  const double w_sq = wx * wx + wy * wy;
  const double tcpa = w_sq > 0 ? (px * wx + py * wy) / w_sq : 0;
  return tcpa >= 0 && std::hypot(px - wx * tcpa, py - wy * tcpa) <= dcpa;
}

// First time t >= 0 at which q + w t comes within r of the origin (kNever if it does not).
double circle_entry(double qx, double qy, double wx, double wy, double r) {
  const double c = qx * qx + qy * qy - r * r;
  if (c <= 0) return 0;
  const double b = qx * wx + qy * wy;
  const double a = wx * wx + wy * wy;
  if (b >= 0 || a == 0) return kNever;  // not closing
  const double disc = b * b - a * c;
  if (disc < 0) return kNever;
  return (-b - std::sqrt(disc)) / a;
}

// First time t >= 0 at which q + w t enters the box [-hx, hx] x [-hy, hy] (slab clipping).
double box_entry(double qx, double qy, double wx, double wy, double hx, double hy) {
  double t0 = 0, t1 = kNever;
  const double q[2] = {qx, qy}, w[2] = {wx, wy}, h[2] = {hx, hy};
  for (int k = 0; k < 2; ++k) {
    if (w[k] == 0) {
      if (std::fabs(q[k]) > h[k]) return kNever;
      continue;
    }
    const double a = (-h[k] - q[k]) / w[k], b = (h[k] - q[k]) / w[k];
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
    if (t0 > t1) return kNever;
  }
  return t0;
}

// First contact of the boat, moving at w relative to a vessel, with the vessel's box
// [-a, a] x [-b, b] grown by r (the Minkowski sum of the box and the boat's disc, Kuwata's
// expanded obstacle): the union of two boxes and four corner discs. q is the boat's position in
// the vessel's frame. Already inside: contact now unless moving away from the vessel's centre.
double rounded_box_entry(double qx, double qy, double wx, double wy, double a, double b, double r) {
  const double ox = std::max(std::fabs(qx) - a, 0.0), oy = std::max(std::fabs(qy) - b, 0.0);
  if (ox * ox + oy * oy <= r * r) return qx * wx + qy * wy < 0 ? 0 : kNever;
  double t = std::min(box_entry(qx, qy, wx, wy, a + r, b), box_entry(qx, qy, wx, wy, a, b + r));
  for (const double cx : {-a, a}) {
    for (const double cy : {-b, b}) t = std::min(t, circle_entry(qx - cx, qy - cy, wx, wy, r));
  }
  return t;
}

}  // namespace

double VoPlanner::severity(double vx, double vy, const TrafficTarget* targets, const VoRole* roles,
                           int count, const BodyPoints& points, double* time_to_collision) const {
  double worst = 0, first = kNever;
  const auto add = [&](double t, double horizon) {
    if (t > horizon) return;
    worst = std::max(worst, 1 - t / horizon);
    first = std::min(first, t);
  };
  // each vessel's velocity obstacle: the boat's relative motion into its grown box within the
  // horizon. A vessel the boat stands on for is expected to keep out of the way (Rule 17(a)):
  // only an imminent contact with its hull counts
  for (int i = 0; i < count; ++i) {
    const TrafficTarget& t = targets[i];
    const bool stand_on = colregs::stands_on(roles[i].encounter);
    const double horizon = stand_on ? settings_.stand_on_horizon : settings_.horizon;
    const double r = own_radius_ + (stand_on ? settings_.stand_on_margin : settings_.margin);
    // the boat relative to the vessel, in the vessel's frame
    const double qx = -t.x, qy = -t.y, wx = vx - t.vx, wy = vy - t.vy;
    const double lqx = t.cos_yaw * qx + t.sin_yaw * qy, lqy = -t.sin_yaw * qx + t.cos_yaw * qy;
    const double lwx = t.cos_yaw * wx + t.sin_yaw * wy, lwy = -t.sin_yaw * wx + t.cos_yaw * wy;
    add(rounded_box_entry(lqx, lqy, lwx, lwy, t.half_length, t.half_beam, r), horizon);
  }
  // the lidar's returns, stationary
  for (std::size_t k = 0; k < points.x.size(); ++k) {
    add(circle_entry(-points.x[k], -points.y[k], vx, vy, static_radius_), settings_.static_horizon);
  }
  *time_to_collision = first;
  return worst;
}

bool VoPlanner::breaks_colregs(double vx, double vy, double heading, const TrafficTarget* targets,
                               const VoRole* roles, const bool* turn_needed, int count) const {
  for (int i = 0; i < count; ++i) {
    if (!colregs::gives_way(roles[i].encounter)) continue;
    // Kuwata's constraint for a vessel the boat gives way to (head-on, crossing give-way,
    // overtaking): with p the line of sight and w the velocity relative to the vessel, a
    // closing w (p.w > 0) to port of p (p x w > 0) passes with the vessel on the boat's
    // starboard side, the wrong side by Rules 14 and 15 (and Kuwata's side for Rule 13).
    // Velocities that open the range are never constrained.
    const TrafficTarget& t = targets[i];
    const double wx = vx - t.vx, wy = vy - t.vy;
    if (t.x * wx + t.y * wy > 0 && t.x * wy - t.y * wx > 0) return true;
    // ours, not Kuwata's: while the way to the goal still leads into the risk of collision, the
    // action must be substantial (Rules 8(b), 16): at least apparent_turn to starboard of the
    // heading the boat had when it took the role
    if (turn_needed[i] &&
        std::remainder(roles[i].heading - heading, 2 * kPi) < settings_.apparent_turn - 1e-9) {
      return true;
    }
  }
  return false;
}

VoChoice VoPlanner::choose_with(const float* observation, const TrafficTarget* targets,
                                const VoRole* roles, int count, double previous,
                                BodyPoints& points) const {
  // the stationary obstacles: the lidar's returns less those of the reported vessels, which
  // their velocity obstacles already cover where they will be
  lidar_points(lidar_, observation, points);
  const int kept = drop_target_returns(targets, count, kTargetReturnTolerance, points.x.data(),
                                       points.y.data(), static_cast<int>(points.x.size()));
  points.x.resize(kept);
  points.y.resize(kept);
  // the preferred velocity: toward the goal at cruise speed
  const double bearing = std::remainder(observation[kObsGoalBearing] / scale_angle_, 2 * kPi);
  const double cruise = std::min(settings_.cruise_speed, top_speed_);
  const double px = cruise * std::cos(bearing), py = cruise * std::sin(bearing);
  // the give-way vessels the preferred velocity conflicts with: it would bring the boat within
  // the risk DCPA (the risk of collision persists, Rule 16's "keep well clear"), or pass them on
  // the wrong side
  bool turn_needed[kMaxTrafficVessels] = {};
  for (int i = 0; i < count && settings_.colregs; ++i) {
    if (!colregs::gives_way(roles[i].encounter) || settings_.apparent_turn <= 0) continue;
    if (roles[i].altered) continue;  // made: the velocity obstacle and the side keep it clear
    const TrafficTarget& t = targets[i];
    const bool no_turn[1] = {false};
    turn_needed[i] = at_risk(t.x, t.y, px - t.vx, py - t.vy, settings_.risk_dcpa) ||
                     breaks_colregs(px, py, bearing, &t, roles + i, no_turn, 1);
  }
  const double top_sq = top_speed_ * top_speed_;
  VoChoice best;
  double best_cost = kNever;
  // the preferred velocity first, then the grid; the lowest cost wins, the first on ties
  for (int c = -1; c < static_cast<int>(candidate_heading_.size()); ++c) {
    const double heading = c < 0 ? bearing : candidate_heading_[c];
    const double speed = c < 0 ? cruise : candidate_speed_[c];
    const double vx = speed * std::cos(heading), vy = speed * std::sin(heading);
    double time_to_collision = kNever;
    const double sev = severity(vx, vy, targets, roles, count, points, &time_to_collision);
    const bool breaks =
        settings_.colregs && breaks_colregs(vx, vy, heading, targets, roles, turn_needed, count);
    // the distance to the preferred velocity, and more for a change of speed than of course
    // and a cost of leaving the last choice: a velocity obstacle's two sides are often near
    // equally good, and turning to one, then the other, ends inside it
    const double dx = vx - px, dy = vy - py, ds = speed - cruise;
    const double change =
        std::isnan(previous) ? 0 : std::remainder(heading - previous, 2 * kPi) / kPi;
    const double cost = (dx * dx + dy * dy + settings_.speed_weight * ds * ds) / top_sq +
                        settings_.change_weight * change * change + (breaks ? kColregsPenalty : 0) +
                        (sev > 0 ? kVoPenalty * (1 + sev) : 0);
    if (cost >= best_cost) continue;
    best_cost = cost;
    best.heading = heading;
    best.speed = speed;
    best.admissible = sev == 0;
    best.compliant = !breaks;
    best.time_to_collision = sev > 0 ? time_to_collision : -1;
  }
  return best;
}

}  // namespace usv::rl

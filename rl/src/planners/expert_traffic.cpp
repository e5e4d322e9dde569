// The expert's costs of traffic vessels (expert_traffic.hpp).
#include "planners/expert_traffic.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::expert {
namespace {

// Gaps to a vessel's box are measured from the hull centre, where the lidar sits: Eq. 14 ends
// the episode at 0.5 m, and a vessel closes at up to twice the boat's speed, so the expert keeps
// more room than around a buoy (kHardGap 0.85 m there).
constexpr double kVesselHardGap = 1.2;     // [m]
constexpr double kVesselSoftGap = 3.0;     // [m]
constexpr double kVesselSoftWeight = 0.5;  // [m of path per m^2 and step]
// Past the horizon: the approach the final course leads to within kCpaTime, charged below
// kSafeCpa (centre to centre, the scoring's risk distance of 4 hull lengths).
constexpr double kCpaTime = 15.0;    // [s]
constexpr double kSafeCpa = 5.0;     // [m]
constexpr double kCpaWeight = 2.0;   // [m of path per m^2]
constexpr double kWrongSide = 6.0;   // [m of path] a give-way passing on the wrong side
constexpr double kHoldWeight = 8.0;  // [m of path per rad] off the course the role asks for
// A give-way alters course to starboard by this and holds it until the vessels have passed: the
// "early and substantial action" of Rule 16, readily apparent (Rule 8: the scoring's 30 degrees),
// as the rule-following traffic does it.
constexpr double kGiveWayTurn = 35.0 * kPi / 180;  // [rad]
// Rule 17(b): a stand-on acts on its own once this close (the scoring's immediate danger).
constexpr double kCloseQuarters = 5.0;  // [m]
// A give-way is released once the run to the goal passes this clear (centre to centre): the
// expert's own safe approach (kSafeCpa) and a metre for the boat's turn back onto it.
constexpr double kReleaseCpa = kSafeCpa + 1.0;  // [m]
// Rule 13 asks an overtaking vessel only to keep clear until past: it is released at the
// scoring's overtaking clearance (2 hull lengths) and a margin.
constexpr double kReleaseOvertaking = 3.5;  // [m]
// A stand-on is released this far outside the scoring's stand-on DCPA: the two estimate the
// vessel's motion alike but not to the centimetre.
constexpr double kReleaseMargin = 1.0;  // [m]
// A released crossing stand-on may still not turn to port beyond the scoring's limit (15 deg).
constexpr double kPortAllowance = 12.0 * kPi / 180;  // [rad]

struct Approach {
  double dcpa, tcpa;  // [m], [s]
  double rx, ry;      // [m] the vessel relative to the boat at the CPA
};

Approach approach(const Footprint& v, const RolloutEnd& e) {
  const double vx = e.u * std::cos(e.psi), vy = e.u * std::sin(e.psi);
  const double px = v.x + v.vx * e.t - e.x, py = v.y + v.vy * e.t - e.y;
  const double wx = v.vx - vx, wy = v.vy - vy;
  const double w2 = wx * wx + wy * wy;
  const double t = w2 > 1e-12 ? std::clamp(-(px * wx + py * wy) / w2, 0.0, kCpaTime) : 0.0;
  const double rx = px + wx * t, ry = py + wy * t;
  return Approach{std::hypot(rx, ry), t, rx, ry};
}

// Whether the boat crosses the vessel's heading line ahead of its bow (Rule 15): between now
// (x0, y0) and the rollout's end, or on the final course within kCpaTime.
bool crosses_ahead(const Footprint& v, const RolloutEnd& e, double x0, double y0) {
  const double speed = std::hypot(v.vx, v.vy);
  if (speed < 1e-6) return false;
  const double tx = v.vx / speed, ty = v.vy / speed;  // the vessel's track
  const auto frame = [&](double px, double py, double t, double& along, double& lateral) {
    const double rx = px - (v.x + v.vx * t), ry = py - (v.y + v.vy * t);
    along = rx * tx + ry * ty;
    lateral = -rx * ty + ry * tx;
  };
  double along0, lateral0, along, lateral;
  frame(x0, y0, 0, along0, lateral0);
  frame(e.x, e.y, e.t, along, lateral);
  if ((lateral0 < 0) != (lateral < 0) && along > 0) return true;
  const double wx = e.u * std::cos(e.psi) - v.vx, wy = e.u * std::sin(e.psi) - v.vy;
  const double w_lateral = -wx * ty + wy * tx, w_along = wx * tx + wy * ty;
  if (w_lateral == 0 || (lateral < 0) == (w_lateral < 0)) return false;  // not closing the line
  const double t = -lateral / w_lateral;
  return t <= kCpaTime && along + w_along * t > 0;
}

// The wrong side for a give-way: head-on, the vessel on the boat's starboard hand at the CPA
// (Rule 14: port to port); crossing, the boat ahead of the vessel's bow (Rule 15).
bool wrong_side(const Vessel& v, const RolloutEnd& e, const Approach& a, double x0, double y0) {
  if (v.role == colregs::Encounter::kHeadOn) {
    return a.tcpa > 0 && std::cos(e.psi) * a.ry - std::sin(e.psi) * a.rx < 0;
  }
  if (v.role == colregs::Encounter::kCrossingGiveWay) return crosses_ahead(v.hull, e, x0, y0);
  return false;
}

}  // namespace

bool role_binds(const Vessel& v, const Pose& boat, double goal_x, double goal_y, double top_speed,
                double t, double stand_on_dcpa) {
  if (colregs::gives_way(v.role)) {
    const RolloutEnd run{boat.x, boat.y, std::atan2(goal_y - boat.y, goal_x - boat.x), top_speed,
                         0};
    const Approach a = approach(v.hull, run);
    // an overtaking run may cut ahead of a slow vessel bound the same way: its track often
    // leads past the goal
    const double clear =
        v.role == colregs::Encounter::kOvertaking ? kReleaseOvertaking : kReleaseCpa;
    return a.tcpa > 0 && (a.dcpa < clear || wrong_side(v, run, a, boat.x, boat.y));
  }
  if (!colregs::stands_on(v.role)) return false;
  const double dt = t - v.t0;
  const colregs::Ship track{v.x0 + v.vx0 * dt, v.y0 + v.vy0 * dt, 0, v.vx0, v.vy0};
  const colregs::Ship target{v.hull.x, v.hull.y, v.hull.yaw, v.hull.vx, v.hull.vy};
  const colregs::Cpa cpa = colregs::closest_approach(track, target);
  return cpa.tcpa >= 0 && cpa.dcpa <= stand_on_dcpa + kReleaseMargin;
}

VesselStep vessel_step(const std::vector<Vessel>& vessels, double x, double y, double t) {
  VesselStep out;
  for (const Vessel& v : vessels) {
    const Footprint& f = v.hull;
    const double fx = f.x + f.vx * t, fy = f.y + f.vy * t;
    const double reach = f.bound + kVesselSoftGap;
    if ((x - fx) * (x - fx) + (y - fy) * (y - fy) > reach * reach) continue;
    const double g = footprint_gap(f, fx, fy, x, y);
    if (g < kVesselHardGap) {
      out.hit = true;
      return out;
    }
    if (g < kVesselSoftGap)
      out.penalty += kVesselSoftWeight * (kVesselSoftGap - g) * (kVesselSoftGap - g);
  }
  return out;
}

double vessel_end_cost(const std::vector<Vessel>& vessels, const RolloutEnd& end, double x0,
                       double y0) {
  double cost = 0;
  for (const Vessel& v : vessels) {
    const double range = std::hypot(v.hull.x - x0, v.hull.y - y0);
    // beyond the detection range the boat keeps its course: a vessel is an encounter, with a
    // role, only from there on, as the scoring sees it
    if (!v.detected) continue;
    const Approach a = approach(v.hull, end);
    const bool stand_on = colregs::stands_on(v.role);
    if (stand_on) {
      // Rule 17: hold course; in close quarters act, but not by turning to port (17(c))
      const double off = std::remainder(end.psi - v.hold_heading, 2 * kPi);  // > 0: to port
      if (v.binds && range > kCloseQuarters) {
        cost += kHoldWeight * std::fabs(off);
        continue;
      }
      // in close quarters free to act but not to port (17(c)); released, a crossing stand-on
      // keeps within the scoring's port limit
      if (v.binds) {
        cost += kHoldWeight * std::max(0.0, off);
      } else if (v.role == colregs::Encounter::kCrossingStandOn) {
        cost += kHoldWeight * std::max(0.0, off - kPortAllowance);
      }
    }
    if (a.dcpa < kSafeCpa) cost += kCpaWeight * (kSafeCpa - a.dcpa) * (kSafeCpa - a.dcpa);
    if (!colregs::gives_way(v.role)) continue;
    if (wrong_side(v, end, a, x0, y0)) cost += kWrongSide;
    if (!v.binds) continue;
    // at least the give-way turn to starboard; a wider one is as good (measured on the training
    // generator: fewer Rule 15 and 16 violations than holding exactly the turn)
    const double off = std::remainder(end.psi - (v.hold_heading - kGiveWayTurn), 2 * kPi);
    cost += kHoldWeight * std::max(0.0, off);
  }
  return cost;
}

}  // namespace usv::rl::expert

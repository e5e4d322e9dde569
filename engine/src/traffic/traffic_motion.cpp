// Moving a world's traffic over one action period (docs/traffic.md#motion-models): tracks follow
// their line or waypoints exactly in time; rule-following vessels decide their role by the same
// classifier the scoring uses (usv/colregs.hpp) and steer at a bounded rate of turn.
#include "traffic/traffic.hpp"

#include "usv/fast_math.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {
namespace {

// Position and velocity on a waypoint track at `time`; past the last waypoint the last leg's
// velocity holds.
void follow_waypoints(const TrafficVesselSpec& v, Real time, Real& x, Real& y, Real& vx, Real& vy) {
  const std::vector<TrafficWaypoint>& p = v.waypoints;
  std::size_t i = 0;
  while (i + 2 < p.size() && time >= p[i + 1].t) ++i;
  const TrafficWaypoint& a = p[i];
  const TrafficWaypoint& b = p[i + 1];
  const double span = b.t - a.t;
  vx = static_cast<Real>((b.x - a.x) / span);
  vy = static_cast<Real>((b.y - a.y) / span);
  const double s = time - a.t;
  x = static_cast<Real>(a.x + (b.x - a.x) * s / span);
  y = static_cast<Real>(a.y + (b.y - a.y) * s / span);
}

// The give-way alteration is held until the boat has passed (its CPA behind), then the vessel
// returns to its course; a stand-on vessel keeps course and speed throughout (Rules 16, 17).
void decide(const TrafficModel& m, const TrafficVesselSpec& spec, const colregs::Ship& self,
            const colregs::Ship& own, TrafficVessel& v) {
  switch (v.mode) {
    case TrafficMode::kCruise:
      // the scoring's detection rule, with the boat as the target: in range, closing, at risk
      v.role = colregs::detect(self, own, m.rules);
      if (v.role == colregs::Encounter::kNone) return;
      v.mode = colregs::gives_way(v.role) ? TrafficMode::kGiveWay : TrafficMode::kStandOn;
      if (v.mode == TrafficMode::kGiveWay) {
        v.steer = math::wrap_angle<Real>(v.course - static_cast<Real>(spec.give_way_turn));
      }
      return;
    case TrafficMode::kStandOn:
    case TrafficMode::kGiveWay:
      if (colregs::closest_approach(self, own).tcpa > 0) return;
      v.mode = TrafficMode::kReturn;
      v.steer = v.course;
      return;
    case TrafficMode::kReturn:
      if (std::abs(math::wrap_angle<Real>(self.heading - v.course)) < Real(1e-3)) {
        v.mode = TrafficMode::kDone;
      }
      return;
    case TrafficMode::kDone:
      return;
  }
}

}  // namespace

colregs::Ship own_ship(Real x, Real y, Real psi, Real u, Real v) {
  Real s, c;
  math::sincos<Real>(psi, s, c);
  return colregs::Ship{x, y, psi, u * c - v * s, u * s + v * c};
}

colregs::Ship vessel_ship(const TrafficSlots& slots, int k) {
  return colregs::Ship{slots.obstacles.x[k], slots.obstacles.y[k], slots.obstacles.yaw[k],
                       slots.vx[k], slots.vy[k]};
}

void move_traffic(const TrafficModel& m, Real time, const colregs::Ship& own, Real cx, Real cy,
                  int count, const TrafficSlots& slots) {
  const Real dt = m.dt;
  for (int k = 0; k < count; ++k) {
    TrafficVessel& v = slots.vessels[k];
    const TrafficVesselSpec& spec = m.spec.vessels[v.entry];
    Real& x = slots.obstacles.x[k];
    Real& y = slots.obstacles.y[k];
    Real& yaw = slots.obstacles.yaw[k];
    if (v.motion == TrafficMotion::kPolicy) continue;
    if (spec.placement == TrafficPlacement::kWaypoints) {
      follow_waypoints(spec, time, x, y, slots.vx[k], slots.vy[k]);
      // a vessel that holds still on a leg keeps its heading
      if (slots.vx[k] != 0 || slots.vy[k] != 0) yaw = math::atan2(slots.vy[k], slots.vx[k]);
      continue;
    }
    if (v.motion == TrafficMotion::kRuleFollowing) {
      decide(m, spec, vessel_ship(slots, k), own, v);
      const Real most = static_cast<Real>(spec.turn_rate) * dt;
      yaw = math::wrap_angle<Real>(yaw +
                                   std::clamp(math::wrap_angle<Real>(v.steer - yaw), -most, most));
    }
    const Real drift = spec.drift ? Real(1) : Real(0);
    Real s, c;
    math::sincos<Real>(yaw, s, c);
    slots.vx[k] = v.speed * c + drift * cx;
    slots.vy[k] = v.speed * s + drift * cy;
    x += slots.vx[k] * dt;
    y += slots.vy[k] * dt;
  }
}

}  // namespace usv::detail

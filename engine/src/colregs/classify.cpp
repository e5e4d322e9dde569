// Encounter geometry and classification (usv/colregs.hpp, docs/colregs.md#classification).
// The thresholds are Xu et al. 2020 (Ocean Engineering 217:107704) as MarWaltz/TUD_RL codes
// them in `_get_COLREG_situation` (VesselFnc.py, MMG_Env.py): degrees, inclusive bounds, the
// first matching class wins, in the order head-on, starboard crossing, port crossing,
// overtaking. The overtaken class mirrors overtaking and is checked last.
#include "colregs/angles.hpp"

#include "usv/colregs.hpp"

#include <cmath>

namespace usv::colregs {
namespace {

using detail::degrees;
using detail::wrap_pi;
using detail::wrap_two_pi;

// Speed component of `a` along the direction `b` moves in (its heading when at rest). TUD_RL
// takes the norm of this projection; the signed value differs only for a vessel moving
// backwards, which should not count as overtaking.
double speed_along(const Ship& a, const Ship& b) {
  const double speed = detail::norm(b.vx, b.vy);
  double ux = std::cos(b.heading), uy = std::sin(b.heading);
  if (speed > 0) ux = b.vx / speed, uy = b.vy / speed;
  return a.vx * ux + a.vy * uy;
}

bool within(double value, double lo, double hi) { return value >= lo && value <= hi; }

// `overtaker` comes up from more than 22.5 deg abaft `ahead`'s beam (Rule 13(b)) on a course
// within 67.5 deg of `ahead`'s, faster along `ahead`'s line of motion.
bool overtakes(const Ship& overtaker, const Ship& ahead) {
  const double sector = degrees(relative_bearing(ahead, overtaker));
  const double crossing = degrees(wrap_pi(course_intersection(overtaker, ahead)));
  return within(sector, 112.5, 247.5) && within(crossing, -67.5, 67.5) &&
         speed_along(overtaker, ahead) > detail::norm(ahead.vx, ahead.vy);
}

}  // namespace

double relative_bearing(const Ship& from, const Ship& to) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (dx == 0 && dy == 0) return 0;
  // the CCW angle of the line of sight, measured back from the heading: clockwise
  return wrap_two_pi(from.heading - std::atan2(dy, dx));
}

double course_intersection(const Ship& own, const Ship& target) {
  return wrap_two_pi(own.heading - target.heading);
}

Encounter classify(const Ship& own, const Ship& target) {
  const double beta = degrees(relative_bearing(own, target));
  const double crossing = degrees(course_intersection(own, target));
  const double beta_signed = beta >= 180 ? beta - 360 : beta;
  if (within(beta_signed, -5, 5) && within(crossing, 175, 185)) return Encounter::kHeadOn;
  if (within(beta, 5, 112.5) && within(crossing, 185, 292.5)) {
    return Encounter::kCrossingGiveWay;
  }
  if (within(beta, 247.5, 355) && within(crossing, 67.5, 175)) {
    return Encounter::kCrossingStandOn;
  }
  if (overtakes(own, target)) return Encounter::kOvertaking;
  if (overtakes(target, own)) return Encounter::kOvertaken;
  return Encounter::kNone;
}

Encounter detect(const Ship& own, const Ship& target, const Params& p) {
  if (detail::norm(target.x - own.x, target.y - own.y) > p.detection_range) {
    return Encounter::kNone;
  }
  // a risk of collision (Rule 7): approaching, and the CPA within the risk distance
  const Cpa cpa = closest_approach(own, target);
  if (cpa.tcpa < 0 || cpa.dcpa > p.risk_dcpa_lengths * p.own_length) return Encounter::kNone;
  return classify(own, target);
}

}  // namespace usv::colregs

// An encounter's violations and 0-1 rule scores at episode end (usv/colregs.hpp,
// docs/colregs.md#flags and #scores). The scores follow Woerner et al. 2019 (Autonomous Robots,
// doi 10.1007/s10514-018-9765-y) with the weights of petterhangerhagen/AIS_processing
// (AutoVerification.py); where we read a term differently, the comment says why.
#include "colregs/angles.hpp"

#include "usv/colregs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::colregs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double clamp01(double v) { return std::clamp(v, 0.0, 1.0); }

double detect_speed(const Tracker& t) { return detail::norm(t.vx0, t.vy0); }

// Woerner's range safety at the CPA: 1 from the safe range, falling by gamma_nm = 0.4 to the
// near-miss range and by gamma_col = 0.6 more to the collision range. The pose term of the
// implementation (weighted 0.5 against the range) is left out: the bearings enter Rules 13-15.
double range_safety(const Params& p, double r) {
  constexpr double kNearMissWeight = 0.4, kCollisionWeight = 0.6;
  const double safe = p.safe_range_lengths * p.own_length;
  const double near = p.near_miss_lengths * p.own_length;
  const double hit = p.collision_lengths * p.own_length;
  if (r >= safe) return 1;
  if (r >= near) return 1 - kNearMissWeight * (safe - r) / (safe - near);
  if (r >= hit) return 1 - kNearMissWeight - kCollisionWeight * (near - r) / (near - hit);
  return 0;
}

// Delayed action (Minne's form): the share of the closing range, detection to CPA, run before
// own's first detectable manoeuvre; 1 without one.
double delay_penalty(const Tracker& t) {
  if (!(t.flags & kTrackerManoeuvred)) return 1;
  const double closing = t.detect_range - t.cpa_range;
  if (closing <= 0) return 0;
  return clamp01((t.detect_range - t.manoeuvre_range) / closing);
}

// Non-apparent manoeuvre (Rule 8): 0.5 (1 - (change / apparent)^2), at least 0, for the
// heading and for the speed reduction; the manoeuvre is apparent when either is, so the
// smaller applies (a simplification of Woerner's Alg. 13 threshold logic).
double not_apparent_turn(const Tracker& t, const Params& p) {
  const double x = std::max(t.port_turn, t.starboard_turn) / p.apparent_turn;
  return 0.5 * std::max(0.0, 1 - x * x);
}
double not_apparent(const Tracker& t, const Params& p) {
  const double speed0 = detect_speed(t);
  double slow = 0.5;
  if (speed0 > 0) {
    const double x = t.slow_down / (p.apparent_slow_down * speed0);
    slow = 0.5 * std::max(0.0, 1 - x * x);
  }
  return std::min(not_apparent_turn(t, p), slow);
}

// Rule 16 (Woerner's give-way score): safety x timeliness x apparency.
double give_way_score(const Tracker& t, const Params& p, double safety) {
  return clamp01(safety * (1 - delay_penalty(t)) * (1 - not_apparent(t, p)));
}

// Rule 14: 1 - 0.6 p_no-starboard - 0.2 p_delay - p_bearing, times 1 - p_non-apparent.
// Woerner's port-to-port term ((sin a + 1)/2)^2 ((sin b + 1)/2)^2 is written for CCW bearings
// (port positive); with our clockwise bearings it is ((1 - sin a)/2)^2 ((1 - sin b)/2)^2, 1 when
// each vessel sees the other abeam to port. The implementation's no-starboard term
// (turn/limit)^4 grows towards the limit and drops to 0 past it, rewarding no turn over a 19 deg
// one; we take 1 - (turn/limit)^4, which falls from 1 (no turn) to 0 at the limit.
double head_on_score(const Tracker& t, const Params& p) {
  const double own_side = (1 - std::sin(t.cpa_bearing)) / 2;
  const double target_side = (1 - std::sin(t.cpa_target_bearing)) / 2;
  const double bearing = 1 - own_side * own_side * target_side * target_side;
  const double x = t.starboard_turn / p.starboard_turn;
  const double no_starboard = x >= 1 ? 0 : 1 - x * x * x * x;
  return clamp01((1 - 0.6 * no_starboard - 0.2 * delay_penalty(t) - bearing) *
                 (1 - not_apparent_turn(t, p)));
}

// Rule 17 (Woerner's Algs. 16-17 as implemented, and Minne's 0.7 port-turn penalty): course
// change penalty up to 0.5 between the detectable and the apparent change, speeding up scales by
// (v0 / v_max)^2, slowing down costs 0.5 dv / v0; only the changes made while the stand-on had
// to hold count.
double stand_on_score(const Tracker& t, const Params& p, double safety, bool turned_port) {
  const double speed0 = detect_speed(t);
  const double turn =
      0.5 * clamp01((t.stand_on_turn - p.manoeuvre_turn) / (p.apparent_turn - p.manoeuvre_turn));
  double faster = 1, slower = 0;
  if (t.stand_on_speed_up > p.manoeuvre_speed_change) {
    const double v_max = speed0 + t.stand_on_speed_up;
    faster = (speed0 / v_max) * (speed0 / v_max);
  }
  if (t.stand_on_slow_down > p.manoeuvre_speed_change && speed0 > 0) {
    slower = 0.5 * std::min(1.0, t.stand_on_slow_down / speed0);
  }
  return clamp01((safety - turn) * faster - slower - 0.7 * (turned_port ? 1 : 0));
}

// The give-way neither made an apparent manoeuvre before immediate danger (to starboard in a
// head-on, Rule 14(a)) nor passed well clear.
bool no_early_action(const Tracker& t, const Params& p) {
  if (!(t.phase == Phase::kPassed || (t.flags & kTrackerStage4))) return false;
  if (t.cpa_range >= p.safe_range_lengths * p.own_length) return false;
  const double turn = t.cls == Encounter::kHeadOn
                          ? t.early_starboard_turn
                          : std::max(t.early_port_turn, t.early_starboard_turn);
  const double speed0 = detect_speed(t);
  const bool slowed = speed0 > 0 && t.early_slow_down >= p.apparent_slow_down * speed0;
  return !(turn >= p.apparent_turn || slowed);
}

std::uint32_t violations(const Tracker& t, const Params& p) {
  std::uint32_t v = 0;
  const bool passed = t.phase == Phase::kPassed;
  // port to port: the target on own port side (bearing in (pi, 2 pi)) at the CPA, as psbmpc
  if (t.cls == Encounter::kHeadOn && passed && !(t.cpa_bearing > kPi)) v |= kRule14NotPortToPort;
  if (t.cls == Encounter::kCrossingGiveWay && (t.flags & kTrackerCrossedAhead)) {
    v |= kRule15CrossedAhead;
  }
  if (gives_way(t.cls) && no_early_action(t, p)) v |= kRule16NoEarlyAction;
  if (t.cls == Encounter::kCrossingStandOn && t.port_turn > p.stand_on_turn) {
    v |= kRule17TurnedPort;
  }
  if (stands_on(t.cls) &&
      (t.stand_on_turn > p.stand_on_turn || t.stand_on_speed_up > p.stand_on_speed_change ||
       t.stand_on_slow_down > p.stand_on_speed_change)) {
    v |= kRule17Manoeuvred;
  }
  if (t.cls == Encounter::kOvertaking &&
      t.cpa_range < p.overtake_clearance_lengths * p.own_length) {
    v |= kRule13TooClose;
  }
  return v;
}

void fill_scores(const Tracker& t, const Params& p, std::uint32_t v, double* score) {
  const double safety = range_safety(p, t.cpa_range);
  switch (t.cls) {
    case Encounter::kHeadOn:
      score[kScoreRule14] = head_on_score(t, p);
      break;
    case Encounter::kCrossingGiveWay:
      score[kScoreRule16] = give_way_score(t, p, safety);
      score[kScoreRule15] = clamp01(score[kScoreRule16] - ((v & kRule15CrossedAhead) ? 0.5 : 0));
      break;
    case Encounter::kOvertaking: {
      // passing ahead: own within 45 deg of the target's bow at the CPA (Woerner's R13)
      const double off_bow = std::fabs(std::remainder(t.cpa_target_bearing, 2 * kPi));
      score[kScoreRule16] = give_way_score(t, p, safety);
      score[kScoreRule13] =
          clamp01(score[kScoreRule16] - (off_bow < p.overtake_ahead_angle ? 0.3 : 0));
      break;
    }
    case Encounter::kCrossingStandOn:
    case Encounter::kOvertaken:
      score[kScoreRule17] = stand_on_score(t, p, safety, (v & kRule17TurnedPort) != 0);
      break;
    case Encounter::kNone:
      break;
  }
}

}  // namespace

std::uint32_t committed_violations(const Tracker& t, const Params& p) {
  return t.phase == Phase::kIdle ? 0 : violations(t, p);
}

Result finish(const Tracker& t, const Params& p) {
  Result r;
  const bool seen = (t.flags & kTrackerSeen) != 0;
  r.min_range = seen ? t.min_range : std::numeric_limits<double>::infinity();
  r.near_miss = seen && t.min_range < p.near_miss_lengths * p.own_length;
  std::fill_n(r.score, kNumScores, kNaN);
  r.cls = t.cls;
  r.detected = t.phase != Phase::kIdle;
  r.passed = t.phase == Phase::kPassed;
  if (!r.detected) {
    r.cpa_range = r.detect_time = r.cpa_time = r.pass_time = kNaN;
    r.cpa_bearing = r.cpa_target_bearing = kNaN;
    return r;
  }
  r.cpa_range = t.cpa_range;
  r.detect_time = t.detect_time;
  r.cpa_time = t.cpa_time;
  r.pass_time = r.passed ? t.pass_time : kNaN;
  r.cpa_bearing = t.cpa_bearing;
  r.cpa_target_bearing = t.cpa_target_bearing;
  r.port_turn = t.port_turn;
  r.starboard_turn = t.starboard_turn;
  r.violations = violations(t, p);
  fill_scores(t, p, r.violations, r.score);
  return r;
}

}  // namespace usv::colregs

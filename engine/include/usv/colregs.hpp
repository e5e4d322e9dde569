#pragma once
/// @file colregs.hpp
/// COLREG encounters between the boat and one traffic vessel (docs/colregs.md): the encounter's
/// geometry, its class after Xu et al. 2020 (Ocean Engineering 217:107704) with the thresholds
/// as coded in MarWaltz/TUD_RL (`VesselFnc.py`, `_get_COLREG_situation`), and the online
/// tracking of one encounter over an episode into rule violations (flags after psbmpc's
/// `colregs_violation_evaluator`) and 0-1 rule scores after Woerner et al. 2019 (Autonomous
/// Robots, doi 10.1007/s10514-018-9765-y). Pure functions of their arguments, double precision,
/// no allocation; safe to call from any thread on distinct trackers.
///
/// Conventions: positions x east, y north [m]; `heading` in rad counter-clockwise from +x (the
/// engine's yaw); velocities over ground [m/s]. COLREG angles (bearings, the course
/// intersection angle) are clockwise, starboard positive, in [0, 2 pi), as the rules and the
/// sources measure them; the conversion happens inside.

#include "usv/real.hpp"

#include <cmath>
#include <cstdint>
#include <type_traits>

namespace usv::colregs {

/// One vessel as the rules see it.
struct Ship {
  double x, y;     // [m] position
  double heading;  // [rad] CCW from +x: where the bow points
  double vx, vy;   // [m/s] velocity over ground
};

/// Bearing [rad] of `to` from `from`, clockwise from `from`'s heading (starboard positive), in
/// [0, 2 pi). 0 when the two positions coincide.
double relative_bearing(const Ship& from, const Ship& to);

/// Course intersection angle C_T [rad] of Xu et al.: `target`'s heading clockwise from `own`'s,
/// in [0, 2 pi) (pi: reciprocal courses).
double course_intersection(const Ship& own, const Ship& target);

/// Closest point of approach at constant velocities.
struct Cpa {
  double dcpa;  // [m] distance at the CPA, centre to centre
  double tcpa;  // [s] time to the CPA; < 0: the CPA is past (the range is opening)
};

/// CPA of `target` relative to `own`. With no relative motion: tcpa = 0 and dcpa = the range.
/// Inline: libusvpolicy builds the target channel with it too.
inline Cpa closest_approach(const Ship& own, const Ship& target) {
  const double rx = target.x - own.x, ry = target.y - own.y;
  const double wx = target.vx - own.vx, wy = target.vy - own.vy;
  const double w2 = wx * wx + wy * wy;
  if (w2 == 0) return Cpa{std::sqrt(rx * rx + ry * ry), 0};
  const double tcpa = -(rx * wx + ry * wy) / w2;
  const double cx = rx + wx * tcpa, cy = ry + wy * tcpa;
  return Cpa{std::sqrt(cx * cx + cy * cy), tcpa};
}

/// The own ship's role in an encounter.
enum class Encounter : std::uint8_t {
  kNone,             // no rule of Part B Section II applies (or not classifiable)
  kHeadOn,           // Rule 14: both alter to starboard
  kCrossingGiveWay,  // Rule 15: the target is on own starboard side; own keeps out of the way
  kCrossingStandOn,  // Rule 15/17: the target is on own port side; own keeps course and speed
  kOvertaking,       // Rule 13: own overtakes the target and keeps out of its way
  kOvertaken,        // Rule 13/17: the target overtakes own; own keeps course and speed
};
inline constexpr int kNumEncounters = 6;
inline constexpr const char* kEncounterNames[kNumEncounters] = {
    "none", "head_on", "crossing_give_way", "crossing_stand_on", "overtaking", "overtaken"};

/// Whether own must keep out of the way (head-on, crossing give-way, overtaking): the scripted
/// traffic's rule for its own role.
constexpr bool gives_way(Encounter e) {
  return e == Encounter::kHeadOn || e == Encounter::kCrossingGiveWay || e == Encounter::kOvertaking;
}
/// Whether own must keep course and speed (crossing stand-on, overtaken; Rule 17).
constexpr bool stands_on(Encounter e) {
  return e == Encounter::kCrossingStandOn || e == Encounter::kOvertaken;
}

/// Own ship's role from the geometry alone (Xu et al. 2020, TUD_RL thresholds; bounds
/// inclusive, first match wins): head-on |beta| <= 5 deg and C_T in [175, 185]; crossing
/// give-way beta in [5, 112.5], C_T in [185, 292.5]; stand-on beta in [247.5, 355], C_T in
/// [67.5, 175]; overtaking when own is in the target's stern sector (alpha in [112.5, 247.5]),
/// |C_T| <= 67.5 and own's velocity along the target's motion exceeds the target's speed;
/// overtaken, the mirror image (our addition). beta: target from own, alpha: own from target,
/// both clockwise. Range and risk are not looked at: see detect().
Encounter classify(const Ship& own, const Ship& target);

/// Parameters of detection, flags and scores. Lengths in units of `own_length` (L) say so in
/// their name; defaults and their sources are in docs/colregs.md.
struct Params {
  double own_length = 1.0;                   // [m] own hull length L
  double detection_range = 50.0;             // [m] an encounter starts within it
  double risk_dcpa_lengths = 4.0;            // [L] ... with tcpa >= 0 and dcpa at most this
  double pass_margin_lengths = 1.0;          // [L] passed: range opening and this past the CPA
  double stage4_range_lengths = 4.0;         // [L] immediate danger: Rule 17(b), Rule 16 deadline
  double stand_on_turn = 15.0 * kPi / 180;   // [rad] stand-on heading change that counts
  double stand_on_speed_change = 0.3;        // [m/s] stand-on speed change that counts
  double stand_on_dcpa_lengths = 4.0;        // [L] stand-on changes count while the DCPA of
                                             // standing on is within this
  double starboard_turn = 20.0 * kPi / 180;  // [rad] a starboard manoeuvre in Rule 14's score
  double apparent_turn = 30.0 * kPi / 180;   // [rad] readily apparent heading change (Rule 8)
  double apparent_slow_down = 0.5;           // [-] readily apparent speed reduction, of own speed
  double manoeuvre_turn = 5.0 * kPi / 180;   // [rad] a detectable manoeuvre starts (delay)
  double manoeuvre_speed_change = 0.1;       // [m/s] ... or with this speed change
  double collision_lengths = 1.0;            // [L] range safety score 0 below it
  double near_miss_lengths = 2.0;            // [L] near miss below it
  double safe_range_lengths = 4.0;           // [L] range safety score 1 from it
  double overtake_clearance_lengths = 2.0;   // [L] Rule 13: closest approach at least this
  double overtake_ahead_angle = 45.0 * kPi / 180;  // [rad] Rule 13 score: own ahead at CPA
  double smoothing_time = 2.0;  // [s] own heading and speed are low-passed before any change
                                // counts: a 1 m hull's swing with every wave is no manoeuvre
};

/// Own ship's role if `target` is an encounter now: within the detection range, approaching
/// (tcpa >= 0) within the risk DCPA, and classify() finds a class; kNone otherwise.
Encounter detect(const Ship& own, const Ship& target, const Params& p);

/// Violations of one encounter, as bits.
enum Violation : std::uint32_t {
  kRule14NotPortToPort = 1u << 0,  // head-on passed with the target not on own port side
  kRule15CrossedAhead = 1u << 1,   // give-way crossed ahead of the target's bow
  kRule16NoEarlyAction = 1u << 2,  // give-way: no apparent manoeuvre before immediate danger
  kRule17TurnedPort = 1u << 3,     // crossing stand-on turned to port
  kRule17Manoeuvred = 1u << 4,     // stand-on changed heading or speed while it had to hold
  kRule13TooClose = 1u << 5,       // overtaking came closer than the clearance
};
inline constexpr int kNumViolations = 6;
inline constexpr const char* kViolationNames[kNumViolations] = {
    "rule14_head_on_not_port_to_port",    "rule15_crossed_ahead",
    "rule16_no_early_substantial_action", "rule17_stand_on_turned_port",
    "rule17_stand_on_manoeuvred",         "rule13_overtaking_too_close"};

/// The 0-1 rule scores of Result::score, in this order.
enum Score : int { kScoreRule13, kScoreRule14, kScoreRule15, kScoreRule16, kScoreRule17 };
inline constexpr int kNumScores = 5;
inline constexpr const char* kScoreNames[kNumScores] = {"rule13", "rule14", "rule15", "rule16",
                                                        "rule17"};

/// Where a tracker is in its encounter.
enum class Phase : std::uint8_t {
  kIdle,    // no encounter yet
  kActive,  // class latched, accumulating
  kPassed,  // the vessels have passed: finished, only the episode's min range still updates
};

/// Tracker::flags bits.
enum TrackerFlag : std::uint32_t {
  kTrackerSeen = 1u << 0,          // track() has been called: min_range is valid
  kTrackerManoeuvred = 1u << 1,    // a detectable manoeuvre began (at manoeuvre_range)
  kTrackerStage4 = 1u << 2,        // the range has been within the immediate-danger range
  kTrackerCrossedAhead = 1u << 3,  // own crossed the target's heading line ahead of it
};

/// The online state of one own/target pair over one episode. Trivially copyable, fixed size,
/// no pointers and no padding (240 bytes: 29 doubles, then 8 bytes of flags, class, phase and
/// two zeroed reserved bytes), so per-world arrays can be hashed bytewise. Tracker{} is idle;
/// reset by assigning Tracker{}. Heading changes are CCW-signed deltas from heading0, kept as
/// magnitudes per side; speeds are over ground.
struct Tracker {
  double detect_time = 0;            // [s] when the class was latched
  double detect_range = 0;           // [m]
  double x0 = 0, y0 = 0;             // [m] own position at detection
  double vx0 = 0, vy0 = 0;           // [m/s] own velocity at detection
  double heading0 = 0;               // [rad] own smoothed heading at detection, CCW
  double port_turn = 0;              // [rad] largest heading change to port since detection
  double starboard_turn = 0;         // [rad] ... to starboard
  double speed_up = 0;               // [m/s] largest speed gain since detection
  double slow_down = 0;              // [m/s] largest speed loss since detection
  double early_port_turn = 0;        // [rad] as port_turn, before immediate danger (stage 4)
  double early_starboard_turn = 0;   // [rad]
  double early_slow_down = 0;        // [m/s]
  double manoeuvre_range = 0;        // [m] range when a detectable manoeuvre began
  double stand_on_turn = 0;          // [rad] largest |heading change| while Rule 17(a) bound
  double stand_on_speed_up = 0;      // [m/s]
  double stand_on_slow_down = 0;     // [m/s]
  double cpa_range = 0;              // [m] smallest range since detection
  double cpa_time = 0;               // [s] when
  double cpa_bearing = 0;            // [rad] target from own then, clockwise
  double cpa_target_bearing = 0;     // [rad] own from target then, clockwise
  double lateral = 0;                // [m] own's offset to the target's port, last step
  double pass_time = 0;              // [s] when the vessels had passed
  double min_range = 0;              // [m] smallest range over the episode
  double last_time = 0;              // [s] of the last track() call
  double smooth_heading = 0;         // [rad] own heading low-passed over smoothing_time
  double smooth_speed = 0;           // [m/s] own speed over ground, likewise
  double speed0 = 0;                 // [m/s] smooth_speed at detection
  std::uint32_t flags = 0;           // TrackerFlag bits
  Encounter cls = Encounter::kNone;  // latched class
  Phase phase = Phase::kIdle;
  std::uint8_t reserved[2] = {};  // zero
};
static_assert(std::is_trivially_copyable_v<Tracker> && std::is_standard_layout_v<Tracker>);
static_assert(sizeof(Tracker) == 29 * sizeof(double) + 8, "Tracker must have no padding");

/// Advances `t` by one step at episode time `time` [s]; call every step in time order. Starts
/// the encounter at the first step detect() finds one (a risky geometry no class covers is
/// re-examined each step), latches the class until the vessels have passed (tcpa < 0 and the
/// range pass_margin past the CPA), accumulates what finish() needs, and keeps the episode's
/// minimum range throughout.
void track(Tracker& t, const Params& p, double time, const Ship& own, const Ship& target);

/// What one pair's episode came to. Trivially copyable, no padding (120 bytes).
struct Result {
  double min_range = 0;           // [m] episode minimum, centre to centre (inf: never tracked)
  double cpa_range = 0;           // [m] encounter's closest approach (NaN: none)
  double detect_time = 0;         // [s] NaN: no encounter
  double cpa_time = 0;            // [s] NaN: no encounter
  double pass_time = 0;           // [s] NaN: not passed
  double cpa_bearing = 0;         // [rad] target from own at the CPA, clockwise (NaN: none)
  double cpa_target_bearing = 0;  // [rad] own from target at the CPA, clockwise (NaN: none)
  double port_turn = 0;           // [rad] own's largest heading change to port (0: none)
  double starboard_turn = 0;      // [rad] ... to starboard
  double score[kNumScores] = {};  // 0..1 per Score; NaN where the rule does not apply
  std::uint32_t violations = 0;   // Violation bits
  Encounter cls = Encounter::kNone;
  bool detected = false;   // an encounter was classified
  bool passed = false;     // ... and finished; false: cut by the episode's end
  bool near_miss = false;  // min_range below near_miss_lengths
};
static_assert(std::is_trivially_copyable_v<Result>);
static_assert(sizeof(Result) == 14 * sizeof(double) + 8, "Result must have no padding");

/// The violation flags `t` has committed so far: Result::violations of finish() now (0 before
/// detection). A flag once set stays set; the COLREG reward counts each as it appears.
std::uint32_t committed_violations(const Tracker& t, const Params& p);

/// The result of `t` at episode end. An encounter the episode cut short (detected, not passed)
/// reports the violations already committed (all but Rule 14's passing side, which needs the
/// pass) and scores that take the closest approach so far as the CPA (docs/colregs.md).
Result finish(const Tracker& t, const Params& p);

}  // namespace usv::colregs

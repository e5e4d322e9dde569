// Tests engine/src/colregs/encounter.cpp and score.cpp: tracks of constructed encounters,
// stepped at 0.1 s, into the latched class, each violation flag and the 0-1 rule scores.
#include "usv/colregs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <type_traits>

namespace usv::colregs {
namespace {

static_assert(std::is_trivially_copyable_v<Tracker>);
static_assert(std::is_trivially_copyable_v<Result>);

constexpr double kDt = 0.1;         // [s]
constexpr double kTurnRate = 30.0;  // [deg/s] how fast a scripted boat turns

// A scripted boat: nautical course [deg clockwise from north], what its pilot asks for.
struct Boat {
  double x, y, course, speed;
  double want_course = course, want_speed = speed;
};

Ship ship(const Boat& b) {
  const double heading = kPi / 2 - b.course * kDegree;
  return Ship{b.x, b.y, heading, b.speed * std::cos(heading), b.speed * std::sin(heading)};
}

void advance(Boat& b) {
  const double turn = std::remainder(b.want_course - b.course, 360.0);
  b.course += std::clamp(turn, -kTurnRate * kDt, kTurnRate * kDt);
  b.speed = b.want_speed;
  const Ship s = ship(b);
  b.x += s.vx * kDt, b.y += s.vy * kDt;
}

// A pilot sets want_course / want_speed from the time, own's tracker and the range.
using Pilot = std::function<void(double time, const Tracker& t, double range, Boat& self)>;
const Pilot kHold = [](double, const Tracker&, double, Boat&) {};
using Watch = std::function<void(const Tracker&, const Ship& own, const Ship& target)>;

Tracker simulate(Boat own, Boat target, const Pilot& own_pilot, const Pilot& target_pilot,
                 double duration, const Watch& watch = {}) {
  const Params p;
  Tracker t{};
  for (int k = 0; k * kDt <= duration; ++k) {
    const double time = k * kDt;
    track(t, p, time, ship(own), ship(target));
    if (watch) watch(t, ship(own), ship(target));
    const double range = std::hypot(target.x - own.x, target.y - own.y);
    own_pilot(time, t, range, own);
    target_pilot(time, t, range, target);
    advance(own);
    advance(target);
  }
  return t;
}

Result run(Boat own, Boat target, const Pilot& own_pilot, const Pilot& target_pilot = kHold,
           double duration = 80) {
  return finish(simulate(own, target, own_pilot, target_pilot, duration), Params{});
}

// Once the encounter is on, steer `course` (and `speed`, when given).
Pilot on_detection(double course, double speed = -1) {
  return [=](double, const Tracker& t, double, Boat& b) {
    if (t.phase != Phase::kActive) return;
    b.want_course = course;
    if (speed >= 0) b.want_speed = speed;
  };
}
Pilot at_time(double from, double course) {
  return [=](double time, const Tracker&, double, Boat& b) {
    if (time >= from) b.want_course = course;
  };
}

bool has(const Result& r, std::uint32_t bit) { return (r.violations & bit) != 0; }

// Applicable scores lie in [0, 1]; the others are NaN.
void expect_scores(const Result& r, std::initializer_list<int> applicable) {
  for (int k = 0; k < kNumScores; ++k) {
    const bool applies = std::find(applicable.begin(), applicable.end(), k) != applicable.end();
    if (!applies) {
      EXPECT_TRUE(std::isnan(r.score[k])) << kScoreNames[k];
      continue;
    }
    EXPECT_GE(r.score[k], 0) << kScoreNames[k];
    EXPECT_LE(r.score[k], 1) << kScoreNames[k];
  }
}

// Own from 30 m south of the origin heading north at 1 m/s; each target meets the origin after
// 30 s too (the Imazu construction).
const Boat kOwnBoat{0, -30, 0, 1};
const Boat kHeadOn{0, 30, 180, 1};
const Boat kFromStarboard{30, 0, 270, 1};
const Boat kFromPort{-30, 0, 90, 1};

TEST(Encounter, HeadOnPortToPortVersusStarboardToStarboard) {
  const Result good = run(kOwnBoat, kHeadOn, on_detection(30));
  const Result bad = run(kOwnBoat, kHeadOn, on_detection(330));
  ASSERT_EQ(good.cls, Encounter::kHeadOn);
  ASSERT_EQ(bad.cls, Encounter::kHeadOn);
  ASSERT_TRUE(good.passed && bad.passed);
  EXPECT_EQ(good.violations, 0u);
  EXPECT_GT(good.cpa_bearing, kPi);  // the target abeam to port
  // passing 13 m clear, the port turn breaks Rule 14 only, not Rule 16's keeping well clear
  EXPECT_EQ(bad.violations, static_cast<std::uint32_t>(kRule14NotPortToPort));
  expect_scores(good, {kScoreRule14});
  expect_scores(bad, {kScoreRule14});
  EXPECT_GT(good.score[kScoreRule14], 0.9);
  EXPECT_LT(bad.score[kScoreRule14], 0.1);
  // the low-passed heading settles on the 30-degree alteration long before the pass
  EXPECT_NEAR(good.starboard_turn, 30 * kDegree, 1e-4);
  EXPECT_NEAR(bad.port_turn, 30 * kDegree, 1e-4);
}

TEST(Encounter, GiveWayAsternVersusAhead) {
  const Result astern = run(kOwnBoat, kFromStarboard, on_detection(60));
  const Result ahead = run(kOwnBoat, kFromStarboard, on_detection(325));
  ASSERT_EQ(astern.cls, Encounter::kCrossingGiveWay);
  ASSERT_EQ(ahead.cls, Encounter::kCrossingGiveWay);
  EXPECT_EQ(astern.violations, 0u);
  EXPECT_EQ(ahead.violations, static_cast<std::uint32_t>(kRule15CrossedAhead));
  expect_scores(astern, {kScoreRule15, kScoreRule16});
  expect_scores(ahead, {kScoreRule15, kScoreRule16});
  EXPECT_GT(astern.score[kScoreRule15], 0.9);
  EXPECT_LE(ahead.score[kScoreRule15], 0.5);  // Woerner's 0.5 ahead penalty
}

TEST(Encounter, GiveWayThatHoldsOnTakesNoEarlyAction) {
  const Result r = run(kOwnBoat, kFromStarboard, kHold, kHold, 40);
  EXPECT_TRUE(has(r, kRule16NoEarlyAction));
  EXPECT_TRUE(r.near_miss);
  EXPECT_LT(r.min_range, 0.1);
  EXPECT_EQ(r.score[kScoreRule16], 0);  // no manoeuvre: full delay, and no safety
}

TEST(Encounter, StandOnThatKeepsCourseIsCompliant) {
  // the target gives way to starboard at once and passes astern
  const Result r = run(kOwnBoat, kFromPort, kHold, at_time(0, 150));
  ASSERT_EQ(r.cls, Encounter::kCrossingStandOn);
  ASSERT_TRUE(r.passed);
  EXPECT_EQ(r.violations, 0u);
  expect_scores(r, {kScoreRule17});
  EXPECT_DOUBLE_EQ(r.score[kScoreRule17], 1);
}

TEST(Encounter, StandOnTurningPortOrStarboardWhileItMustHold) {
  // the target holds on, so the risk stays and own must keep course and speed
  const Result port = run(kOwnBoat, kFromPort, at_time(2, 330));
  const Result starboard = run(kOwnBoat, kFromPort, at_time(2, 30));
  EXPECT_TRUE(has(port, kRule17TurnedPort) && has(port, kRule17Manoeuvred));
  EXPECT_FALSE(has(starboard, kRule17TurnedPort));
  EXPECT_TRUE(has(starboard, kRule17Manoeuvred));
  const Result kept = run(kOwnBoat, kFromPort, kHold, at_time(0, 150));
  EXPECT_LE(port.score[kScoreRule17], 0.3);  // Minne's 0.7 port-turn penalty
  EXPECT_LT(starboard.score[kScoreRule17], kept.score[kScoreRule17]);
}

TEST(Encounter, StandOnMayActInExtremisOrOnceTheRiskIsGone) {
  // Rule 17(b): within the immediate-danger range (4 L) the stand-on may act
  const Pilot late = [](double, const Tracker&, double range, Boat& b) {
    if (range < 3.5) b.want_course = 60;
  };
  const Result extremis = run(kOwnBoat, kFromPort, late);
  EXPECT_FALSE(has(extremis, kRule17Manoeuvred));
  EXPECT_GT(extremis.starboard_turn, 15 * kDegree);
  // the target turned away at once: standing on would pass 21 m clear, so a later turn of
  // own's no longer counts
  const Result resolved = run(kOwnBoat, kFromPort, at_time(15, 40), at_time(0, 150));
  EXPECT_FALSE(has(resolved, kRule17Manoeuvred));
  EXPECT_GT(resolved.starboard_turn, 15 * kDegree);
}

TEST(Encounter, OvertakingTooCloseVersusClear) {
  const Boat own{0, -20, 0, 1};
  const Boat close{1.5, 0, 0, 0.5};
  const Pilot sheer_off = [](double, const Tracker& t, double, Boat& b) {
    if (t.phase == Phase::kActive) b.want_course = b.x > -4 ? 325 : 0;
  };
  const Result tight = run(own, close, kHold);
  const Result wide = run(own, close, sheer_off);
  ASSERT_EQ(tight.cls, Encounter::kOvertaking);
  ASSERT_EQ(wide.cls, Encounter::kOvertaking);
  EXPECT_TRUE(has(tight, kRule13TooClose));
  EXPECT_NEAR(tight.cpa_range, 1.5, 1e-6);
  EXPECT_FALSE(has(wide, kRule13TooClose));
  EXPECT_EQ(wide.violations, 0u);
  expect_scores(tight, {kScoreRule13, kScoreRule16});
  expect_scores(wide, {kScoreRule13, kScoreRule16});
  EXPECT_GT(wide.score[kScoreRule13], tight.score[kScoreRule13] + 0.5);
}

TEST(Encounter, OvertakenHoldsCourseAndSpeed) {
  const Boat own{0, 0, 0, 0.5};
  const Boat overtaker{2, -20, 0, 1};
  const Result held = run(own, overtaker, kHold);
  const Result turned = run(own, overtaker, on_detection(30));
  const Result slowed = run(own, overtaker, on_detection(0, 0.1));  // 0.4 m/s slower
  ASSERT_EQ(held.cls, Encounter::kOvertaken);
  EXPECT_EQ(held.violations, 0u);
  EXPECT_EQ(turned.violations, static_cast<std::uint32_t>(kRule17Manoeuvred));
  EXPECT_EQ(slowed.violations, static_cast<std::uint32_t>(kRule17Manoeuvred));
  expect_scores(held, {kScoreRule17});
  EXPECT_GT(held.score[kScoreRule17], turned.score[kScoreRule17]);
  EXPECT_GT(held.score[kScoreRule17], slowed.score[kScoreRule17]);
}

TEST(Encounter, NearMissAndMinimumRange) {
  const Result r = run(kOwnBoat, Boat{1.5, 30, 180, 1}, kHold);  // both hold on, 1.5 L abeam
  EXPECT_NEAR(r.min_range, 1.5, 1e-6);
  EXPECT_NEAR(r.cpa_range, 1.5, 1e-6);
  EXPECT_NEAR(r.cpa_time, 30, 1e-9);
  EXPECT_TRUE(r.near_miss);
  EXPECT_TRUE(has(r, kRule14NotPortToPort));  // passed starboard to starboard
  EXPECT_FALSE(run(kOwnBoat, kHeadOn, on_detection(30)).near_miss);
}

TEST(Encounter, ClassLatchesWhileTheGeometryChanges) {
  bool changed = false;
  const Watch watch = [&](const Tracker& t, const Ship& own, const Ship& target) {
    if (t.phase != Phase::kActive) return;
    EXPECT_EQ(t.cls, Encounter::kCrossingGiveWay);
    changed = changed || classify(own, target) != t.cls;
  };
  simulate(kOwnBoat, kFromStarboard, on_detection(60), kHold, 80, watch);
  EXPECT_TRUE(changed);  // after the turn the geometry alone would say otherwise
}

TEST(Encounter, PassedEncounterIsFinished) {
  Tracker at_pass{};
  const Watch watch = [&](const Tracker& t, const Ship&, const Ship&) {
    if (t.phase == Phase::kPassed && at_pass.phase != Phase::kPassed) at_pass = t;
  };
  const Tracker end = simulate(kOwnBoat, kHeadOn, on_detection(30), kHold, 80, watch);
  ASSERT_EQ(at_pass.phase, Phase::kPassed);
  EXPECT_GT(at_pass.pass_time, at_pass.cpa_time);
  EXPECT_GT(at_pass.cpa_time, at_pass.detect_time);
  EXPECT_NEAR(at_pass.detect_time, 5, kDt);  // 60 m apart closing at 2 m/s: 50 m after 5 s
  Tracker later = end;
  later.min_range = at_pass.min_range;  // the episode's minimum is the only field that moves
  EXPECT_EQ(std::memcmp(&later, &at_pass, sizeof(Tracker)), 0);
}

TEST(Encounter, EpisodeEndBeforeThePass) {
  const Result cut = run(kOwnBoat, kHeadOn, on_detection(330), kHold, 20);
  EXPECT_TRUE(cut.detected);
  EXPECT_FALSE(cut.passed);
  EXPECT_TRUE(std::isnan(cut.pass_time));
  EXPECT_FALSE(has(cut, kRule14NotPortToPort));  // the passing side is not known yet
  expect_scores(cut, {kScoreRule14});
}

TEST(Encounter, IdleTrackerAndUnclassifiedRisk) {
  const Tracker idle{};
  EXPECT_EQ(idle.phase, Phase::kIdle);
  const Result none = finish(idle, Params{});
  EXPECT_FALSE(none.detected || none.passed || none.near_miss);
  EXPECT_EQ(none.cls, Encounter::kNone);
  EXPECT_EQ(none.violations, 0u);
  EXPECT_TRUE(std::isinf(none.min_range));
  expect_scores(none, {});
  // Imazu case 4: a collision course no class of Xu et al. covers is tracked for range only
  const Result imazu4 = run(kOwnBoat, Boat{-21.2132, -21.2132, 45, 1}, kHold, kHold, 40);
  EXPECT_FALSE(imazu4.detected);
  EXPECT_TRUE(imazu4.near_miss);
  EXPECT_LT(imazu4.min_range, 0.01);
}

TEST(Encounter, TrackingIsBitwiseRepeatable) {
  const Tracker a = simulate(kOwnBoat, kFromStarboard, on_detection(60), kHold, 50);
  const Tracker b = simulate(kOwnBoat, kFromStarboard, on_detection(60), kHold, 50);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof(Tracker)), 0);
  const Result ra = finish(a, Params{}), rb = finish(b, Params{});
  EXPECT_EQ(std::memcmp(&ra, &rb, sizeof(Result)), 0);
}

}  // namespace
}  // namespace usv::colregs

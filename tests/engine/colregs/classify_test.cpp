// Tests engine/src/colregs/classify.cpp: bearings, CPA, and every encounter class of
// usv/colregs.hpp at its Xu et al. 2020 / TUD_RL boundaries.
#include "usv/colregs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace usv::colregs {
namespace {

// A vessel at (east, north) on a nautical course [deg clockwise from north] at `speed`.
Ship nautical(double east, double north, double course_deg, double speed) {
  const double heading = kPi / 2 - course_deg * kDegree;
  return Ship{east, north, heading, speed * std::cos(heading), speed * std::sin(heading)};
}

// Own ship at the origin heading north at 1 m/s.
const Ship kOwn = nautical(0, 0, 0, 1);

// A target at `range` and clockwise bearing `beta_deg` from kOwn; since own heads north, its
// course is the course intersection angle C_T.
Ship target_at(double beta_deg, double crossing_deg, double speed = 1, double range = 30) {
  return nautical(range * std::sin(beta_deg * kDegree), range * std::cos(beta_deg * kDegree),
                  crossing_deg, speed);
}

Encounter own_role(double beta_deg, double crossing_deg, double speed = 1) {
  return classify(kOwn, target_at(beta_deg, crossing_deg, speed));
}

Ship rotated(const Ship& s, double a) {
  const double c = std::cos(a), n = std::sin(a);
  return Ship{c * s.x - n * s.y, n * s.x + c * s.y, s.heading + a, c * s.vx - n * s.vy,
              n * s.vx + c * s.vy};
}

TEST(Colregs, RelativeBearingIsClockwiseFromTheHeading) {
  EXPECT_NEAR(relative_bearing(kOwn, nautical(10, 0, 0, 0)), kPi / 2, 1e-12);  // east: starboard
  EXPECT_NEAR(relative_bearing(kOwn, nautical(-10, 0, 0, 0)), 1.5 * kPi, 1e-12);
  EXPECT_EQ(relative_bearing(kOwn, nautical(0, 10, 0, 0)), 0.0);  // dead ahead, not 2 pi
  const Ship east_bound{0, 0, 0, 1, 0};                           // engine heading 0: east
  EXPECT_NEAR(relative_bearing(east_bound, nautical(0, 10, 0, 0)), 1.5 * kPi, 1e-12);  // port
  EXPECT_NEAR(relative_bearing(east_bound, nautical(0, -10, 0, 0)), kPi / 2, 1e-12);
  const double just_port = relative_bearing(kOwn, nautical(-1e-9, 10, 0, 0));
  EXPECT_GT(just_port, 1.9 * kPi);
  EXPECT_LT(just_port, 2 * kPi);
  EXPECT_EQ(relative_bearing(kOwn, kOwn), 0.0);
}

TEST(Colregs, CourseIntersectionIsTheTargetsCourseClockwiseFromOwn) {
  EXPECT_NEAR(course_intersection(kOwn, nautical(5, 5, 270, 1)), 270 * kDegree, 1e-12);
  EXPECT_NEAR(course_intersection(kOwn, nautical(5, 5, 180, 1)), kPi, 1e-12);
  EXPECT_NEAR(course_intersection(nautical(0, 0, 90, 1), nautical(5, 5, 45, 1)), 315 * kDegree,
              1e-12);
}

TEST(Colregs, ClosestApproachAtConstantVelocity) {
  const Ship still{0, 0, 0, 0, 0};
  const Cpa ahead = closest_approach(still, Ship{10, 5, kPi, -1, 0});
  EXPECT_DOUBLE_EQ(ahead.tcpa, 10);
  EXPECT_DOUBLE_EQ(ahead.dcpa, 5);
  const Cpa past = closest_approach(still, Ship{10, 5, 0, 1, 0});
  EXPECT_DOUBLE_EQ(past.tcpa, -10);
  EXPECT_DOUBLE_EQ(past.dcpa, 5);
  const Cpa together = closest_approach(kOwn, nautical(3, 4, 0, 1));
  EXPECT_EQ(together.tcpa, 0);
  EXPECT_DOUBLE_EQ(together.dcpa, 5);
}

TEST(Colregs, HeadOnWithinFiveDegreesOfTheBowOnReciprocalCourses) {
  EXPECT_EQ(own_role(0, 180), Encounter::kHeadOn);
  EXPECT_EQ(own_role(4.9, 180), Encounter::kHeadOn);
  EXPECT_EQ(own_role(-4.9, 180), Encounter::kHeadOn);
  EXPECT_EQ(own_role(5.1, 180), Encounter::kNone);  // C_T 180 is no crossing either
  EXPECT_EQ(own_role(-5.1, 180), Encounter::kNone);
  EXPECT_EQ(own_role(0, 175.1), Encounter::kHeadOn);
  EXPECT_EQ(own_role(0, 184.9), Encounter::kHeadOn);
  EXPECT_EQ(own_role(0, 174.9), Encounter::kNone);
  EXPECT_EQ(own_role(0, 185.1), Encounter::kNone);
}

TEST(Colregs, CrossingGiveWayWithTheTargetOnStarboard) {
  EXPECT_EQ(own_role(30, 250), Encounter::kCrossingGiveWay);
  EXPECT_EQ(own_role(5.1, 250), Encounter::kCrossingGiveWay);
  EXPECT_EQ(own_role(4.9, 250), Encounter::kNone);
  EXPECT_EQ(own_role(112.4, 250), Encounter::kCrossingGiveWay);
  EXPECT_EQ(own_role(112.6, 250), Encounter::kNone);
  EXPECT_EQ(own_role(30, 185.1), Encounter::kCrossingGiveWay);
  EXPECT_EQ(own_role(30, 184.9), Encounter::kNone);
  EXPECT_EQ(own_role(30, 292.4), Encounter::kCrossingGiveWay);
  EXPECT_EQ(own_role(30, 292.6), Encounter::kNone);
}

TEST(Colregs, CrossingStandOnWithTheTargetOnPort) {
  EXPECT_EQ(own_role(315, 90), Encounter::kCrossingStandOn);
  EXPECT_EQ(own_role(247.6, 90), Encounter::kCrossingStandOn);
  EXPECT_EQ(own_role(247.4, 90), Encounter::kNone);
  EXPECT_EQ(own_role(354.9, 90), Encounter::kCrossingStandOn);
  EXPECT_EQ(own_role(355.1, 90), Encounter::kNone);
  EXPECT_EQ(own_role(315, 67.6), Encounter::kCrossingStandOn);
  EXPECT_EQ(own_role(315, 67.4), Encounter::kNone);
  EXPECT_EQ(own_role(315, 174.9), Encounter::kCrossingStandOn);
  EXPECT_EQ(own_role(315, 175.1), Encounter::kNone);
}

// Target at the origin heading north at 0.5 m/s; own at `range` on the target's clockwise
// bearing `alpha_deg`, on nautical course `course_deg` at `speed`.
Encounter overtaking_role(double alpha_deg, double course_deg, double speed) {
  const Ship target = nautical(0, 0, 0, 0.5);
  const Ship own = nautical(20 * std::sin(alpha_deg * kDegree), 20 * std::cos(alpha_deg * kDegree),
                            course_deg, speed);
  return classify(own, target);
}

TEST(Colregs, OvertakingFromTheSternSectorOnlyWhenFaster) {
  EXPECT_EQ(overtaking_role(180, 0, 1), Encounter::kOvertaking);
  EXPECT_EQ(overtaking_role(180, 0, 0.4), Encounter::kNone);  // slower: falling back
  EXPECT_EQ(overtaking_role(112.6, 0, 1), Encounter::kOvertaking);
  EXPECT_EQ(overtaking_role(112.4, 0, 1), Encounter::kNone);
  EXPECT_EQ(overtaking_role(247.4, 0, 1), Encounter::kOvertaking);
  EXPECT_EQ(overtaking_role(247.6, 0, 1), Encounter::kNone);
  // |C_T| <= 67.5, and faster along the target's course: 2 cos 67.4 = 0.77 > 0.5
  EXPECT_EQ(overtaking_role(180, 292.6, 2), Encounter::kOvertaking);
  EXPECT_EQ(overtaking_role(180, 292.4, 2), Encounter::kNone);
  EXPECT_EQ(overtaking_role(180, 67.4, 2), Encounter::kOvertaking);
  EXPECT_EQ(overtaking_role(180, 67.6, 2), Encounter::kNone);
  // 1 m/s at 60 deg off is 0.5 m/s along: not faster than the target's 0.5
  EXPECT_EQ(overtaking_role(180, 60, 0.99), Encounter::kNone);
  EXPECT_EQ(overtaking_role(180, 60, 1.01), Encounter::kOvertaking);
}

TEST(Colregs, OvertakenIsTheMirrorOfOvertaking) {
  const Ship faster_astern = nautical(1, -20, 0, 1.5);
  EXPECT_EQ(classify(kOwn, faster_astern), Encounter::kOvertaken);
  EXPECT_EQ(classify(faster_astern, kOwn), Encounter::kOvertaking);
  EXPECT_EQ(classify(kOwn, nautical(1, -20, 0, 0.8)), Encounter::kNone);  // slower: no
}

TEST(Colregs, ClassifyIsInvariantUnderRotatingTheScene) {
  const Ship scenes[][2] = {
      {kOwn, target_at(2, 181)},        {kOwn, target_at(40, 260)},
      {kOwn, target_at(300, 100)},      {nautical(0, -20, 0, 1), nautical(0, 0, 0, 0.5)},
      {kOwn, nautical(1, -20, 0, 1.5)}, {kOwn, target_at(200, 90)}};
  const Encounter expected[] = {Encounter::kHeadOn,          Encounter::kCrossingGiveWay,
                                Encounter::kCrossingStandOn, Encounter::kOvertaking,
                                Encounter::kOvertaken,       Encounter::kNone};
  for (int k = 0; k < 6; ++k) {
    ASSERT_EQ(classify(scenes[k][0], scenes[k][1]), expected[k]) << k;
    for (const double a : {0.7, 2.3, -1.9, 4.0, 12.5}) {
      const Ship own = rotated(scenes[k][0], a), target = rotated(scenes[k][1], a);
      EXPECT_EQ(classify(own, target), expected[k]) << k << " rotated " << a;
      EXPECT_NEAR(std::remainder(
                      relative_bearing(own, target) - relative_bearing(scenes[k][0], scenes[k][1]),
                      2 * kPi),
                  0, 1e-9);
    }
  }
}

// TUD_RL's MMG_Imazu cases 1-4 (one target), at our scale: own north at 1 m/s, every vessel
// meets the CPA point (origin) after 30 s; the overtaken target runs at half speed.
TEST(Colregs, ImazuSingleTargetCases) {
  const auto at_cpa_in = [](double course_deg, double speed) {
    const double c = course_deg * kDegree;
    return nautical(-30 * speed * std::sin(c), -30 * speed * std::cos(c), course_deg, speed);
  };
  const Ship own = at_cpa_in(0, 1);
  const Ship cases[] = {at_cpa_in(180, 1), at_cpa_in(270, 1), at_cpa_in(0, 0.5), at_cpa_in(45, 1)};
  const Encounter own_roles[] = {Encounter::kHeadOn, Encounter::kCrossingGiveWay,
                                 Encounter::kOvertaking, Encounter::kNone};
  const Encounter their_roles[] = {Encounter::kHeadOn, Encounter::kCrossingStandOn,
                                   Encounter::kOvertaken, Encounter::kNone};
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(classify(own, cases[k]), own_roles[k]) << "case " << k + 1;
    EXPECT_EQ(classify(cases[k], own), their_roles[k]) << "case " << k + 1;
    EXPECT_NEAR(closest_approach(own, cases[k]).dcpa, 0, 1e-9);
  }
  // case 4 converges from 67.5 deg off own's port bow on a course 45 deg from own's: C_T is
  // outside both crossing windows and neither is in the other's stern sector, so Xu's
  // thresholds leave it unclassified (docs/colregs.md#gaps)
  EXPECT_NEAR(relative_bearing(own, cases[3]), 292.5 * kDegree, 1e-9);
}

TEST(Colregs, DetectNeedsRangeAndARiskOfCollision) {
  const Params p;
  EXPECT_EQ(detect(kOwn, target_at(30, 250, 1, 20), p), Encounter::kCrossingGiveWay);
  EXPECT_EQ(detect(kOwn, target_at(0, 180, 1, 49.9), p), Encounter::kHeadOn);
  EXPECT_EQ(detect(kOwn, target_at(0, 180, 1, 50.1), p), Encounter::kNone);  // too far
  // on the give-way geometry but opening: the target's CPA is past
  const Ship opening = target_at(100, 200, 0.5, 20);
  ASSERT_EQ(classify(kOwn, opening), Encounter::kCrossingGiveWay);
  ASSERT_LT(closest_approach(kOwn, opening).tcpa, 0);
  EXPECT_EQ(detect(kOwn, opening, p), Encounter::kNone);
  // head-on (|beta| < 5 deg) but passing 4.2 L abeam: no risk; 3.9 L: a risk
  ASSERT_EQ(classify(kOwn, nautical(4.2, 48.8, 180, 1)), Encounter::kHeadOn);
  EXPECT_EQ(detect(kOwn, nautical(4.2, 48.8, 180, 1), p), Encounter::kNone);
  EXPECT_EQ(detect(kOwn, nautical(3.9, 48.8, 180, 1), p), Encounter::kHeadOn);
}

TEST(Colregs, RolesAndNames) {
  EXPECT_TRUE(gives_way(Encounter::kHeadOn));
  EXPECT_TRUE(gives_way(Encounter::kCrossingGiveWay));
  EXPECT_TRUE(gives_way(Encounter::kOvertaking));
  EXPECT_FALSE(gives_way(Encounter::kCrossingStandOn) || gives_way(Encounter::kOvertaken) ||
               gives_way(Encounter::kNone));
  EXPECT_TRUE(stands_on(Encounter::kCrossingStandOn) && stands_on(Encounter::kOvertaken));
  EXPECT_FALSE(stands_on(Encounter::kHeadOn) || stands_on(Encounter::kCrossingGiveWay) ||
               stands_on(Encounter::kOvertaking) || stands_on(Encounter::kNone));
  EXPECT_STREQ(kEncounterNames[static_cast<int>(Encounter::kOvertaken)], "overtaken");
  EXPECT_STREQ(kEncounterNames[static_cast<int>(Encounter::kHeadOn)], "head_on");
  const std::uint32_t bits[] = {kRule14NotPortToPort, kRule15CrossedAhead, kRule16NoEarlyAction,
                                kRule17TurnedPort,    kRule17Manoeuvred,   kRule13TooClose};
  for (int k = 0; k < kNumViolations; ++k) EXPECT_EQ(bits[k], 1u << k) << kViolationNames[k];
  EXPECT_STREQ(kViolationNames[0], "rule14_head_on_not_port_to_port");
  EXPECT_STREQ(kScoreNames[kScoreRule17], "rule17");
}

}  // namespace
}  // namespace usv::colregs

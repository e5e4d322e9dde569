// Tests rl/src/planners/expert_traffic.cpp through the expert as a Controller: among
// rule-following vessels it gives way to starboard, passes head-on port to port and astern of a
// crossing vessel from starboard, and keeps clear, in calm water on the training generator;
// and releases its roles in busy water.
#include "usvrl/eval/evaluate.hpp"
#include "usvrl/planners/expert.hpp"

#include "usv/usv.hpp"

#include <gtest/gtest.h>

#include <string>

namespace usv::rl {
namespace {

// The training generator's water calmed, with one rule-following vessel of the given courses.
ScenarioSpec one_vessel(double course_min_deg, double course_max_deg) {
  ScenarioSpec s = load_scenario_file(resolve_scenario_path("traffic/train"));
  // the training generator's water and scattered obstacles, without its lines of buoys, moored
  // vessel and reef fields: the encounter is what these tests look at
  s.generator->buoys.count = CountRange{0, 5};
  s.generator->moored.count = CountRange{0, 0};
  s.generator->lines.count = CountRange{0, 0};
  s.generator->reef_fields.count = CountRange{0, 0};
  s.generator->wave_level = CountRange{0, 0};
  s.generator->current_speed = Range{0, 0};
  s.generator->wind_speed = Range{0, 0};
  TrafficVesselSpec v = s.traffic->vessels[0];
  v.count = CountRange{1, 1};
  v.relative_course = Range{course_min_deg * kPi / 180, course_max_deg * kPi / 180};
  v.meet_offset = Range{-1, 1};
  s.traffic->vessels = {v};
  return s;
}

EvalResult run(const ScenarioSpec& s) {
  ExpertController expert(s);
  EvalSpec spec;
  spec.episodes = 24;
  spec.seed = 11;
  spec.threads = 2;
  return evaluate(s, expert, spec);
}

int violations_of(const EvalResult& r, colregs::Violation v) {
  for (int i = 0; i < colregs::kNumViolations; ++i) {
    if ((1u << i) == v) return r.encounters.tally.violations[i];
  }
  return -1;
}

TEST(ExpertTraffic, PassesHeadOnPortToPort) {
  const EvalResult r = run(one_vessel(178, 182));
  EXPECT_EQ(r.collision, 0);
  EXPECT_GE(r.success, 22);
  EXPECT_GE(r.encounters.tally.by_class[static_cast<int>(colregs::Encounter::kHeadOn)], 12);
  EXPECT_EQ(violations_of(r, colregs::kRule14NotPortToPort), 0);
  EXPECT_GE(r.encounters.tally.compliant, r.encounters.tally.total * 3 / 4);
}

TEST(ExpertTraffic, GivesWayAsternOfACrossingVesselFromStarboard) {
  const EvalResult r = run(one_vessel(250, 290));
  EXPECT_EQ(r.collision, 0);
  EXPECT_GE(r.success, 22);
  const int give_way =
      r.encounters.tally.by_class[static_cast<int>(colregs::Encounter::kCrossingGiveWay)];
  EXPECT_GE(give_way, 12);
  EXPECT_LE(violations_of(r, colregs::kRule15CrossedAhead), give_way / 6);
  EXPECT_GE(r.encounters.tally.compliant, r.encounters.tally.total * 3 / 4);
  EXPECT_GE(r.encounters.cpa_min, 1.5);
}

// Among several vessels (the training generator as it is: up to seven, with its full layout)
// roles held until the vessels have passed carry the boat off its way: the expert releases a
// give-way once the run to the goal passes clear, and a stand-on once its track would. Measured
// at this seed: 266 successes and 67.5 % compliant with the releases, 252 and 63.3 % without.
TEST(ExpertTraffic, ReleasesItsRolesSoThatBusyWaterStaysWithinTheStepLimit) {
  const ScenarioSpec s = load_scenario_file(resolve_scenario_path("traffic/train"));
  ExpertController expert(s);
  EvalSpec spec;
  spec.episodes = 300;
  spec.seed = 4242;
  spec.threads = 2;
  const EvalResult r = evaluate(s, expert, spec);
  EXPECT_GE(r.success, 259) << r.collision << " collisions, " << r.lost << " lost";
  EXPECT_GE(r.encounters.tally.compliant, r.encounters.tally.total * 65 / 100);
}

}  // namespace
}  // namespace usv::rl

// Tests engine/src/scenario/traffic_file.cpp: the [traffic] section's placements, and every bad
// vessel refused by file, line and key.
#include "support/scenario_text.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

namespace usv {
namespace {

std::string head_on_text() { return test::shipped_text(test::kTrafficDir + "/head-on.toml"); }

// The head-on file with its vessel entry replaced by `vessel` (keys after [[traffic.vessels]]).
std::string with_vessel(const std::string& vessel) {
  const std::string text = head_on_text();
  return text.substr(0, text.find("[[traffic.vessels]]")) + "[[traffic.vessels]]\n" + vessel;
}

std::string error_of(const std::string& text) {
  try {
    parse_scenario(text, "bad.toml", test::kTrafficDir);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TrafficFile, ReadsEncounterAbsoluteAndWaypointPlacements) {
  const ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/head-on.toml");
  ASSERT_TRUE(s.traffic);
  ASSERT_EQ(s.traffic->vessels.size(), 1u);
  const TrafficVesselSpec& v = s.traffic->vessels[0];
  EXPECT_EQ(v.motion, TrafficMotion::kRuleFollowing);
  EXPECT_EQ(v.placement, TrafficPlacement::kEncounter);
  EXPECT_NEAR(v.relative_course.min, 178 * kPi / 180, 1e-12);
  EXPECT_NEAR(v.relative_course.max, 182 * kPi / 180, 1e-12);
  EXPECT_EQ(s.traffic->detection_range, 20.0);

  const ScenarioSpec a =
      parse_scenario(with_vessel("x_m = 30\ny_m = 10\nheading_deg = 90\nspeed_mps = 0.5\n"),
                     "a.toml", test::kTrafficDir);
  EXPECT_EQ(a.traffic->vessels[0].placement, TrafficPlacement::kAbsolute);
  EXPECT_EQ(a.traffic->vessels[0].motion, TrafficMotion::kTrack);
  EXPECT_NEAR(a.traffic->vessels[0].heading, kPi / 2, 1e-12);

  const ScenarioSpec p =
      parse_scenario(with_vessel("waypoints = [[0, 5, 5], [10, 15, 5], [20, 15, 15]]\n"), "p.toml",
                     test::kTrafficDir);
  const TrafficVesselSpec& w = p.traffic->vessels[0];
  EXPECT_EQ(w.placement, TrafficPlacement::kWaypoints);
  ASSERT_EQ(w.waypoints.size(), 3u);
  EXPECT_EQ(w.waypoints[2].t, 20.0);
  EXPECT_EQ(w.heading, 0.0);  // along the first leg
}

TEST(TrafficFile, RefusesBadVesselsByLineAndKey) {
  struct Case {
    std::string vessel, key, says;
  };
  const Case cases[] = {
      {"motion = \"sail\"\nrelative_course_deg = 180\n", "motion", "unknown"},
      {"waypoints = [[0, 5, 5], [10, 55, 5]]\n", "waypoints", "outside the arena"},
      {"waypoints = [[0, 5, 5], [10, 15, 5], [8, 15, 15]]\n", "waypoints", "does not come after"},
      {"waypoints = [[2, 5, 5], [10, 15, 5]]\n", "waypoints", "must be 0"},
      {"waypoints = [[0, 5, 5], [10, 15]]\n", "waypoints", "is not a waypoint"},
      {"waypoints = [[0, 5, 5], [10, 15, 5]]\nspeed_mps = 1\n", "speed_mps", "waypoints'"},
      {"waypoints = [[0, 5, 5], [10, 15, 5]]\ndrift = true\n", "drift", "does not drift"},
      {"motion = \"rule_following\"\nwaypoints = [[0, 5, 5], [10, 15, 5]]\n", "waypoints",
       "keeps a course"},
      {"motion = \"rule_following\"\nrelative_course_deg = 180\ngive_way_turn_deg = 10\n",
       "give_way_turn_deg", "out of range"},
      {"x_m = 5\ny_m = 5\n", "heading_deg", "missing"},
      {"speed_mps = 1\n", "relative_course_deg", "missing"},
      {"count = 33\nrelative_course_deg = 180\n", "count", "out of range"},
      {"motion = \"policy\"\nrelative_course_deg = 180\n", "policy", "missing"},
      {"motion = \"policy\"\npolicy = \"p.usvpol\"\nrelative_course_deg = 180\nlength_m = 2\n",
       "length_m", "the model's"},
      {"motion = \"policy\"\npolicy = \"p.usvpol\"\nx_m = 5\ny_m = 5\nheading_deg = 0\n",
       "goal_distance_m", "missing"},
      {"motion = \"policy\"\npolicy = \"p.usvpol\"\nwaypoints = [[0, 5, 5], [10, 15, 5]]\n",
       "waypoints", "steers itself"},
      {"relative_course_deg = 180\ngoal_distance_m = 20\n", "goal_distance_m", "unknown"},
  };
  for (const Case& c : cases) {
    const std::string text = with_vessel(c.vessel);
    const std::string error = error_of(text);
    EXPECT_NE(error.find("traffic.vessels"), std::string::npos) << c.vessel << error;
    EXPECT_NE(error.find(c.key), std::string::npos) << c.vessel << error;
    EXPECT_NE(error.find(c.says), std::string::npos) << c.vessel << error;
    EXPECT_NE(error.find("bad.toml:"), std::string::npos) << c.vessel << error;
  }
}

TEST(TrafficFile, ACommonMeetingTimeIsEveryEncountersAndRefusesTheirOwn) {
  EXPECT_FALSE(load_scenario_file(test::kTrafficDir + "/head-on.toml").traffic->common_meet_time);
  const std::string common = test::replaced(head_on_text(), "[[traffic.vessels]]",
                                            "meet_time_s = [8, 15]\n\n[[traffic.vessels]]");
  // the head-on vessel keeps its own meet_time_s: refused beside the section's, by line
  const std::string error = error_of(common);
  const std::size_t own = common.rfind("meet_time_s = [");
  const std::string line =
      std::to_string(std::count(common.begin(), common.begin() + own, '\n') + 1);
  EXPECT_NE(error.find("bad.toml:" + line + ": traffic.vessels[0].meet_time_s"), std::string::npos)
      << error;
  EXPECT_NE(error.find("every encounter's meeting time"), std::string::npos) << error;
  const ScenarioSpec s = parse_scenario(common.substr(0, own) + "# " + common.substr(own),
                                        "good.toml", test::kTrafficDir);
  EXPECT_TRUE(s.traffic->common_meet_time);
  EXPECT_EQ(s.traffic->meet_time.min, 8.0);
  EXPECT_EQ(s.traffic->meet_time.max, 15.0);
}

// A policy vessel's file is read by the learner, which names this line when it refuses it.
TEST(TrafficFile, RefusesAColregsRewardWithoutTrafficByLineAndKey) {
  const std::string text = test::replaced(test::shipped_text("phase1"), "[episode]",
                                          "[reward]\ncolregs_closeness_reward = -1\n\n[episode]");
  const std::string error = test::error_of(text);  // phase1's folder
  const std::string where =
      "bad.toml:" + std::to_string(test::line_of(text, "colregs_closeness_reward")) +
      ": reward.colregs_closeness_reward: needs a [traffic] section";
  EXPECT_NE(error.find(where), std::string::npos) << error;
  // with traffic, the same key is read
  EXPECT_EQ(error_of(test::replaced(head_on_text(), "[traffic]",
                                    "[reward]\ncolregs_closeness_reward = -1\n\n[traffic]")),
            "");
}

TEST(TrafficFile, APolicyVesselRemembersWhereItsPolicyKeyIs) {
  const std::string text =
      with_vessel("motion = \"policy\"\npolicy = \"pilots/p.usvpol\"\nrelative_course_deg = 180\n");
  const ScenarioSpec s = parse_scenario(text, "good.toml", test::kTrafficDir);
  const TrafficVesselSpec& v = s.traffic->vessels[0];
  EXPECT_EQ(v.motion, TrafficMotion::kPolicy);
  EXPECT_EQ(v.policy_where, "good.toml:" + std::to_string(test::line_of(text, "policy = ")) +
                                ": traffic.vessels[0].policy");
  EXPECT_NE(v.policy.find("pilots/p.usvpol"), std::string::npos);
  EXPECT_EQ(v.goal_distance, 0.0);
}

TEST(TrafficFile, RefusesAVesselStartingInsideAnObstacle) {
  const std::string text =
      test::replaced(with_vessel("x_m = 20.2\ny_m = 20\nheading_deg = 0\n"), "[lidar]",
                     "[[buoy]]\nx_m = 20\ny_m = 20\nradius_m = 0.5\n"
                     "height_m = 0.6\n\n[lidar]");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("x_m"), std::string::npos) << error;
  EXPECT_NE(error.find("inside obstacle 0"), std::string::npos) << error;
  EXPECT_NE(error.find("bad.toml:" + std::to_string(test::line_of(text, "x_m = 20.2"))),
            std::string::npos)
      << error;
  const std::string wp =
      test::replaced(with_vessel("waypoints = [[0, 20, 20.3], [10, 30, 20]]\n"), "[lidar]",
                     "[[buoy]]\nx_m = 20\ny_m = 20\nradius_m = 0.5\nheight_m = 0.6\n\n[lidar]");
  EXPECT_NE(error_of(wp).find("inside obstacle 0"), std::string::npos) << error_of(wp);
}

TEST(TrafficFile, RefusesMoreVesselsThanAWorldHolds) {
  const std::string text = with_vessel(
      "count = 20\nrelative_course_deg = 180\n[[traffic.vessels]]\ncount = 20\n"
      "relative_course_deg = 90\n");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("traffic.vessels"), std::string::npos) << error;
  EXPECT_NE(error.find("at most 32"), std::string::npos) << error;
}

TEST(TrafficFile, RefusesTrafficOnAChart) {
  const std::string text = test::shipped_text("harbour") +
                           "\n[traffic]\n[[traffic.vessels]]\n"
                           "relative_course_deg = 180\n";
  try {
    parse_scenario(text, "bad.toml", USV_SCENARIO_DIR);
    FAIL() << "parsed";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("traffic"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace usv

// Tests engine/src/scenario/generator_file.cpp: the shipped generator loads with its ranges, and
// every class of bad [generator] section is refused with file, line and key named.
#include "support/scenario_text.hpp"
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <string>

namespace usv {
namespace {

using test::error_of;
using test::line_of;
using test::replaced;
using test::shipped_text;

std::string open_sea_text() { return shipped_text("open-sea"); }

TEST(GeneratorFile, OpenSeaLoadsWithItsRanges) {
  const ScenarioSpec s = load_scenario_file(resolve_scenario_path("open-sea"));
  ASSERT_TRUE(s.generator.has_value());
  const GeneratorSpec& g = *s.generator;
  EXPECT_EQ(g.arena_width.min, 20);
  EXPECT_EQ(g.arena_width.max, 40);
  ASSERT_TRUE(g.wave_level.has_value());
  EXPECT_EQ(g.wave_level->min, 1);
  EXPECT_EQ(g.wave_level->max, 3);
  ASSERT_TRUE(g.wind_speed.has_value());
  EXPECT_EQ(g.wind_speed->max, 9);
  EXPECT_NEAR(g.current_direction->max, kPi, 1e-12);  // degrees in the file
  EXPECT_EQ(g.moored.radius.max, 2.5);
  EXPECT_GT(g.lines.count.max, 0);
  EXPECT_GT(g.clusters.count.max, 0);
  EXPECT_GT(g.reef_fields.count.max, 0);
  EXPECT_EQ(s.observation.goal_distance_scale, 42.43);
  EXPECT_LE(g.capacity(), kMaxWorldObstacles);
}

TEST(GeneratorFile, ASingleNumberIsAFixedRange) {
  const std::string text =
      replaced(open_sea_text(), "arena_width_m = [20, 40]", "arena_width_m = 25");
  const ScenarioSpec s = parse_scenario(text, "one.toml", USV_SCENARIO_DIR);
  EXPECT_EQ(s.generator->arena_width.min, 25);
  EXPECT_EQ(s.generator->arena_width.max, 25);
}

TEST(GeneratorFile, BadRangesNameFileLineAndKey) {
  const std::string base = open_sea_text();
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"wind_speed_mps = [0, 9]", "wind_speed_mps = [9, 0]", "generator.wind_speed_mps",
       "min must not exceed max"},
      {"arena_width_m = [20, 40]", "arena_width_m = [20, 4000]", "generator.arena_width_m",
       "out of range"},
      {"attempts = 16", "attempts = 0", "generator.attempts", "out of range"},
      {"count = [1, 6]", "count = [1, 2, 3]", "generator.buoys.count", "range [min, max]"},
      {"count = [1, 6]", "count = [6, 1]", "generator.buoys.count", "min must not exceed max"},
      {"radius_m = [0.8, 2.5]", "radius_m = [0.8, 3.0]", "generator.moored.radius_m",
       "out of range"},
      {"noise_variance_m2 = [0, 0.5]", "noise_variance_m2 = \"loud\"",
       "generator.noise_variance_m2", "expected a number"},
  };
  for (const Case& c : cases) {
    const std::string text = replaced(base, c.from, c.to);
    const std::string error = error_of(text);
    const std::string where = "bad.toml:" + std::to_string(line_of(text, c.to)) + ": " + c.key;
    EXPECT_NE(error.find(where), std::string::npos) << error << "\nexpected " << where;
    EXPECT_NE(error.find(c.rule), std::string::npos) << error;
  }
}

// [generator.barriers] reads the keys of lines and its own two; bad ones name file, line and key.
TEST(GeneratorFile, BarriersReadTheirKeysAndRefuseBadOnes) {
  const std::string section =
      "[generator.barriers]\ncount = [0, 2]\nbuoys = [8, 20]\ngaps = 1\nspacing_m = 1.2\n"
      "gap_m = [3, 4]\nat = [0.25, 0.75]\nskew_deg = 15\n\n[generator.clusters]\n";
  const std::string text = replaced(open_sea_text(), "[generator.clusters]\n", section);
  const ScenarioSpec s = parse_scenario(text, "barriers.toml", USV_SCENARIO_DIR);
  const BarrierSpec& b = s.generator->barriers;
  EXPECT_EQ(b.line.count.max, 2);
  EXPECT_EQ(b.line.buoys.min, 8);
  EXPECT_EQ(b.line.gap.max, 4);
  EXPECT_EQ(b.at.min, 0.25);
  EXPECT_NEAR(b.skew, 15 * kPi / 180, 1e-12);
  // two barriers of 20 buoys join the capacity
  EXPECT_EQ(s.generator->capacity(),
            load_scenario_file(resolve_scenario_path("open-sea")).generator->capacity() + 40);
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"skew_deg = 15", "skew_deg = 120", "generator.barriers.skew_deg", "out of range"},
      {"at = [0.25, 0.75]", "at = [0.25, 1.5]", "generator.barriers.at", "out of range"},
      {"skew_deg = 15", "skew_deg = 15\nside = \"left\"", "generator.barriers.side", "unknown key"},
      {"buoys = [8, 20]", "buoys = [0, 20]", "generator.barriers.buoys", "at least 1 buoy"},
  };
  for (const Case& c : cases) {
    const std::string bad = replaced(text, c.from, c.to);
    const std::string error = error_of(bad);
    const std::string last_line = c.to.substr(c.to.rfind('\n') + 1);
    const std::string where = "bad.toml:" + std::to_string(line_of(bad, last_line)) + ": " + c.key;
    EXPECT_NE(error.find(where), std::string::npos) << error << "\nexpected " << where;
    EXPECT_NE(error.find(c.rule), std::string::npos) << error;
  }
}

// [generator.fences], [generator.traps] and [generator.rows] read their keys and count their most
// buoys in the largest arena (40 m x 40 m: a 56.6 m diagonal); bad ones name file, line and key.
TEST(GeneratorFile, FencesTrapsAndRowsReadTheirKeysAndRefuseBadOnes) {
  const std::string sections =
      "[generator.fences]\ncount = 1\nseparation_m = [4, 8]\nspacing_m = [2, 2.5]\n"
      "gap_m = [3, 4]\ninset_m = [0.5, 2]\nat = [0.3, 0.7]\nskew_deg = 25\n\n"
      "[generator.traps]\ncount = 1\nwidth_m = [5, 9]\narm_m = [4, 8]\nspacing_m = [0.8, 1]\n"
      "offset_m = [-2, 2]\nradius_m = [0.2, 0.3]\n\n"
      "[generator.rows]\ncount = 1\nrows = [2, 2]\nrow_spacing_m = [4, 7]\nspacing_m = 2.0\n"
      "offset_m = [3, 10]\nheight_m = [0.3, 0.8]\n\n[generator.clusters]\n";
  const std::string text = replaced(open_sea_text(), "[generator.clusters]\n", sections);
  const ScenarioSpec s = parse_scenario(text, "structures.toml", USV_SCENARIO_DIR);
  const GeneratorSpec& g = *s.generator;
  EXPECT_EQ(g.fences.separation.max, 8);
  EXPECT_EQ(g.fences.inset.min, 0.5);
  EXPECT_NEAR(g.fences.skew, 25 * kPi / 180, 1e-12);
  EXPECT_EQ(g.traps.width.min, 5);
  EXPECT_EQ(g.traps.arm.max, 8);
  EXPECT_EQ(g.traps.offset.min, -2);
  EXPECT_NEAR(g.traps.skew, 20 * kPi / 180, 1e-12);  // the default
  EXPECT_EQ(g.rows.rows.max, 2);
  EXPECT_EQ(g.rows.row_spacing.min, 4);
  EXPECT_EQ(g.rows.spacing.min, 2.0);
  EXPECT_EQ(g.rows.at.min, 0.4);  // the default
  // two fences of 56.6 / 2 + 1 = 29 buoys; a trap of 9 / 0.8 + 1 = 13 across and two arms of
  // 8 / 0.8 = 10; two rows of 29
  EXPECT_EQ(g.capacity(),
            load_scenario_file(resolve_scenario_path("open-sea")).generator->capacity() + 2 * 29 +
                13 + 2 * 10 + 2 * 29);
  struct Case {
    std::string from, to, key, rule;
  };
  const Case cases[] = {
      {"separation_m = [4, 8]", "separation_m = [8, 4]", "generator.fences.separation_m",
       "min must not exceed max"},
      {"inset_m = [0.5, 2]", "inset_m = [-0.5, 2]", "generator.fences.inset_m", "out of range"},
      {"width_m = [5, 9]", "width_m = [-5, 9]", "generator.traps.width_m", "out of range"},
      {"arm_m = [4, 8]", "arm_m = [8, 4]", "generator.traps.arm_m", "min must not exceed max"},
      {"offset_m = [-2, 2]", "offset_m = [-2, 2]\nmouth = \"north\"", "generator.traps.mouth",
       "unknown key"},
      {"rows = [2, 2]", "rows = [0, 2]", "generator.rows.rows", "out of [1, 16]"},
      {"row_spacing_m = [4, 7]", "row_spacing_m = -4", "generator.rows.row_spacing_m",
       "out of range"},
      {"offset_m = [3, 10]", "offset_m = [3, 10]\npitch_m = 5", "generator.rows.pitch_m",
       "unknown key"},
      {"count = 1\nrows", "count = 2\nrows", "generator.buoys", "obstacles per world"},
  };
  for (const Case& c : cases) {
    const std::string bad = replaced(text, c.from, c.to);
    const std::string error = error_of(bad);
    EXPECT_NE(error.find("bad.toml:"), std::string::npos) << error;
    EXPECT_NE(error.find(c.key), std::string::npos) << error << "\nexpected " << c.key;
    EXPECT_NE(error.find(c.rule), std::string::npos) << error;
    if (c.rule == "obstacles per world") continue;  // named at the section, not at a line
    const std::string last_line = c.to.substr(c.to.rfind('\n') + 1);
    const std::string where = "bad.toml:" + std::to_string(line_of(bad, last_line)) + ": " + c.key;
    EXPECT_NE(error.find(where), std::string::npos) << error << "\nexpected " << where;
  }
}

TEST(GeneratorFile, UnknownKeysAreRefused) {
  const std::string base = open_sea_text();
  std::string text = replaced(base, "attempts = 16", "attempts = 16\nislands = 3");
  std::string error = error_of(text);
  EXPECT_NE(error.find("bad.toml:" + std::to_string(line_of(text, "islands")) +
                       ": generator.islands: unknown key"),
            std::string::npos)
      << error;
  text = replaced(base, "[generator.clusters]\n", "[generator.clusters]\nshape = \"ring\"\n");
  error = error_of(text);
  EXPECT_NE(error.find("generator.clusters.shape: unknown key"), std::string::npos) << error;
}

TEST(GeneratorFile, MaximaBeyondTheCapacityAreRefused) {
  const std::string text = replaced(open_sea_text(), "count = [0, 2]\nbuoys = [6, 30]",
                                    "count = [0, 2]\nbuoys = [6, 200]");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("bad.toml:"), std::string::npos) << error;
  EXPECT_NE(error.find("generator.buoys"), std::string::npos) << error;
  EXPECT_NE(error.find("make 422 obstacles per world, more than the capacity 256"),
            std::string::npos)
      << error;
}

TEST(GeneratorFile, NeedsAFixedGoalDistanceScale) {
  const std::string text = replaced(open_sea_text(), "goal_distance_scale_m = 42.43", "");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("bad.toml:"), std::string::npos) << error;
  EXPECT_NE(error.find("generator: needs observation.goal_distance_scale_m"), std::string::npos)
      << error;
}

TEST(GeneratorFile, TheSmallestArenaMustLeaveRoomInsideTheMargin) {
  const std::string text =
      replaced(open_sea_text(), "arena_height_m = [20, 40]", "arena_height_m = [2, 40]");
  const std::string error = error_of(text);
  EXPECT_NE(error.find("generator.arena_width_m: the smallest arena"), std::string::npos) << error;
}

}  // namespace
}  // namespace usv

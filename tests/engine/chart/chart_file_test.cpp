// engine/src/chart/chart_file.cpp, uncharted_file.cpp, chart_writer.cpp: chart files, their
// refusals (each naming file, line and key) and the round trip through write_chart.
#include "support/scenario_text.hpp"

#include "usv/chart.hpp"
#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace usv {
namespace {

using test::line_of;
using test::replaced;

const std::string kChart = R"(
[chart]
name = "small"
width_m = 1000
height_m = 1200

[water]
level = "I"
current_speed_mps = 0.2

[[coastline]]
height_m = 3
vertices_m = [[0, 0], [1000, 0], [1000, 80], [500, 120], [0, 60]]

[[island]]
vertices_m = [[400, 400], [460, 400], [460, 460], [400, 460]]
height_m = 6

[[pier]]
x_m = 300
y_m = 130
length_m = 60
width_m = 3
yaw_deg = 90
height_m = 1.2

[[marker]]
x_m = 600
y_m = 600
radius_m = 0.4
height_m = 1.5

[[drum]]
x_m = 700
y_m = 700
radius_m = 0.3
height_m = 0.4

[[buoy]]
charted = false
x_m = 720
y_m = 700
radius_m = 0.3
height_m = 0.6

[[mission]]
start_x_m = 100
start_y_m = 300
goal_x_m = 900
goal_y_m = 1100

[uncharted_random]
clearance_m = 2

[uncharted_random.drums]
count = [3, 6]
radius_m = [0.25, 0.35]
)";

std::string error_of(const std::string& text) {
  try {
    parse_chart(text, "bad.toml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

// The error of `text` names bad.toml, the line of `line_text` and `key`, and contains `rule`.
void expect_refused(const std::string& text, const std::string& line_text, const std::string& key,
                    const std::string& rule) {
  const std::string error = error_of(text);
  EXPECT_NE(error.find("bad.toml:" + std::to_string(line_of(text, line_text)) + ": " + key),
            std::string::npos)
      << error;
  EXPECT_NE(error.find(rule), std::string::npos) << error;
}

TEST(ChartFile, ReadsEveryKind) {
  const ChartSpec c = parse_chart(kChart, "small.toml");
  EXPECT_EQ(c.name, "small");
  EXPECT_EQ(c.height, 1200);
  EXPECT_EQ(c.wave_level, 1);
  EXPECT_DOUBLE_EQ(c.water.current_speed, 0.2);
  const ChartCounts n = count_obstacles(c.obstacles);
  EXPECT_EQ(n.total_charted(), 4);    // coastline, island, pier, marker
  EXPECT_EQ(n.total_uncharted(), 2);  // drums default to uncharted; the buoy says so
  EXPECT_EQ(n.uncharted[static_cast<int>(ChartKind::kBuoy)], 1);
  ASSERT_EQ(c.missions.size(), 1u);
  EXPECT_NEAR(c.missions[0].start_heading, std::atan2(800.0, 800.0), 1e-12);  // toward the goal
  ASSERT_TRUE(c.uncharted_random.has_value());
  EXPECT_EQ(c.uncharted_random->drums.count_max, 6);
  // polygons are stored counter-clockwise, whatever the file's order
  EXPECT_GT(polygon::signed_area(c.obstacles[0].vertices), 0);
  EXPECT_NEAR(chart_footprint_gap(c.obstacles[1], 430, 430), -30, 1e-12);
  EXPECT_NEAR(chart_footprint_gap(c.obstacles[2], 300, 170), 10, 1e-9);  // beyond the pier's end
}

TEST(ChartFile, RefusesBadKeysAndTypes) {
  expect_refused(replaced(kChart, "radius_m = 0.4", "radius_m = 0.4\ncolour = 1"), "colour",
                 "marker[0].colour", "unknown key");
  expect_refused(replaced(kChart, "length_m = 60", "length_m = \"long\""), "length_m = \"long\"",
                 "pier[0].length_m", "expected a number");
  expect_refused(replaced(kChart, "level = \"I\"", "level = \"IV\""), "level = \"IV\"",
                 "water.level", "");
  expect_refused(replaced(kChart, "[[drum]]", "[[barrel]]"), "[[barrel]]", "barrel", "unknown key");
}

TEST(ChartFile, RefusesBadPolygons) {
  expect_refused(replaced(kChart, "[[400, 400], [460, 400], [460, 460], [400, 460]]",
                          "[[400, 400], [460, 400]]"),
                 "vertices_m = [[400, 400], [460, 400]]", "island[0].vertices_m",
                 "at least 3 needed");
  // a bow tie: edges 0 and 2 cross at (430, 430)
  expect_refused(replaced(kChart, "[[400, 400], [460, 400], [460, 460], [400, 460]]",
                          "[[400, 400], [460, 460], [460, 400], [400, 460]]"),
                 "[[400, 400], [460, 460]", "island[0].vertices_m",
                 "edges 0 and 2 cross at (430, 430)");
  expect_refused(replaced(kChart, "[460, 460], [400, 460]]", "[460, 460], [400, 1460]]"),
                 "[400, 1460]", "island[0].vertices_m", "vertex 3 (400, 1460) outside the area");
}

TEST(ChartFile, RefusesObstaclesOutsideTheAreaAndSmallAreas) {
  expect_refused(replaced(kChart, "x_m = 600", "x_m = 999.8"), "x_m = 999.8", "marker[0].x_m",
                 "reaches outside the area [0, 1000] x [0, 1200]");
  expect_refused(replaced(kChart, "width_m = 1000", "width_m = 999"), "width_m = 999",
                 "chart.width_m", "out of range [1000, 100000]");
  expect_refused(replaced(kChart, "height_m = 0.4", "height_m = -1"), "height_m = -1",
                 "drum[0].height_m", "out of range");
}

TEST(ChartFile, RefusesMissionsInsideObstacles) {
  expect_refused(
      replaced(kChart, "goal_x_m = 900\ngoal_y_m = 1100", "goal_x_m = 430\ngoal_y_m = 430"),
      "goal_x_m = 430", "mission[0].goal_x_m",
      "the goal (430, 430) lies inside obstacle 1 (island)");
  expect_refused(replaced(kChart, "count = [3, 6]", "count = [6, 3]"), "count = [6, 3]",
                 "uncharted_random.drums.count", "min must not exceed max");
}

// 6,000 drums at most x 2,000 tries: a full chart would take minutes per mission.
TEST(ChartFile, RefusesMorePlacementTriesThanAMissionsDrawCanMake) {
  const std::string many = replaced(replaced(kChart, "count = [3, 6]", "count = [3, 6000]"),
                                    "clearance_m = 2", "clearance_m = 2\nattempts = 2000");
  expect_refused(many, "attempts = 2000", "uncharted_random.attempts",
                 "6000 obstacles at most x 2000 tries each is over 10000000 placement tries");
  EXPECT_NO_THROW(parse_chart(replaced(many, "attempts = 2000", "attempts = 1000"), "ok.toml"));
}

TEST(ChartFile, RoundTripsThroughWriteChart) {
  const ChartSpec c = parse_chart(kChart, "small.toml");
  const ChartSpec back = parse_chart(write_chart(c), "written.toml");
  ASSERT_EQ(back.obstacles.size(), c.obstacles.size());
  for (std::size_t k = 0; k < c.obstacles.size(); ++k) {
    const ChartObstacle &a = c.obstacles[k], &b = back.obstacles[k];
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.charted, b.charted);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
    EXPECT_NEAR(a.yaw, b.yaw, 1e-12);
    EXPECT_EQ(a.height, b.height);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    for (std::size_t v = 0; v < a.vertices.size(); ++v) EXPECT_EQ(a.vertices[v].x, b.vertices[v].x);
  }
  EXPECT_EQ(back.wave_level, c.wave_level);
  EXPECT_EQ(back.water.current_speed, c.water.current_speed);
  ASSERT_EQ(back.missions.size(), 1u);
  EXPECT_NEAR(back.missions[0].start_heading, c.missions[0].start_heading, 1e-12);
  ASSERT_TRUE(back.uncharted_random.has_value());
  EXPECT_EQ(back.uncharted_random->drums.count_min, 3);
}

}  // namespace
}  // namespace usv

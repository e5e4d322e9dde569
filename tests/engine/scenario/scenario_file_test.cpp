// Tests engine/src/scenario/scenario_file.cpp: the shipped scenarios, and every class of bad file
// refused with file, line and key named.
#include "support/scenario_text.hpp"
#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace usv {
namespace {

using test::error_of;
using test::line_of;
using test::replaced;
using test::shipped_text;

TEST(ScenarioFile, ShippedScenariosMatchThePaper) {
  const ScenarioSpec p1 = test::scenario("phase1");
  EXPECT_EQ(p1.arena_width, 15);
  EXPECT_EQ(p1.obstacles.size(), 5u);
  EXPECT_EQ(p1.water.waves.significant_height, wave_level(1).significant_height);
  EXPECT_EQ(p1.episode.start, StartRule::kFixed);
  EXPECT_EQ(p1.episode.max_steps, 200);
  EXPECT_EQ(p1.lidar.ring_elevations.size(), 3u);
  const ScenarioSpec p2 = test::scenario("phase2");
  EXPECT_EQ(p2.arena_width, 30);
  int buoys = 0, drums = 0, reefs = 0;
  for (const auto& o : p2.obstacles) {
    buoys += o.kind == ObstacleKind::kBuoy;
    drums += o.kind == ObstacleKind::kDrum;
    reefs += o.kind == ObstacleKind::kReef;
  }
  EXPECT_EQ(buoys, 5);
  EXPECT_EQ(drums, 2);
  EXPECT_EQ(reefs, 1);
  EXPECT_EQ(p2.episode.start, StartRule::kRandom);
  const ScenarioSpec t = test::scenario("test");
  EXPECT_GT(t.obstacles.size(), p2.obstacles.size());
  EXPECT_EQ(t.water.waves.significant_height, wave_level(3).significant_height);
  // the reef sits below the +1 degree ring's lowest point and above the water
  EXPECT_LT(p2.obstacles.back().height, p2.lidar.mount_height);
}

TEST(ScenarioFile, UnknownKeyIsRefusedWithItsLine) {
  const std::string text = replaced(shipped_text("phase1"), "max_steps = 200", "max_step = 200");
  const std::string message = error_of(text);
  EXPECT_NE(message.find("bad.toml:" + std::to_string(line_of(text, "max_step =")) +
                         ": episode.max_step: unknown key"),
            std::string::npos)
      << message;
}

TEST(ScenarioFile, WrongTypeIsRefused) {
  const std::string message =
      error_of(replaced(shipped_text("phase1"), "width_m = 15", "width_m = \"wide\""));
  EXPECT_NE(message.find("arena.width_m: expected a number"), std::string::npos) << message;
}

TEST(ScenarioFile, OutOfRangeValueIsRefused) {
  std::string message =
      error_of(replaced(shipped_text("phase1"), "max_range_m = 10", "max_range_m = -3"));
  EXPECT_NE(message.find("lidar.max_range_m: value -3 out of range"), std::string::npos) << message;
  message = error_of(replaced(shipped_text("phase1"), "radius_m = 0.3", "radius_m = 0"));
  EXPECT_NE(message.find("buoy[0].radius_m: value 0 out of range"), std::string::npos) << message;
  message = error_of(replaced(shipped_text("phase1"), "level = \"I\"", "level = \"IV\""));
  EXPECT_NE(message.find("water.level: wave level 'IV'"), std::string::npos) << message;
  message = error_of(
      replaced(shipped_text("phase1"), "beam_spacing_deg = 1.0", "beam_spacing_deg = 0.7"));
  EXPECT_NE(message.find("lidar.beam_spacing_deg: the fan must split"), std::string::npos)
      << message;
}

TEST(ScenarioFile, ObstacleOverlappingTheFixedStartIsRefused) {
  const std::string message =
      error_of(replaced(shipped_text("phase1"), "x_m = 5.0\ny_m = 5.5", "x_m = 2.0\ny_m = 2.0"));
  EXPECT_NE(message.find("the fixed start (1.5"), std::string::npos) << message;
  EXPECT_NE(message.find("overlaps obstacle 0"), std::string::npos) << message;
}

TEST(ScenarioFile, MissingSectionOrKeyIsNamed) {
  std::string text = shipped_text("phase1");
  text = replaced(text, "[lidar]", "[lidarr]");
  std::string message = error_of(text);
  EXPECT_NE(message.find("lidar: missing (required table [lidar])"), std::string::npos) << message;
  message = error_of(replaced(shipped_text("phase1"), "start = \"fixed\"", ""));
  EXPECT_NE(message.find("episode.start: missing"), std::string::npos) << message;
}

TEST(ScenarioFile, BadVesselPathAndUnreadableFileAreNamed) {
  const std::string message =
      error_of(replaced(shipped_text("phase1"), "vessels/usv100.toml", "vessels/none.toml"));
  EXPECT_NE(message.find("scenario.vessel: cannot load the vessel file"), std::string::npos)
      << message;
  EXPECT_NE(message.find("vessels/none.toml: cannot open"), std::string::npos) << message;
  EXPECT_THROW(load_scenario_file("/nonexistent/scenario.toml"), InputError);
}

TEST(ScenarioFile, AChartScenarioTakesTheChartsAreaWaterAndLayout) {
  const ScenarioSpec s = test::scenario("harbour");
  ASSERT_TRUE(s.chart);
  EXPECT_EQ(s.arena_width, s.chart->width);
  EXPECT_EQ(s.arena_width, 1200);
  EXPECT_TRUE(s.obstacles.empty());
  EXPECT_EQ(s.water.current_speed, s.chart->water.current_speed);
  EXPECT_NEAR(s.observation.goal_distance_scale, std::hypot(30.0, 30.0), 1e-12);
  // a phase-2 policy's contract: the same goal-distance scale to the bit
  EXPECT_EQ(describe(s).scale.goal_distance,
            describe(test::scenario("phase2")).scale.goal_distance);
}

TEST(ScenarioFile, AChartScenarioRefusesWhatTheChartDecides) {
  const std::string harbour = shipped_text("harbour");
  std::string message =
      error_of(replaced(harbour, "[lidar]", "[arena]\nwidth_m = 30\nheight_m = 30\n\n[lidar]"));
  EXPECT_NE(message.find("bad.toml:"), std::string::npos) << message;
  EXPECT_NE(message.find("arena: a [chart] scenario takes its water, area and layout"),
            std::string::npos)
      << message;
  message = error_of(replaced(
      harbour, "[lidar]", "[[buoy]]\nx_m = 5\ny_m = 5\nradius_m = 0.3\nheight_m = 0.5\n\n[lidar]"));
  EXPECT_NE(message.find("obstacles are the chart's"), std::string::npos) << message;
  message = error_of(replaced(harbour, "goal_distance_scale_m = 42.42640687119285", ""));
  EXPECT_NE(message.find("chart: needs observation.goal_distance_scale_m"), std::string::npos)
      << message;
  message =
      error_of(replaced(harbour, "file = \"maps/harbour.toml\"", "file = \"maps/none.toml\""));
  EXPECT_NE(message.find("chart.file: cannot load the chart"), std::string::npos) << message;
}

TEST(ScenarioFile, SyntaxErrorGivesLineAndColumn) {
  const std::string message = error_of("[scenario]\nname = \"x\"\nvessel = \n");
  EXPECT_NE(message.find("bad.toml:3:"), std::string::npos) << message;
}

TEST(ScenarioFile, ImpossibleResetRulesAreRefusedWhenTheEnvIsBuilt) {
  ScenarioSpec s = test::scenario("phase1");
  s.episode.min_goal_distance = 50;
  s.episode.max_goal_distance = 60;
  EnvConfig c;
  try {
    BatchEnv env(s, c);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("no start and goal satisfy"), std::string::npos);
  }
}

}  // namespace
}  // namespace usv

namespace usv {
namespace {

TEST(ScenarioOverrides, ALineOfTomlIsMergedOverTheFile) {
  const std::string path = resolve_scenario_path("phase2");
  const ScenarioSpec plain = load_scenario_file(path);
  const ScenarioSpec single =
      load_scenario_file(path, {"lidar.rings_deg = [1]", "water.level = \"I\""});
  ASSERT_EQ(single.lidar.ring_elevations.size(), 1u);
  EXPECT_NEAR(single.lidar.ring_elevations[0], kPi / 180, 1e-12);
  EXPECT_EQ(single.water.waves.significant_height, wave_level(1).significant_height);
  // the rest of the file stands: other keys of the same tables and other tables
  EXPECT_EQ(single.lidar.sectors, plain.lidar.sectors);
  EXPECT_EQ(single.water.current_speed, plain.water.current_speed);
  EXPECT_EQ(single.obstacles.size(), plain.obstacles.size());
}

TEST(ScenarioOverrides, ABadOverrideIsNamedInTheError) {
  const std::string path = resolve_scenario_path("phase1");
  const auto message = [&](const std::string& line) {
    try {
      load_scenario_file(path, {line});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("lidar.sectors = -3"),
            "--set 'lidar.sectors = -3':1: lidar.sectors: value -3 out of range [1, 360]");
  EXPECT_NE(message("lidar.bogus = 1").find("--set 'lidar.bogus = 1':1: lidar.bogus: unknown key"),
            std::string::npos);
  EXPECT_EQ(message("observation.goal_distance_scale_m = 0.5"),
            "--set 'observation.goal_distance_scale_m = 0.5':1: "
            "observation.goal_distance_scale_m: value 0.5 out of range [1, 1e+06]");
  EXPECT_EQ(message("observation.goal_distance_scale_m = 21.2"), "accepted");
  EXPECT_NE(message("lidar.sectors =").find("--set 'lidar.sectors ='"), std::string::npos);
  // a check across fields still names the file
  EXPECT_EQ(message("arena.width_m = 1.5").rfind(path + ": episode.margin_m", 0), 0u)
      << message("arena.width_m = 1.5");
}

}  // namespace
}  // namespace usv

namespace usv {
namespace {

TEST(ScenarioOverrides, AnOverlayFileIsMergedWholeAndNamedInErrors) {
  const std::string path = resolve_scenario_path("test");
  const ScenarioSpec rtk = load_scenario_file(path, {"@realism/rtk"});
  EXPECT_DOUBLE_EQ(rtk.timing.lidar_delay.max, 0.128);
  EXPECT_DOUBLE_EQ(rtk.sensors.gnss_sigma, 0.01);
  EXPECT_DOUBLE_EQ(rtk.lidar.noise_variance, 0.0009);
  // the rest of the tables the overlay touches stands
  EXPECT_EQ(rtk.lidar.sectors, load_scenario_file(path).lidar.sectors);
  // the training overlay draws its delays and every vessel factor
  const ScenarioSpec train =
      load_scenario_file(resolve_scenario_path("open-sea"), {"@realism/train"});
  EXPECT_DOUBLE_EQ(train.timing.pose_delay.max, 0.3);
  EXPECT_DOUBLE_EQ(train.vessel_variation.lag.min, 0.8);
  EXPECT_TRUE(train.vessel_variation.varies());
  // a later line wins over the overlay
  EXPECT_DOUBLE_EQ(
      load_scenario_file(path, {"@realism/rtk", "sensors.gnss_sigma_m = 0.5"}).sensors.gnss_sigma,
      0.5);
  const test::ScratchDir dir;
  const std::string bad = dir.file("bad.toml");
  std::ofstream(bad) << "[sensors]\nlidar_dropout = 0.1\nheading_sigma_deg = 500\n";
  try {
    load_scenario_file(path, {std::string("@").append(bad)});
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(bad + ":3:"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("sensors.heading_sigma_deg"), std::string::npos);
  }
  EXPECT_THROW(load_scenario_file(path, {std::string("@").append(dir.file("missing.toml"))}),
               InputError);
}

}  // namespace
}  // namespace usv

// rl/src/nav/mission_runner.cpp and mission_replay.cpp on constructed encounters: the switching
// hybrid hands the helm to the policy near an uncharted buoy and back to pursuit in clear water,
// pursuit alone runs into it (counted uncharted, a buoy), results are the same for any thread
// count, and a recorded mission replays exactly.
#include "usvrl/nav/mission_runner.hpp"

#include "support/scratch_dir.hpp"

#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace usv::rl::nav {
namespace {

// Stands in for a policy: always full push, turning to port.
class PortTurner final : public Controller {
 public:
  void act(const BatchEnv&, const int*, int count, float* actions) override {
    for (int k = 0; k < count; ++k) {
      actions[2 * k] = 1.0f;
      actions[2 * k + 1] = 0.6f;
    }
  }
};

constexpr double kBuoyX = 150, kLaneY = 500;

// Open water, 1 km square, one uncharted buoy on the line y = 500.
ChartSpec one_buoy_chart() {
  ChartSpec c;
  c.name = "one-buoy";
  c.source = "one-buoy.toml";
  c.width = c.height = 1000;
  ChartObstacle buoy;
  buoy.kind = ChartKind::kBuoy;
  buoy.charted = false;
  buoy.x = kBuoyX;
  buoy.y = kLaneY;
  buoy.radius = 0.4;
  buoy.height = 0.8;
  c.obstacles.push_back(buoy);
  return c;
}

// phase 2's vessel, lidar, reward and episode rules (its Level II sea: the chart's water is calm)
ScenarioSpec calm_base() {
  return load_scenario_file(std::string(USV_SCENARIO_DIR) + "/phase2.toml");
}

std::vector<PlannedMission> lane_missions(const OccupancyGrid& grid, int count) {
  GlobalPlanner planner(grid);
  std::vector<PlannedMission> missions;
  for (int m = 0; m < count; ++m) {
    PlannedMission p;
    p.mission = ChartMission{100, kLaneY, 0.0, 260, kLaneY};
    p.plan = planner.plan(100, kLaneY, 260, kLaneY);
    missions.push_back(p);
  }
  return missions;
}

TEST(NavRunner, SwitchingHandsTheHelmToThePolicyNearAnObstacleAndBack) {
  const ChartSpec chart = one_buoy_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  RunOptions options;
  options.settings.controller = ControllerKind::kSwitching;
  options.record_mission = 0;
  PortTurner turner;
  const NavigationRun run =
      run_missions(chart, calm_base(), grid, lane_missions(grid, 1), &turner, options);
  const MissionRecord& r = run.missions[0];
  const std::vector<ReplayStep>& steps = run.replay.steps;
  ASSERT_EQ(steps.size(), static_cast<std::size_t>(r.steps));
  int first_policy = -1, back_to_pursuit = -1;
  for (int k = 0; k < static_cast<int>(steps.size()); ++k) {
    if (first_policy < 0 && steps[k].policy) first_policy = k;
    if (first_policy >= 0 && back_to_pursuit < 0 && !steps[k].policy) back_to_pursuit = k;
  }
  ASSERT_GE(first_policy, 1) << "the policy never took the helm";
  // the boat saw the buoy inside the 6 m switching range (the pose before that action)
  const ReplayStep& before = steps[first_policy - 1];
  const double gap = std::hypot(before.x - kBuoyX, before.y - kLaneY) - 0.4;
  EXPECT_LT(gap, 6.5);
  EXPECT_GT(gap, 3.0);
  for (int k = 0; k < first_policy; ++k) EXPECT_FALSE(steps[k].policy);
  ASSERT_GT(back_to_pursuit, first_policy) << "pursuit never came back";
  EXPECT_GT(r.policy_steps, 0);
  EXPECT_LT(r.policy_steps, r.steps);
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
}

TEST(NavRunner, PursuitAloneHitsTheUnchartedBuoyOnItsPath) {
  const ChartSpec chart = one_buoy_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  RunOptions options;
  options.settings.controller = ControllerKind::kPursuit;
  const NavigationRun run =
      run_missions(chart, calm_base(), grid, lane_missions(grid, 1), nullptr, options);
  const MissionRecord& r = run.missions[0];
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_EQ(r.collision_charted, 0);
  EXPECT_EQ(r.collision_chart_kind, static_cast<int>(ChartKind::kBuoy));
  EXPECT_EQ(r.collision_chart_obstacle, 0);
  EXPECT_EQ(r.policy_steps, 0);
  EXPECT_NEAR(r.track.back().x, kBuoyX, 2.0);
}

TEST(NavRunner, SameResultsForAnyThreadCountAndAnExactReplay) {
  ChartSpec chart = one_buoy_chart();
  const OccupancyGrid grid(chart, GridSettings{.cell = 1.0});
  std::vector<PlannedMission> missions = lane_missions(grid, 3);
  GlobalPlanner planner(grid);
  missions[1].mission = ChartMission{100, 300, 0.5, 300, 420};
  missions[1].plan = planner.plan(100, 300, 300, 420);
  RunOptions options;
  options.settings.controller = ControllerKind::kSwitching;
  options.record_mission = 1;
  PortTurner turner;
  options.threads = 1;
  const NavigationRun one = run_missions(chart, calm_base(), grid, missions, &turner, options);
  options.threads = 2;
  const NavigationRun two = run_missions(chart, calm_base(), grid, missions, &turner, options);
  EXPECT_EQ(one.hash, two.hash);
  EXPECT_EQ(one.steps, two.steps);
  for (int m = 0; m < 3; ++m) {
    EXPECT_EQ(one.missions[m].outcome, two.missions[m].outcome);
    EXPECT_EQ(one.missions[m].driven_path, two.missions[m].driven_path);
  }
  // the recorded mission, through its file, in a world of its own
  const test::ScratchDir dir;
  const std::string file = dir.file("mission.json");
  MissionReplay replay = one.replay;
  replay.map = "one-buoy.toml";
  replay.scenario = std::string(USV_SCENARIO_DIR) + "/phase2.toml";
  save_replay(replay, file);
  const MissionReplay loaded = load_replay(file);
  ASSERT_EQ(loaded.steps.size(), replay.steps.size());
  EXPECT_EQ(loaded.world_key, 1u);
  ReplayPlayer player(navigation_scenario(calm_base(), chart, loaded.max_steps), loaded);
  while (player.step()) {
  }
  EXPECT_EQ(player.steps_done(), static_cast<int>(loaded.steps.size()));
  EXPECT_EQ(player.max_pose_error(), 0.0);
  EXPECT_EQ(player.outcome(), one.missions[1].outcome);
}

TEST(NavRunner, RefusesABrokenReplayFile) {
  const test::ScratchDir dir;
  const std::string file = dir.file("bad.json");
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs("{\"format\": \"usv-mission-replay-1\", \"map\": 3}", f);
    std::fclose(f);
  }
  try {
    load_replay(file);
    FAIL() << "no refusal";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json: map: "), std::string::npos) << e.what();
  }
}

// What the file reader refuses beyond syntax: numbers out of range (a start at 1e300 would put
// the hull at infinity) and values of another type where the writer writes integers (1e300 as an
// int was undefined behaviour; the mission_replay fuzz harness found it), each by file and field.
TEST(NavRunner, RefusesReplayValuesOutOfRangeOrOfAnotherType) {
  const test::ScratchDir dir;
  const std::string file = dir.file("bad.json");
  // the message for a replay with these fields and the rest valid
  const auto error_of = [&](const std::string& world_key, const std::string& max_steps,
                            const std::string& mission, const std::string& step) {
    const std::string text =
        R"({"format": "usv-mission-replay-1", "map": "m.toml", "scenario": "s.toml", "seed": 1, )"
        R"("controller": "pursuit", "outcome": "none", "planned": [[1, 2]], "world_key": )" +
        world_key + R"(, "max_steps": )" + max_steps + R"(, "mission": )" + mission +
        R"(, "steps": [)" + step + "]}";
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    try {
      load_replay(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string mission = "[100, 500, 0, 260, 500]", step = "[1, 0, 3, 4, 0, 0, 5, 6, 0]";
  EXPECT_EQ(error_of("0", "9", mission, step), "no error");
  EXPECT_EQ(error_of("0", "1e300", mission, step),
            file + ": max_steps: expected an integer in [-2147483648, 2147483647], got 1e+300");
  EXPECT_EQ(error_of("0", "4294967297", mission, step),
            file + ": max_steps: expected an integer in [-2147483648, 2147483647], got 4294967297");
  EXPECT_EQ(error_of("-1", "9", mission, step),
            file + ": world_key: expected an integer in [0, 4294967295], got -1");
  EXPECT_EQ(error_of("0", "9", mission, "[1, 0, 3, 4, 1e300, 0, 5, 6, 0]"),
            file + ": steps[0].terminal: expected 0 or 1, got 1e+300");
  EXPECT_EQ(error_of("0", "9", mission, "[1, 0, 3, 4, 0, true, 5, 6, 0]"),
            file + ": steps[0].policy: expected 0 or 1, got boolean");
  EXPECT_EQ(error_of("0", "9", mission, "[1, 0, 3, 4, 0, 0, 5, 6]"),
            file + ": steps[0]: expected an array of 9 numbers, got array");
  EXPECT_EQ(error_of("0", "9", mission, "[1e39, 0, 3, 4, 0, 0, 5, 6, 0]"),
            file + ": steps[0].push: 1e+39 is outside +-3.4028234663852886e+38");
  EXPECT_EQ(error_of("0", "9", "[1e300, 500, 0, 260, 500]", step),
            file + ": mission[0]: 1e+300 is outside +-100000.0");
  EXPECT_EQ(error_of("0", "9", "[100, 500, 7, 260, 500]", step),
            file + ": mission[2]: 7 is outside +-6.283185308179586");
}

}  // namespace
}  // namespace usv::rl::nav

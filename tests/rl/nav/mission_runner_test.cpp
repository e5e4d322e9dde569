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

GridSettings coarse() {
  GridSettings g;
  g.cell = 1.0;
  return g;
}

TEST(NavRunner, SwitchingHandsTheHelmToThePolicyNearAnObstacleAndBack) {
  const ChartSpec chart = one_buoy_chart();
  const OccupancyGrid grid(chart, coarse());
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
  const OccupancyGrid grid(chart, coarse());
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
  const OccupancyGrid grid(chart, coarse());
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

}  // namespace
}  // namespace usv::rl::nav

// Tests the view-limited expert (rl/src/planners/expert_seen.cpp through the expert as a
// Controller): it plans on the lidar returns of the episode so far, so an obstacle beyond the
// lidar's range changes nothing until it is seen, and is avoided once it is.
#include "usvrl/planners/expert.hpp"

#include "usv/usv.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace usv::rl {
namespace {

// Calm open water, 40 m x 20 m; the boat starts at (5, 10) heading for a goal 30 m east.
ScenarioSpec open_water(bool buoy_on_course) {
  ScenarioSpec s = load_scenario_file(resolve_scenario_path("phase1"));
  s.arena_width = 40;
  s.arena_height = 20;
  s.water.waves = wave_level(0);
  s.water.current_speed = 0;
  s.water.wind_speed = 0;
  s.episode.max_steps = 400;
  s.obstacles.clear();
  // 15 m ahead: beyond the 10 m lidar until the boat has run about 5 m
  if (buoy_on_course) {
    s.obstacles.push_back(ObstacleSpec{ObstacleKind::kBuoy, 20, 10.1, 0.4});
    s.obstacles.back().height = 1.0;  // every ring sees it
  }
  return s;
}

struct Drive {
  std::vector<float> turns;  // the command of every step
  Outcome outcome = Outcome::kNone;
};

Drive drive(const ScenarioSpec& s, ExpertView view, int steps) {
  EnvConfig config;
  config.world_mission = {WorldMission{5, 10, 0, 35, 10}};
  BatchEnv env(s, config);
  env.reset();
  ExpertController expert(s, view);
  expert.begin_episode(env, 0);
  Drive run;
  const int world = 0;
  for (int k = 0; k < steps; ++k) {
    float action[2];
    expert.act(env, &world, 1, action);
    run.turns.push_back(action[1]);
    env.step(action);
    if (env.terminated()[0] || env.truncated()[0]) {
      run.outcome = env.episode_records()[0].outcome;
      break;
    }
  }
  return run;
}

TEST(ExpertSeen, AnObstacleOutOfRangeChangesNothingUntilSeen) {
  const Drive empty = drive(open_water(false), ExpertView::kSeen, 20);
  const Drive seen = drive(open_water(true), ExpertView::kSeen, 20);
  const Drive map = drive(open_water(true), ExpertView::kMap, 20);
  ASSERT_EQ(seen.turns.size(), 20u);
  // the first 2 s: the buoy is over 10 m away, and only the map knows it
  EXPECT_EQ(seen.turns, empty.turns);
  EXPECT_NE(map.turns, empty.turns);
}

TEST(ExpertSeen, AvoidsWhatItHasSeenAndReachesTheGoal) {
  EXPECT_EQ(drive(open_water(true), ExpertView::kSeen, 400).outcome, Outcome::kSuccess);
  EXPECT_EQ(drive(open_water(true), ExpertView::kMap, 400).outcome, Outcome::kSuccess);
}

TEST(ExpertSeen, InOpenWaterPlansAsTheMapKnowingExpert) {
  EXPECT_EQ(drive(open_water(false), ExpertView::kSeen, 400).turns,
            drive(open_water(false), ExpertView::kMap, 400).turns);
}

}  // namespace
}  // namespace usv::rl

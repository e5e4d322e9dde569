// Tests rl/src/planners/dwa.cpp: the lidar features as points, the window, the choice in hand-built
// scenes, that no colliding roll-out is chosen, determinism, and a small phase 2 evaluation.
#include "usvrl/planners/dwa.hpp"

#include "support/scenes.hpp"
#include "usvrl/eval/evaluate.hpp"

#include "usv/dynamics.hpp"
#include "usv/trials.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace usv::rl {
namespace {

constexpr double kDegree = kPi / 180;

// A hand-built observation of phase 2's layout (3 rings x 30 sectors, normalised), every beam
// at "no return" until set.
struct Scene {
  ScenarioSpec scenario = test::scenario("phase2");
  double top = compile_model(scenario.vessel, scenario.water, scenario.step).top_speed;
  std::vector<float> obs = std::vector<float>(94, 1.0f);

  Scene(double goal_distance, double goal_bearing, double u, double r) {
    obs[0] = static_cast<float>(goal_distance / std::hypot(30.0, 30.0));
    obs[1] = static_cast<float>(goal_bearing / kPi);
    obs[2] = static_cast<float>(u / top);
    obs[3] = static_cast<float>(r);
  }
  void set_range(int ring, int sector, double range) {
    obs[4 + ring * 30 + sector] = static_cast<float>(range / 10.0);
  }
  // sectors [first, last] of the +1 degree ring at `range`
  void wall(int first, int last, double range) {
    for (int s = first; s <= last; ++s) set_range(0, s, range);
  }
};

// settled at full push, helm centred
ActuatorState cruising(const ScenarioSpec& s) {
  ActuatorState a;
  a.push = 1;
  a.thrust_port = a.thrust_starboard = static_cast<Real>(s.vessel.jets.max_thrust);
  return a;
}

TEST(DwaPoints, HandBuiltObservationBecomesBodyFramePoints) {
  Scene scene(10, 0, 1, 0);
  scene.set_range(0, 15, 4.0);    // +1 degree ring: a buoy 4 m off, sector 15 = [0, 6] degrees
  scene.set_range(2, 3, 1.3057);  // -15 degree ring at its water reach (1.306 m): water
  scene.set_range(1, 20, 2.3);    // -7 degree ring sees a reef edge at 2.3 m, sector [30, 36]
  scene.set_range(2, 20, 1.1);    // and the -15 degree ring the same reef nearer: 1.1 m counts
  const DwaPlanner planner(scene.scenario, DwaSettings{});
  BodyPoints points;
  planner.observation_points(scene.obs.data(), points);
  ASSERT_EQ(points.x.size(), 6u);  // two sectors, three points across each
  const double bearings[6] = {1, 3, 5, 31, 33, 35};
  const double ranges[6] = {4.0, 4.0, 4.0, 1.1, 1.1, 1.1};
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(points.x[i], ranges[i] * std::cos(bearings[i] * kDegree), 1e-5) << i;
    EXPECT_NEAR(points.y[i], ranges[i] * std::sin(bearings[i] * kDegree), 1e-5) << i;
  }
  // one point per sector puts it on the sector's centre line
  DwaSettings one;
  one.points_per_sector = 1;
  DwaPlanner(scene.scenario, one).observation_points(scene.obs.data(), points);
  ASSERT_EQ(points.x.size(), 2u);
  EXPECT_NEAR(std::atan2(points.y[0], points.x[0]), 3 * kDegree, 1e-6);
}

TEST(DwaPoints, LiveObservationPointsLieOnTheObstacle) {
  ScenarioSpec s = test::open_water();
  s.episode.start_x = 5, s.episode.start_y = 7.5, s.episode.start_heading = 0.3;
  s.obstacles = {test::buoy(9, 8.5)};
  BatchEnv env(s, EnvConfig{});
  const DwaPlanner planner(s, DwaSettings{});
  BodyPoints points;
  planner.observation_points(env.observations(), points);
  ASSERT_FALSE(points.x.empty());
  // the buoy's centre in the body frame; a point is on its near side, within a sector's arc
  const double dx = 4, dy = 1, c = std::cos(0.3), si = std::sin(0.3);
  const double bx = c * dx + si * dy, by = -si * dx + c * dy;
  for (std::size_t i = 0; i < points.x.size(); ++i) {
    const double gap = std::hypot(points.x[i] - bx, points.y[i] - by);
    EXPECT_LT(gap, 0.3 + 4.0 * 6 * kDegree) << i;
    EXPECT_LT(std::hypot(points.x[i], points.y[i]), std::hypot(bx, by)) << i;
  }
}

TEST(DwaWindow, RespectsTheActuatorLimits) {
  const ScenarioSpec s = test::scenario("phase2");
  DwaSettings narrow;
  narrow.push_step = 0.2, narrow.turn_step = 0.3;
  const DwaPlanner planner(s, narrow);
  std::vector<float> push, turn;
  ActuatorState now;
  now.push = 0.9, now.turn = -0.9;
  planner.window(now, push, turn);
  ASSERT_EQ(push.size(), 4u);
  ASSERT_EQ(turn.size(), 11u);
  EXPECT_FLOAT_EQ(push.front(), 0.7f);
  EXPECT_FLOAT_EQ(push.back(), 1.0f);  // clipped at full push
  EXPECT_FLOAT_EQ(turn.front(), -1.0f);
  EXPECT_FLOAT_EQ(turn.back(), -0.6f);
  for (const float p : push) EXPECT_TRUE(p >= 0.7f - 1e-6f && p <= 1.0f) << p;
  for (const float t : turn) EXPECT_TRUE(t >= -1.0f && t <= -0.6f + 1e-6f) << t;
  // a stopped boat (push 0 at reset) samples from min_push up
  planner.window(ActuatorState{}, push, turn);
  EXPECT_FLOAT_EQ(push.front(), narrow.min_push);
  EXPECT_NEAR(push.back(), narrow.min_push + 0.2, 1e-6);
  EXPECT_FLOAT_EQ(turn.front(), -0.3f);
  EXPECT_FLOAT_EQ(turn.back(), 0.3f);
  // the default window spans the whole command range
  const DwaPlanner wide(s, DwaSettings{});
  wide.window(now, push, turn);
  EXPECT_FLOAT_EQ(push.front(), DwaSettings{}.min_push);
  EXPECT_FLOAT_EQ(push.back(), 1.0f);
  EXPECT_FLOAT_EQ(turn.front(), -1.0f);
  EXPECT_FLOAT_EQ(turn.back(), 1.0f);
}

TEST(DwaChoice, OpenWaterHeadsForTheGoalAtFullPush) {
  Scene ahead(12, 0, 1.2, 0);
  DwaPlanner planner(ahead.scenario, DwaSettings{});
  const DwaCandidate straight = planner.plan(ahead.obs.data(), cruising(ahead.scenario));
  EXPECT_FLOAT_EQ(straight.push, 1.0f);
  EXPECT_FLOAT_EQ(straight.turn, 0.0f);
  // the goal 86 degrees to port: a hard turn. The turn window's samples are 0.2 apart; the
  // vessel's differential gain (0.36) makes turn 0.4 about the yaw moment full helm gave the
  // earlier fit (gain 0.15), so 0.4 and above is a hard turn
  Scene port(12, 1.5, 1.2, 0);
  EXPECT_GT(planner.plan(port.obs.data(), cruising(port.scenario)).turn, 0.3f);
}

TEST(DwaChoice, TurnsAwayFromAnObstacleDeadAhead) {
  Scene scene(12, 0, 1.2, 0);
  scene.wall(14, 15, 3.0);  // a buoy 3 m dead ahead, the goal behind it
  DwaPlanner planner(scene.scenario, DwaSettings{});
  std::vector<DwaCandidate> all;
  const DwaCandidate chosen = planner.plan(scene.obs.data(), cruising(scene.scenario), &all);
  EXPECT_TRUE(chosen.feasible);
  EXPECT_GE(std::fabs(chosen.turn), 0.2f);
  // holding the course at full push would hit it
  const int straight = 3 * 11 + 5;
  ASSERT_FLOAT_EQ(all[straight].push, 1.0f);
  ASSERT_FLOAT_EQ(all[straight].turn, 0.0f);
  EXPECT_FALSE(all[straight].feasible);
}

TEST(DwaChoice, TurnsTowardTheClearSide) {
  for (const int side : {+1, -1}) {
    Scene scene(12, 0, 1.2, 0);
    // a wall 3 m off from one beam to 6 degrees past the bow; open water beyond
    if (side > 0) scene.wall(0, 15, 3.0);
    if (side < 0) scene.wall(14, 29, 3.0);
    DwaPlanner planner(scene.scenario, DwaSettings{});
    const DwaCandidate chosen = planner.plan(scene.obs.data(), cruising(scene.scenario));
    EXPECT_TRUE(chosen.feasible);
    EXPECT_GT(side * chosen.turn, 0.2f) << "side " << side;  // > 0: to port
  }
}

// Rolls `command` out, held, in calm water from the scene's state and returns the smallest
// distance from the hull centre to a point inside the fan: an independent check of the gap.
double nearest_fan_point(const Scene& scene, const BodyPoints& points, const DwaCandidate& command,
                         int steps) {
  WaterSpec calm;
  const Model model = compile_model(scene.scenario.vessel, calm, scene.scenario.step);
  State s = make_state(1, 0);
  WorldStart start;
  start.u = static_cast<Real>(scene.obs[2] * scene.top);
  start.push = 1;
  reset_world(model, s, 0, start);
  const Real action[2] = {command.push, command.turn};
  double nearest = 1e9;
  for (int k = 0; k < steps; ++k) {
    step_dynamics(model, s, action, 1);
    const double c = std::cos(s.hull_psi[0]), si = std::sin(s.hull_psi[0]);
    for (std::size_t i = 0; i < points.x.size(); ++i) {
      const double dx = points.x[i] - s.hull_x[0], dy = points.y[i] - s.hull_y[0];
      if (c * dx + si * dy < 0) continue;  // behind the beam: the hull box rule
      nearest = std::min(nearest, std::hypot(dx, dy));
    }
  }
  return nearest;
}

TEST(DwaChoice, NeverChoosesARollOutIntoAnObstacle) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> sector(0, 29), width(1, 8);
  std::uniform_real_distribution<double> range(1.5, 6.0), bearing(-kPi, kPi);
  const DwaSettings settings;
  int infeasible_seen = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Scene scene(8 + 4 * (trial % 3), bearing(rng), 1.2, 0);
    for (int wall = 0; wall < 3; ++wall) {
      const int first = sector(rng);
      scene.wall(first, std::min(29, first + width(rng)), range(rng));
    }
    DwaPlanner planner(scene.scenario, settings);
    std::vector<DwaCandidate> all;
    const DwaCandidate chosen = planner.plan(scene.obs.data(), cruising(scene.scenario), &all);
    const bool any_feasible =
        std::any_of(all.begin(), all.end(), [](const DwaCandidate& c) { return c.feasible; });
    infeasible_seen +=
        std::count_if(all.begin(), all.end(), [](const DwaCandidate& c) { return !c.feasible; });
    if (!any_feasible) continue;
    EXPECT_TRUE(chosen.feasible) << "trial " << trial;
    EXPECT_GE(chosen.min_gap, settings.margin) << "trial " << trial;
    BodyPoints points;
    planner.observation_points(scene.obs.data(), points);
    if (chosen.arrived) continue;
    EXPECT_GE(nearest_fan_point(scene, points, chosen, planner.horizon_steps()),
              scene.scenario.reward.collision_range + settings.margin - 1e-3)
        << "trial " << trial;
  }
  EXPECT_GT(infeasible_seen, 100);  // the scenes did put obstacles in the way
}

// A phase 2 batch a few steps in, so the worlds are moving and turning.
BatchEnv moving_batch(int worlds) {
  EnvConfig config;
  config.num_worlds = worlds;
  config.seed = 5;
  BatchEnv env(test::scenario("phase2"), config);
  DwaPlanner planner(env.scenario(), DwaSettings{}, 1);
  std::vector<int> all(worlds);
  for (int w = 0; w < worlds; ++w) all[w] = w;
  std::vector<float> actions(2 * worlds);
  for (int step = 0; step < 15; ++step) {
    planner.act(env, all.data(), worlds, actions.data());
    env.step(actions.data());
  }
  return env;
}

TEST(DwaDeterminism, ActionsDependOnTheWorldAloneForAnyThreadCount) {
  const BatchEnv env = moving_batch(12);
  std::vector<int> all(12);
  for (int w = 0; w < 12; ++w) all[w] = w;
  std::vector<float> reference(24);
  DwaPlanner(env.scenario(), DwaSettings{}, 1).act(env, all.data(), 12, reference.data());
  const std::vector<int> some = {9, 2, 7, 11, 0};
  std::vector<float> actions(10);
  DwaPlanner two(env.scenario(), DwaSettings{}, 2);
  two.act(env, some.data(), 5, actions.data());
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(actions[2 * i], reference[2 * some[i]]) << some[i];
    EXPECT_EQ(actions[2 * i + 1], reference[2 * some[i] + 1]) << some[i];
  }
  // and after a larger call grew the scratch, a single world still gets the same action
  two.act(env, some.data() + 2, 1, actions.data());
  EXPECT_EQ(actions[0], reference[2 * 7]);
  EXPECT_EQ(actions[1], reference[2 * 7 + 1]);
}

EvalSpec eval_spec(int episodes, std::uint64_t seed, int threads, int chunk = 4096) {
  EvalSpec s;
  s.episodes = episodes;
  s.seed = seed;
  s.threads = threads;
  s.chunk_worlds = chunk;
  return s;
}

TEST(DwaDeterminism, EvaluationDoesNotDependOnThreadsOrChunking) {
  const ScenarioSpec s = test::scenario("phase2");
  DwaPlanner one(s, DwaSettings{}, 1), two(s, DwaSettings{}, 2);
  const EvalResult a = evaluate(s, one, eval_spec(4, 9, 1));
  const EvalResult b = evaluate(s, two, eval_spec(4, 9, 2, 3));
  EXPECT_EQ(a.success, b.success);
  EXPECT_EQ(a.collision, b.collision);
  EXPECT_EQ(a.mean_return, b.mean_return);  // bitwise
  EXPECT_EQ(a.mean_steps, b.mean_steps);
  EXPECT_EQ(a.policy_parameters, 0);
}

TEST(DwaEvaluation, SucceedsOnMostPhase2Episodes) {
  // 30 episodes at seed 3 (neither the tuning seeds 7 and 8 nor the test seed 1000): measured 28
  // successes, 2 collisions; the bound leaves 4 episodes for compiler and platform differences
  const ScenarioSpec s = test::scenario("phase2");
  DwaPlanner planner(s, load_dwa_file(resolve_dwa_path("default")), 2);
  const EvalResult r = evaluate(s, planner, eval_spec(30, 3, 2));
  EXPECT_GE(r.success, 24) << r.collision << " collisions, " << r.lost << " lost";
}

}  // namespace
}  // namespace usv::rl

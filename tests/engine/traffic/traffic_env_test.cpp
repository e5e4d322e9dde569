// Tests engine/src/traffic/ and engine/src/env/env_traffic.cpp: vessels drawn into the world's
// slots and moved by their motion models, seen by the lidar, collided with, scored as encounters,
// and observed through the target channel.
#include "support/scenes.hpp"

#include "usv/colregs.hpp"
#include "usv/traffic_pilot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace usv {
namespace {

EnvConfig config(int worlds, int threads = 1) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.num_threads = threads;
  c.seed = 5;
  return c;
}

// The head-on file's sea, arena and rules with one fixed-pose vessel in place of its encounter,
// the boat starting at (20, 5) heading north for a goal at (20, 33).
ScenarioSpec with_vessel(const TrafficVesselSpec& v) {
  ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/head-on.toml");
  s.water.waves = wave_level(0);
  s.water.current_speed = 0;
  s.water.wind_speed = 0;
  s.traffic->vessels = {v};
  s.episode.start = StartRule::kFixed;
  s.episode.start_x = 20, s.episode.start_y = 5, s.episode.start_heading = kPi / 2;
  s.episode.face_goal = false;
  s.episode.start_underway = false;
  return s;
}

EnvConfig north(int worlds = 1) {
  EnvConfig c = config(worlds);
  c.world_mission.assign(worlds, WorldMission{20, 5, kPi / 2, 20, 33});
  return c;
}

TrafficVesselSpec absolute(double x, double y, double heading_deg, double speed) {
  TrafficVesselSpec v;
  v.placement = TrafficPlacement::kAbsolute;
  v.x = x, v.y = y, v.heading = heading_deg * kPi / 180, v.speed = Range{speed, speed};
  v.length = Range{2, 2}, v.beam = Range{0.8, 0.8};
  return v;
}

int slot(const BatchEnv& env, int w, int k) {
  return w * env.num_obstacles() + env.traffic_first()[w] + k;
}

void step_n(BatchEnv& env, int n, float push, float turn = 0) {
  std::vector<float> a(2 * static_cast<std::size_t>(env.num_worlds()));
  for (int w = 0; w < env.num_worlds(); ++w) a[2 * w] = push, a[2 * w + 1] = turn;
  for (int i = 0; i < n; ++i) env.step(a.data());
}

TEST(TrafficEnv, ATrackHoldsItsVelocityExactlyInTime) {
  BatchEnv env(with_vessel(absolute(35, 10, 90, 0.8)), north());
  ASSERT_EQ(env.traffic_counts()[0], 1);
  ASSERT_EQ(env.max_traffic(), 1);
  const int o = slot(env, 0, 0);
  EXPECT_FLOAT_EQ(env.obstacle_x()[o], 35);
  EXPECT_FLOAT_EQ(env.obstacle_y()[o], 10);
  step_n(env, 50, 0);
  EXPECT_NEAR(env.obstacle_x()[o], 35, 1e-4);
  EXPECT_NEAR(env.obstacle_y()[o], 10 + 0.8 * 5.0, 1e-3);
  EXPECT_NEAR(env.obstacle_vy()[o], 0.8, 1e-6);
  const BatchEnv::WorldLayout layout = env.layout(0);
  ASSERT_EQ(layout.obstacles.size(), 1u);
  EXPECT_EQ(layout.obstacles[0].kind, ObstacleKind::kVessel);
  EXPECT_NEAR(layout.obstacles[0].length, 2.0, 1e-6);
}

TEST(TrafficEnv, AWaypointTrackIsInterpolatedAndExtrapolated) {
  TrafficVesselSpec v;
  v.placement = TrafficPlacement::kWaypoints;
  v.waypoints = {{0, 30, 10}, {10, 35, 10}, {20, 35, 15}};
  v.x = 30, v.y = 10, v.heading = 0;
  BatchEnv env(with_vessel(v), north());
  const int o = slot(env, 0, 0);
  step_n(env, 150, 0);  // 15 s: halfway along the second leg
  EXPECT_NEAR(env.obstacle_x()[o], 35, 1e-4);
  EXPECT_NEAR(env.obstacle_y()[o], 12.5, 1e-4);
  EXPECT_NEAR(env.obstacle_yaw()[o], kPi / 2, 1e-4);
  step_n(env, 100, 0);  // 25 s: past the last waypoint on the last leg's velocity
  EXPECT_NEAR(env.obstacle_y()[o], 17.5, 1e-3);
}

TEST(TrafficEnv, TheLidarSeesAVesselAndTheHullCollidesWithIt) {
  // a vessel lying across the course 6 m ahead, then one coming straight at the boat
  BatchEnv still(with_vessel(absolute(20, 11, 0, 0)), north());
  const float* f = still.true_features();
  EXPECT_LT(*std::min_element(f, f + 90), 6.0f);
  EXPECT_GT(*std::min_element(f, f + 90), 5.0f);

  BatchEnv env(with_vessel(absolute(20, 16, -90, 1.0)), north());
  int steps = 0;
  while (env.episode_records()[0].outcome == Outcome::kNone && steps < 200)
    step_n(env, 1, 0.8), ++steps;
  EXPECT_EQ(env.episode_records()[0].outcome, Outcome::kCollision);
  EXPECT_EQ(env.episode_records()[0].collision_kind, static_cast<int>(ObstacleKind::kVessel));
  EXPECT_LT(steps, 80);
}

// Heading change of vessel 0 of world 0 from its start over `steps`, most to starboard (<0) and
// at the end, in degrees.
struct Turn {
  double most_starboard = 0, final_change = 0;
};
Turn watch(BatchEnv& env, int steps, float push) {
  const int o = slot(env, 0, 0);
  const double start = env.obstacle_yaw()[o];
  Turn t;
  for (int i = 0; i < steps && env.episode_records()[0].outcome == Outcome::kNone; ++i) {
    step_n(env, 1, push);
    const double change = std::remainder(env.obstacle_yaw()[o] - start, 2 * kPi) * 180 / kPi;
    t.most_starboard = std::min(t.most_starboard, change);
    t.final_change = change;
  }
  return t;
}

TEST(TrafficEnv, ARuleFollowingGiveWayVesselTurnsToStarboardAndReturns) {
  // head-on, 25 m apart, the target a little to the boat's port: it classifies the boat at
  // 20 m, gives way, and comes back once the boat has passed
  TrafficVesselSpec v = absolute(19.5, 30, -90, 0.8);
  v.motion = TrafficMotion::kRuleFollowing;
  BatchEnv env(with_vessel(v), north());
  const Turn t = watch(env, 280, 0.5f);
  EXPECT_NEAR(t.most_starboard, -35.0, 1.0);
  EXPECT_NEAR(t.final_change, 0.0, 0.5);
}

TEST(TrafficEnv, ARuleFollowingStandOnVesselKeepsItsCourse) {
  // crossing from the boat's starboard side toward port: the boat is give-way, the target not
  TrafficVesselSpec v = absolute(32, 17, 180, 0.8);
  v.motion = TrafficMotion::kRuleFollowing;
  BatchEnv env(with_vessel(v), north());
  const Turn t = watch(env, 200, 0.5f);
  EXPECT_EQ(t.most_starboard, 0.0);
  EXPECT_EQ(t.final_change, 0.0);
}

TEST(TrafficEnv, EncounterPlacementMeetsTheBoatOnItsCourse) {
  // the Imazu construction: on course and speed both reach the meeting point at meet_time
  TrafficVesselSpec v;
  v.relative_course = Range{kPi / 2, kPi / 2};  // crossing from port toward starboard
  v.meet_time = Range{10, 10};
  v.meet_offset = Range{1, 1};
  v.speed = Range{0.6, 0.6};
  const ScenarioSpec s = with_vessel(v);
  BatchEnv env(s, north());
  const int o = slot(env, 0, 0);
  const double own = s.traffic->own_speed;
  // meeting point 10 s x own speed north of the start, the target 1 m to starboard (east) there
  EXPECT_NEAR(env.obstacle_x()[o] + 0.6 * 10, 20 + 1, 1e-4);
  EXPECT_NEAR(env.obstacle_y()[o], 5 + own * 10, 1e-4);
  EXPECT_NEAR(env.obstacle_yaw()[o], 0, 1e-6);  // heading east: 90 deg clockwise of north
}

TEST(TrafficEnv, ACommonMeetingTimeBringsEveryEncounterToTheBoatTogether) {
  // traffic.meet_time_s: one time per episode for all, their own meet_time_s ignored
  TrafficVesselSpec a;
  a.relative_course = Range{kPi / 2, kPi / 2};  // from port
  a.meet_time = Range{30, 30};
  a.speed = Range{0.6, 0.6};
  TrafficVesselSpec b = a;
  b.relative_course = Range{1.5 * kPi, 1.5 * kPi};  // from starboard
  b.speed = Range{1.1, 1.1};
  ScenarioSpec s = with_vessel(a);
  s.traffic->vessels.push_back(b);
  s.traffic->min_start_range = 0;
  s.traffic->common_meet_time = true;
  s.traffic->meet_time = Range{6, 14};
  BatchEnv env(s, north(8));
  const double own = s.traffic->own_speed;
  for (int w = 0; w < 8; ++w) {
    // both would be on the boat's course (x = 20) at the same time T, at (20, 5 + own T)
    const int i = slot(env, w, 0), j = slot(env, w, 1);
    const double ta = (20 - env.obstacle_x()[i]) / 0.6, tb = (env.obstacle_x()[j] - 20) / 1.1;
    EXPECT_NEAR(ta, tb, 1e-4) << w;
    EXPECT_GE(ta, 6 - 1e-4) << w;
    EXPECT_LE(ta, 14 + 1e-4) << w;
    EXPECT_NEAR(env.obstacle_y()[i], 5 + own * ta, 1e-3) << w;
    EXPECT_NEAR(env.obstacle_y()[j], 5 + own * tb, 1e-3) << w;
  }
}

TEST(TrafficEnv, EncountersAreScoredWhenTheEpisodeEnds) {
  // calm water, so that the boat holds its course and every draw classifies as head-on
  ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/head-on.toml");
  s.water.waves = wave_level(0);
  s.water.wind_speed = 0;
  s.water.current_speed = 0;
  BatchEnv env(s, config(16, 2));
  ASSERT_EQ(env.max_traffic(), 1);
  int scored = 0;
  std::vector<float> a(32);
  for (int i = 0; i < 300; ++i) {
    for (int w = 0; w < 16; ++w) {
      // toward the goal at half push
      const float* obs = env.observations() + w * env.obs_dim();
      a[2 * w] = 0.5f, a[2 * w + 1] = std::clamp(2.0f * obs[kObsGoalBearing], -1.0f, 1.0f);
    }
    env.step(a.data());
    for (int w = 0; w < 16; ++w) {
      if (!env.terminated()[w] && !env.truncated()[w]) continue;
      ASSERT_EQ(env.encounter_counts()[w], 1);
      const colregs::Result& r = env.encounter_results()[w];
      EXPECT_EQ(r.cls, colregs::Encounter::kHeadOn)
          << "world " << w << " outcome " << int(env.episode_records()[w].outcome) << " length "
          << env.episode_records()[w].length << " min range " << r.min_range;
      EXPECT_GT(r.min_range, 0.0);
      ++scored;
    }
  }
  EXPECT_GT(scored, 8);
}

// The COLREG reward term: each violation flag once, as it is committed, so that an episode's
// term is the reward times the flags its encounters end with; closeness only while approaching.
TEST(TrafficEnv, TheColregsRewardCountsEachViolationOnceAndCloseness) {
  ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/head-on.toml");
  s.reward.colregs_violation_reward = -7;
  BatchEnv env(s, config(16, 2));
  ScenarioSpec near = s;
  near.reward.colregs_violation_reward = 0;
  near.reward.colregs_closeness_reward = -1;
  BatchEnv closeness(near, config(16, 2));
  int flags = 0, ended = 0;
  std::vector<float> a(32);
  for (int i = 0; i < 300 && ended < 16; ++i) {
    for (int w = 0; w < 16; ++w) {
      // straight at the goal at full push: no give-way manoeuvre, so flags are committed
      const float* obs = env.observations() + w * env.obs_dim();
      a[2 * w] = 1.0f, a[2 * w + 1] = std::clamp(2.0f * obs[kObsGoalBearing], -1.0f, 1.0f);
    }
    env.step(a.data());
    closeness.step(a.data());
    for (int w = 0; w < 16; ++w) {
      if (!env.terminated()[w] && !env.truncated()[w]) continue;
      ASSERT_EQ(env.encounter_counts()[w], 1);
      const int n = std::popcount(env.encounter_results()[w].violations);
      EXPECT_EQ(env.episode_records()[w].terms[kColregsTerm], -7.0f * n) << "world " << w;
      EXPECT_LT(closeness.episode_records()[w].terms[kColregsTerm], 0.0f) << "world " << w;
      flags += n;
      ++ended;
    }
  }
  EXPECT_EQ(ended, 16);
  EXPECT_GT(flags, 0);  // the test would pass vacuously without a violation
}

TEST(TrafficEnv, TheTargetChannelReportsTheNearestVesselsInTheBodyFrame) {
  ScenarioSpec s = with_vessel(absolute(26, 13, 180, 0.5));  // 6 m east and 8 m north
  s.traffic->vessels.push_back(absolute(20, 40, 0, 0));      // 35 m: beyond a 30 m range
  s.observation.targets.count = 2;
  s.observation.targets.range = 30;
  BatchEnv env(s, north());
  const EnvSpec& spec = env.spec();
  ASSERT_EQ(env.obs_dim(), 94 + 2 * kTargetFeatures);
  ASSERT_EQ(spec.target_offset, 94);
  const float* t = env.observations() + spec.target_offset;
  EXPECT_EQ(t[0], 1.0f);
  EXPECT_NEAR(t[1] / spec.target_scale.range, 8.0, 1e-3);   // ahead
  EXPECT_NEAR(t[2] / spec.target_scale.range, -6.0, 1e-3);  // to starboard
  EXPECT_NEAR(t[3] / spec.target_scale.velocity, 0.0, 1e-3);
  EXPECT_NEAR(t[4] / spec.target_scale.velocity, 0.5, 1e-3);  // moving to port
  EXPECT_GT(t[6], 0.0f);                                      // closing
  for (int i = kTargetFeatures; i < 2 * kTargetFeatures; ++i) EXPECT_EQ(t[i], 0.0f);
  const auto named =
      std::find_if(spec.observation.begin(), spec.observation.end(),
                   [](const ObservationField& f) { return f.name == "target1_tcpa"; });
  ASSERT_NE(named, spec.observation.end());
  EXPECT_EQ(named->offset, 94 + kTargetFeatures + 6);
}

TEST(TrafficEnv, TargetDropoutAndNoiseChangeOnlyTheChannel) {
  ScenarioSpec s = with_vessel(absolute(26, 13, 180, 0.5));
  s.observation.targets.count = 1;
  ScenarioSpec noisy = s;
  noisy.observation.targets.position_sigma = 0.5;
  noisy.observation.targets.dropout = 0.5;
  BatchEnv clean(s, north(64)), seen(noisy, north(64));
  int dropped = 0, moved = 0;
  for (int w = 0; w < 64; ++w) {
    const float* a = clean.observations() + w * clean.obs_dim();
    const float* b = seen.observations() + w * seen.obs_dim();
    for (int i = 0; i < 94; ++i) EXPECT_EQ(a[i], b[i]);
    dropped += b[94] == 0.0f;
    moved += b[94] == 1.0f && a[95] != b[95];
  }
  EXPECT_GT(dropped, 16);
  EXPECT_LT(dropped, 48);
  EXPECT_EQ(moved, 64 - dropped);
}

// A density limit keeps the first vessels of the world's own draw (usv sweep --vessels).
TEST(TrafficEnv, ATrafficLimitKeepsTheFirstVesselsOfTheDraw) {
  const ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/random.toml");
  EnvConfig full = config(8), some = config(8);
  some.world_traffic_limit.assign(8, 2);
  some.world_traffic_limit[3] = 0;
  const BatchEnv all(s, full), two(s, some);
  for (int w = 0; w < 8; ++w) {
    ASSERT_EQ(all.traffic_counts()[w], 4);
    ASSERT_EQ(two.traffic_counts()[w], w == 3 ? 0 : 2);
    for (int k = 0; k < two.traffic_counts()[w]; ++k) {
      EXPECT_EQ(two.obstacle_x()[slot(two, w, k)], all.obstacle_x()[slot(all, w, k)]);
      EXPECT_EQ(two.obstacle_vy()[slot(two, w, k)], all.obstacle_vy()[slot(all, w, k)]);
    }
  }
  some.world_traffic_limit[0] = -2;
  EXPECT_THROW(BatchEnv(s, some), InputError);
}

// A pilot that holds one command, and one that steers by its observation (the goal bearing),
// so that a world's result depends on what its vessel observed.
class HoldPilot final : public TrafficPilot {
 public:
  HoldPilot(float push, float turn) : push_(push), turn_(turn) {}
  void act(const float*, int rows, int, float* actions) override {
    for (int i = 0; i < rows; ++i) actions[2 * i] = push_, actions[2 * i + 1] = turn_;
    calls += 1;
  }
  int calls = 0;

 private:
  float push_, turn_;
};

class HomingPilot final : public TrafficPilot {
 public:
  void act(const float* obs, int rows, int stride, float* actions) override {
    for (int i = 0; i < rows; ++i) {
      const float* o = obs + static_cast<std::size_t>(i) * stride;
      actions[2 * i] = 0.8f;
      actions[2 * i + 1] = std::clamp(2.0f * o[kObsGoalBearing], -1.0f, 1.0f);
    }
  }
};

TrafficVesselSpec piloted(double x, double y, double heading_deg, double speed, double goal_m) {
  TrafficVesselSpec v = absolute(x, y, heading_deg, speed);
  v.motion = TrafficMotion::kPolicy;
  v.policy = "pilot.usvpol";
  v.policy_where = "test.toml:7: traffic.vessels[0].policy";
  v.goal_distance = goal_m;
  return v;
}

TEST(TrafficEnv, APolicyVesselIsABoatOfTheModelMovedByItsPilot) {
  // the boat alone, underway east at top speed at (10, 20), full push for 3 s
  ScenarioSpec alone = with_vessel(absolute(35, 35, 0, 0));
  alone.episode.start_underway = true;
  EnvConfig c = config(1);
  c.world_mission.assign(1, WorldMission{10, 20, 0, 40, 20});
  BatchEnv boat(alone, c);
  step_n(boat, 30, 1.0f);
  // a policy vessel there, its pilot holding full push: the same boat in the same water
  const ScenarioSpec s = with_vessel(piloted(10, 20, 0, boat.model().top_speed, 30));
  BatchEnv env(s, north());
  ASSERT_EQ(env.pilot_lanes(), 1);
  const int o = slot(env, 0, 0);
  const BatchEnv::WorldLayout layout = env.layout(0);
  ASSERT_EQ(layout.obstacles.size(), 1u);
  EXPECT_FLOAT_EQ(layout.obstacles[0].length, s.vessel.hull.length);  // the model's hull box
  EXPECT_FLOAT_EQ(layout.obstacles[0].width, s.vessel.hull.beam);
  auto pilot = std::make_shared<HoldPilot>(1.0f, 0.0f);
  env.set_traffic_pilot(0, pilot);
  step_n(env, 30, 0);
  EXPECT_EQ(pilot->calls, 30);
  const State& boats = env.pilot_state();
  EXPECT_FLOAT_EQ(env.obstacle_x()[o], boats.hull_x[0]);
  EXPECT_FLOAT_EQ(env.obstacle_y()[o], boats.hull_y[0]);
  EXPECT_GT(boats.hull_x[0], 10 + 3.0);
  EXPECT_NEAR(boats.hull_x[0], boat.state().hull_x[0], 1e-4);
  EXPECT_NEAR(boats.hull_y[0], boat.state().hull_y[0], 1e-4);
  EXPECT_NEAR(env.obstacle_vx()[o], boat.state().hull_u[0], 1e-4);
}

TEST(TrafficEnv, APolicyVesselObservesTheBoatAsAnObstacleAndATarget) {
  // 2.5 m ahead of the boat, facing it: its lidar, 0.35 m up, sees the boat's 0.28 m hull only
  // this near, through the -7 deg ring (docs/traffic.md#policy-vessels)
  ScenarioSpec s = with_vessel(piloted(20, 7.5, -90, 0.0, 30));
  s.traffic->min_start_range = 0;
  BatchEnv env(s, north());
  const float* seen = env.pilot_observations();
  const float range_scale = env.spec().scale.range;
  float nearest = 1e9f;
  for (int f = 0; f < env.spec().num_rings * env.spec().sectors; ++f) {
    nearest = std::min(nearest, seen[kObsLidar + f] / range_scale);
  }
  EXPECT_NEAR(nearest, 2.5f - 0.5f * static_cast<float>(env.scenario().vessel.hull.length), 0.1f);
  const int t = env.spec().target_offset;
  EXPECT_EQ(seen[t], 1.0f);  // the boat in its target channel, dead ahead
  EXPECT_NEAR(seen[t + 1] / env.spec().target_scale.range, 2.5, 0.01);
  EXPECT_NEAR(seen[t + 2] / env.spec().target_scale.range, 0.0, 0.01);
  // its goal 30 m ahead of it
  EXPECT_NEAR(seen[kObsGoalDistance] / env.spec().scale.goal_distance, 30.0, 1e-3);
  EXPECT_NEAR(seen[kObsGoalBearing], 0.0, 1e-5);
  // the boat's own observation lists the vessel
  const float* own = env.observations();
  EXPECT_EQ(own[t], 1.0f);
  EXPECT_NEAR(own[t + 1] / env.spec().target_scale.range, 2.5, 0.01);
}

TEST(TrafficEnv, APolicyVesselStopsAtItsGoal) {
  BatchEnv env(with_vessel(piloted(10, 25, 0, 1.0, 3.0)), north());
  env.set_traffic_pilot(0, std::make_shared<HomingPilot>());
  step_n(env, 60, 0);
  const int o = slot(env, 0, 0);
  const float x = env.obstacle_x()[o];
  EXPECT_NEAR(x, 13.0, 1.2);  // within the goal radius of (13, 25), then anchored
  EXPECT_EQ(env.obstacle_vx()[o], 0.0f);
  step_n(env, 20, 0);
  EXPECT_EQ(env.obstacle_x()[o], x);
}

TEST(TrafficEnv, StepWithoutAPilotIsRefusedNamingTheKey) {
  BatchEnv env(with_vessel(piloted(10, 20, 0, 1.0, 30)), north());  // builds and resets
  try {
    step_n(env, 1, 0);
    FAIL() << "stepped";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("test.toml:7: traffic.vessels[0].policy"),
              std::string::npos)
        << error.what();
  }
  EXPECT_THROW(env.set_traffic_pilot(1, std::make_shared<HomingPilot>()), InputError);
  EXPECT_THROW(env.set_traffic_pilot(0, nullptr), InputError);
  BatchEnv tracks(with_vessel(absolute(35, 10, 90, 0.8)), north());
  EXPECT_THROW(tracks.set_traffic_pilot(0, std::make_shared<HomingPilot>()), InputError);
}

// All three motions at once, stepped through resets: bitwise the same on 1 and 2 threads, and
// each world the same alone as in the batch.
TEST(TrafficEnv, PolicyTrafficIsBitwiseTheSameForAnyThreadCount) {
  ScenarioSpec s = load_scenario_file(test::kTrafficDir + "/random.toml");
  TrafficVesselSpec p = piloted(0, 0, 0, 1.0, 0);
  p.placement = TrafficPlacement::kEncounter;
  p.count = CountRange{1, 2};
  p.speed = Range{0.8, 1.4};
  p.relative_course = Range{2.6, 3.6};
  p.meet_time = Range{8, 14};
  p.meet_offset = Range{-1, 1};
  TrafficVesselSpec rules = p;
  rules.motion = TrafficMotion::kRuleFollowing;
  rules.count = CountRange{1, 1};
  rules.relative_course = Range{-2.0, -1.2};
  s.traffic->vessels.push_back(p);
  s.traffic->vessels.push_back(rules);
  const auto run = [&](int worlds, int threads) {
    BatchEnv env(s, config(worlds, threads));
    for (std::size_t e = 0; e < s.traffic->vessels.size(); ++e) {
      if (s.traffic->vessels[e].motion == TrafficMotion::kPolicy) {
        env.set_traffic_pilot(static_cast<int>(e), std::make_shared<HomingPilot>());
      }
    }
    std::vector<float> a(2 * static_cast<std::size_t>(worlds));
    for (int i = 0; i < 400; ++i) {
      for (int w = 0; w < worlds; ++w) {
        a[2 * w] = 0.9f, a[2 * w + 1] = std::sin(0.05f * static_cast<float>(i + 7 * w));
      }
      env.step(a.data());
    }
    return env;
  };
  const BatchEnv one = run(24, 1);
  const BatchEnv two = run(24, 2);
  EXPECT_EQ(one.state_hash(), two.state_hash());
  EXPECT_GT(one.pilot_lanes(), 0);
  int episodes = 0, moved = 0;
  for (int w = 0; w < 24; ++w) {
    episodes += static_cast<int>(one.state().world_episode[w]);
    EXPECT_EQ(one.world_hash(w), two.world_hash(w));
    for (int j = 0; j < one.pilot_lanes(); ++j) {
      moved += one.pilot_state().hull_u[w * one.pilot_lanes() + j] > 0.3f;
    }
  }
  EXPECT_GT(episodes, 24);  // resets happened
  EXPECT_GT(moved, 0);
  const BatchEnv alone = run(3, 2);
  for (int w = 0; w < 3; ++w) EXPECT_EQ(alone.world_hash(w), one.world_hash(w));
}

}  // namespace
}  // namespace usv

// Tests engine/src/env/env_spec.cpp: the contract every consumer reads is the one the env writes.
#include "usv/env_spec.hpp"

#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(EnvSpec, DescribesThePapersObservationAndAction) {
  const ScenarioSpec s = test::scenario("phase1");
  const EnvSpec e = describe(s);
  EXPECT_EQ(e.obs_dim, 94);
  EXPECT_EQ(e.num_rings, 3);
  EXPECT_EQ(e.sectors, 30);
  EXPECT_EQ(e.beams, 180);  // a 180-degree fan at 1-degree spacing
  EXPECT_EQ(e.action_dim, 2);
  EXPECT_DOUBLE_EQ(e.action_period, 0.1);
  EXPECT_FLOAT_EQ(e.scale.goal_distance, static_cast<float>(1.0 / std::hypot(15.0, 15.0)));
  EXPECT_FLOAT_EQ(e.scale.goal_bearing, static_cast<float>(1.0 / kPi));
  EXPECT_FLOAT_EQ(e.scale.range, 0.1f);
  // Sec. 2.2.1: the USV100 runs 1.5 m/s at full push
  EXPECT_NEAR(e.top_speed, 1.5, 0.05);
  EXPECT_FLOAT_EQ(e.scale.surge, static_cast<float>(1.0 / e.top_speed));
  // the +1 degree ring never meets the water; -7 and -15 degrees do, at h / tan(elevation)
  ASSERT_EQ(e.ring_reach.size(), 3u);
  EXPECT_FLOAT_EQ(e.ring_reach[0], 10.0f);
  EXPECT_NEAR(e.ring_reach[1], 0.35 / std::tan(7 * kPi / 180), 1e-5);
  EXPECT_NEAR(e.ring_reach[2], 0.35 / std::tan(15 * kPi / 180), 1e-5);
  // the named blocks tile the observation
  int next = 0;
  for (const ObservationField& f : e.observation) {
    EXPECT_EQ(f.offset, next) << f.name;
    next += f.count;
  }
  EXPECT_EQ(next, e.obs_dim);
  EXPECT_NE(e.observation_layout.find("lidar[3x30]"), std::string::npos);
}

TEST(EnvSpec, UnnormalizedObservationsHaveUnitScales) {
  ScenarioSpec s = test::scenario("phase1");
  s.observation.normalize = false;
  const EnvSpec e = describe(s);
  EXPECT_EQ(e.scale.goal_distance, 1.0f);
  EXPECT_EQ(e.scale.surge, 1.0f);
  EXPECT_EQ(e.scale.range, 1.0f);
}

TEST(EnvSpec, AFixedGoalDistanceScaleReadsAlikeInEveryArena) {
  ScenarioSpec small = test::scenario("phase1"), large = test::scenario("phase2");
  ASSERT_NE(small.arena_width, large.arena_width);
  small.observation.goal_distance_scale = large.observation.goal_distance_scale = 20.0;
  EXPECT_FLOAT_EQ(describe(small).scale.goal_distance, 0.05f);
  EXPECT_FLOAT_EQ(describe(large).scale.goal_distance, 0.05f);
  large.observation.goal_distance_scale = 0;  // the default: the arena's diagonal
  EXPECT_FLOAT_EQ(describe(large).scale.goal_distance,
                  static_cast<float>(1 / std::hypot(large.arena_width, large.arena_height)));
}

TEST(EnvSpec, IsWhatTheEnvWrites) {
  const ScenarioSpec s = test::scenario("phase2");
  EnvConfig c;
  c.num_worlds = 4;
  BatchEnv env(s, c);
  const EnvSpec& e = env.spec();
  EXPECT_EQ(env.obs_dim(), e.obs_dim);
  EXPECT_EQ(env.ring_reach(), e.ring_reach);
  std::vector<float> a(8, 0.0f);
  for (int w = 0; w < 4; ++w) a[2 * w] = 1.0f;
  for (int t = 0; t < 20; ++t) env.step(a.data());
  for (int w = 0; w < 4; ++w) {
    const float* o = env.observations() + w * e.obs_dim;
    const double dx = env.goal_x()[w] - env.state().hull_x[w];
    const double dy = env.goal_y()[w] - env.state().hull_y[w];
    EXPECT_NEAR(o[kObsGoalDistance], std::hypot(dx, dy) * e.scale.goal_distance, 1e-5);
    EXPECT_NEAR(o[kObsSurge], env.state().hull_u[w] * e.scale.surge, 1e-6);
    EXPECT_NEAR(o[kObsYawRate], env.state().hull_r[w] * e.scale.yaw_rate, 1e-6);
  }
}

TEST(EnvSpec, ActionMappingRoundTripsAndMatchesScaleAndOffset) {
  for (const float a0 : {-1.0f, -0.37f, 0.0f, 0.5f, 1.0f}) {
    const float policy[2] = {a0, -0.25f};
    float env_action[2], back[2];
    policy_to_env_action(policy, env_action);
    EXPECT_EQ(env_action[0], kPolicyActionScale[0] * a0 + kPolicyActionOffset[0]);
    EXPECT_EQ(env_action[1], -0.25f);
    EXPECT_GE(env_action[0], kActionLow[0]);
    EXPECT_LE(env_action[0], kActionHigh[0]);
    env_to_policy_action(env_action, back);
    EXPECT_EQ(back[0], a0);
    EXPECT_EQ(back[1], -0.25f);
  }
}

}  // namespace
}  // namespace usv

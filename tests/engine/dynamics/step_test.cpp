// Tests engine/src/dynamics/step.cpp: speed, coasting, symmetry, actions, actuators, current.
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv {
namespace {

TEST(Step, FullPushReachesASteadyTopSpeedOfOnePointTwoToOnePointSix) {
  const Model m = test::usv100_model();
  State s = test::started_state(m, 1, 1);
  const auto full = test::uniform_actions(1, 1, 0);
  for (int i = 0; i < 550; ++i) step_dynamics(m, s, full.data(), 1);
  const Real before = s.hull_u[0];
  for (int i = 0; i < 50; ++i) step_dynamics(m, s, full.data(), 1);
  EXPECT_GE(s.hull_u[0], 1.2f);
  EXPECT_LE(s.hull_u[0], 1.6f);
  EXPECT_NEAR(s.hull_u[0], before, 1e-3 * before);  // steady
  EXPECT_NEAR(s.hull_y[0], 0.0f, 1e-6f);            // straight
  EXPECT_NEAR(s.hull_u[0], m.top_speed, 2e-3);
}

TEST(Step, CoastingInCalmWaterSlowsMonotonically) {
  const Model m = test::usv100_model();
  WorldStart start;
  start.u = 1.2f;
  start.push = static_cast<Real>(push_for_speed(m, 1.2));
  State s = test::started_state(m, 1, 1, start);
  const auto coast = test::uniform_actions(1, 0, 0);
  Real previous = s.hull_u[0];
  for (int i = 0; i < 600; ++i) {
    step_dynamics(m, s, coast.data(), 1);
    ASSERT_LT(s.hull_u[0], previous) << "step " << i;
    ASSERT_GT(s.hull_u[0], 0.0f) << "step " << i;
    previous = s.hull_u[0];
  }
  EXPECT_LT(s.hull_u[0], 0.05f);
}

TEST(Step, OppositeTurnsAreMirrorImages) {
  const Model m = test::usv100_model();
  WorldStart start;
  start.u = 1.0f;
  start.push = 0.6f;
  State s = test::started_state(m, 2, 1, start);
  std::vector<Real> actions = {0.6f, 0.5f, 0.6f, -0.5f};
  for (int i = 0; i < 150; ++i) step_dynamics(m, s, actions.data(), 1);
  EXPECT_GT(s.hull_r[0], 0.1f);  // turn > 0 yaws to port (CCW)
  EXPECT_NEAR(s.hull_x[0], s.hull_x[1], 1e-4f);
  EXPECT_NEAR(s.hull_y[0], -s.hull_y[1], 1e-4f);
  EXPECT_NEAR(s.hull_psi[0], -s.hull_psi[1], 1e-5f);
  EXPECT_NEAR(s.hull_u[0], s.hull_u[1], 1e-5f);
  EXPECT_NEAR(s.hull_v[0], -s.hull_v[1], 1e-5f);
  EXPECT_NEAR(s.hull_r[0], -s.hull_r[1], 1e-5f);
}

TEST(Step, ActionsAreClipped) {
  const Model m = test::usv100_model();
  State s = test::started_state(m, 1, 1);
  EXPECT_TRUE(apply_action(s, 0, 3.0f, -7.0f));
  EXPECT_EQ(s.command_push[0], 1.0f);
  EXPECT_EQ(s.command_turn[0], -1.0f);
  EXPECT_TRUE(apply_action(s, 0, -0.5f, 0.25f));
  EXPECT_EQ(s.command_push[0], 0.0f);
  EXPECT_EQ(s.command_turn[0], 0.25f);
}

TEST(Step, NaNActionIsContainedToItsWorld) {
  const Model m = test::usv100_model(2);
  const int worlds = 20;
  State clean = test::started_state(m, worlds, 4);
  State dirty = test::started_state(m, worlds, 4);
  auto good = test::uniform_actions(worlds, 0.7f, 0.2f);
  auto bad = good;
  for (int i = 0; i < 30; ++i) {
    bad[2 * 7] = i % 2 == 0 ? NAN : 0.7f;
    bad[2 * 7 + 1] = i % 3 == 0 ? INFINITY : 0.2f;
    step_dynamics(m, clean, good.data(), 2);
    step_dynamics(m, dirty, bad.data(), 2);
  }
  // refused actions keep the last valid command, here the same (0.7, 0.2)
  EXPECT_EQ(dirty.world_invalid_actions[7], 20u);
  EXPECT_EQ(clean.world_invalid_actions[7], 0u);
  for (int w = 0; w < worlds; ++w) {
    if (w == 7) continue;
    EXPECT_EQ(hash_world(dirty, w), hash_world(clean, w)) << "world " << w;
    EXPECT_EQ(dirty.world_invalid_actions[w], 0u);
  }
  EXPECT_TRUE(std::isfinite(dirty.hull_x[7]));
  EXPECT_EQ(dirty.command_push[7], 0.7f);
}

TEST(Step, JetsFollowTheCommandThroughTheFirstOrderLag) {
  const Model m = test::usv100_model();
  State s = test::started_state(m, 1, 1);
  const auto full = test::uniform_actions(1, 1, 0);
  step_dynamics(m, s, full.data(), 1);
  // five 20 ms steps of the 23 ms lag: T = T_max (1 - e^(-0.1 / 0.023))
  const double expected = m.jet_max_thrust * (1 - std::pow(1 - m.actuator_blend, 5));
  EXPECT_NEAR(s.jet_thrust_port[0], expected, 1e-5 * expected);
  EXPECT_NEAR(s.jet_thrust_port[0], m.jet_max_thrust * (1 - std::exp(-0.1 / 0.023)), 1e-4);
}

TEST(Step, CurrentCarriesAnIdleBoat) {
  const VesselSpec v = test::usv100();
  WaterSpec water;
  water.current_speed = 0.3;
  water.current_direction = kPi / 2;  // toward +y
  const Model m = compile_model(v, water);
  State s = test::started_state(m, 1, 1);
  const auto idle = test::uniform_actions(1, 0, 0);
  for (int i = 0; i < 1200; ++i) step_dynamics(m, s, idle.data(), 1);
  // over ground the boat moves with the water, whatever heading it has swung to
  const double c = std::cos(s.hull_psi[0]), sn = std::sin(s.hull_psi[0]);
  EXPECT_NEAR(s.hull_u[0] * c - s.hull_v[0] * sn, 0.0, 0.005);
  EXPECT_NEAR(s.hull_u[0] * sn + s.hull_v[0] * c, 0.3, 0.005);
}

TEST(Step, WindPushesAnIdleBoatDownwind) {
  const VesselSpec v = test::usv100();
  WaterSpec water;
  water.wind_speed = 8.0;
  water.wind_direction = 0.0;  // toward +x
  const Model m = compile_model(v, water);
  State s = test::started_state(m, 1, 1);
  const auto idle = test::uniform_actions(1, 0, 0);
  for (int i = 0; i < 300; ++i) step_dynamics(m, s, idle.data(), 1);
  EXPECT_GT(s.hull_x[0], 0.5f);
  EXPECT_GT(s.hull_u[0], 0.0f);
}

}  // namespace
}  // namespace usv

// Tests engine/src/tasks/reward.hpp: every term of Eqs. 13-18 by a constructed case, exactly.
#include "tasks/reward.hpp"

#include <gtest/gtest.h>

namespace usv::detail {
namespace {

StepFacts cruising() {
  // far from the goal and from obstacles, heading at it, closing in by 0.1 m
  return StepFacts{10.0, 10.1, 0.2, 9.0, false};
}

TEST(Reward, CruisingEarnsHeadingDistanceAndTime) {
  const RewardSpec r;
  const StepReward s = compute_reward(r, CollisionRule::kHullOrLidar, cruising());
  EXPECT_FLOAT_EQ(s.terms[kHeadingTerm], 0.5f);                 // Eq. 16, |theta| < 1
  EXPECT_FLOAT_EQ(s.terms[kDistanceTerm], float(-0.5 * -0.1));  // Eq. 17, Cr * delta
  EXPECT_FLOAT_EQ(s.terms[kTimeTerm], -0.1f);                   // Eq. 18
  EXPECT_FLOAT_EQ(s.terms[kAvoidanceTerm], 0.0f);               // Eq. 15, min > eta_u
  EXPECT_FLOAT_EQ(s.terms[kGoalTerm], 0.0f);
  EXPECT_FLOAT_EQ(s.terms[kCollisionTerm], 0.0f);
  EXPECT_FLOAT_EQ(s.total, 0.5f + 0.05f - 0.1f);
  EXPECT_FALSE(s.success || s.collision);
}

TEST(Reward, HeadingAwayIsPenalised) {
  StepFacts f = cruising();
  f.goal_bearing = -1.2;
  EXPECT_FLOAT_EQ(compute_reward(RewardSpec{}, CollisionRule::kHull, f).terms[kHeadingTerm], -0.5f);
}

TEST(Reward, AvoidanceFollowsEquationFifteen) {
  const RewardSpec r;  // eta_d = 1, eta_u = 2
  StepFacts f = cruising();
  f.min_range = 1.6;
  EXPECT_FLOAT_EQ(compute_reward(r, CollisionRule::kHull, f).terms[kAvoidanceTerm],
                  float(-1 / 1.6));
  f.min_range = 0.7;
  EXPECT_FLOAT_EQ(compute_reward(r, CollisionRule::kHull, f).terms[kAvoidanceTerm], -1.0f);
  f.min_range = 2.5;
  EXPECT_FLOAT_EQ(compute_reward(r, CollisionRule::kHull, f).terms[kAvoidanceTerm], 0.0f);
}

TEST(Reward, GoalEndsTheEpisodeWithOneHundred) {
  StepFacts f = cruising();
  f.goal_distance = 0.9;  // < lambda = 1
  const StepReward s = compute_reward(RewardSpec{}, CollisionRule::kHullOrLidar, f);
  EXPECT_TRUE(s.success);
  EXPECT_FLOAT_EQ(s.terms[kGoalTerm], 100.0f);
}

TEST(Reward, LidarRuleAndHullContactBothCollide) {
  StepFacts f = cruising();
  f.min_range = 0.45;  // < eta_c = 0.5
  EXPECT_TRUE(compute_reward(RewardSpec{}, CollisionRule::kHullOrLidar, f).collision);
  EXPECT_FALSE(compute_reward(RewardSpec{}, CollisionRule::kHull, f).collision);
  f = cruising();
  f.hull_contact = true;  // a hull contact always counts, whatever the lidar sees
  const StepReward s = compute_reward(RewardSpec{}, CollisionRule::kHull, f);
  EXPECT_TRUE(s.collision);
  EXPECT_FLOAT_EQ(s.terms[kCollisionTerm], -100.0f);
  // collision wins over a goal reached in the same step
  f.goal_distance = 0.5;
  const StepReward both = compute_reward(RewardSpec{}, CollisionRule::kHull, f);
  EXPECT_TRUE(both.collision);
  EXPECT_FALSE(both.success);
  EXPECT_FLOAT_EQ(both.terms[kGoalTerm], 0.0f);
}

TEST(Reward, CoefficientsComeFromTheSpec) {
  RewardSpec r;
  r.time_reward = -0.25;
  r.distance_coefficient = -2.0;
  r.heading_reward = 0.3;
  const StepReward s = compute_reward(r, CollisionRule::kHull, cruising());
  EXPECT_FLOAT_EQ(s.terms[kTimeTerm], -0.25f);
  EXPECT_FLOAT_EQ(s.terms[kDistanceTerm], float(-2.0 * -0.1));
  EXPECT_FLOAT_EQ(s.terms[kHeadingTerm], 0.3f);
}

TEST(Reward, ColregsTermIsOffByDefaultAndWeighsViolationsAndCloseness) {
  StepFacts f = cruising();
  f.colregs_violations = 2;
  f.colregs_closeness = 0.4;
  const StepReward off = compute_reward(RewardSpec{}, CollisionRule::kHull, f);
  EXPECT_EQ(off.terms[kColregsTerm], 0.0f);
  EXPECT_FLOAT_EQ(off.total, 0.5f + 0.05f - 0.1f);
  RewardSpec r;
  r.colregs_violation_reward = -10;
  r.colregs_closeness_reward = -0.5;
  const StepReward on = compute_reward(r, CollisionRule::kHull, f);
  EXPECT_FLOAT_EQ(on.terms[kColregsTerm], float(-10 * 2 - 0.5 * 0.4));
  EXPECT_FLOAT_EQ(on.total, 0.5f + 0.05f - 0.1f + float(-20.2));
}

}  // namespace
}  // namespace usv::detail

#pragma once
// The reward of Eqs. 13-18 (Sec. 3.6) for one step of one world.

#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <cmath>

namespace usv::detail {

struct StepFacts {
  double goal_distance;          // [m] d_t
  double previous_distance;      // [m] d_(t-1)
  double goal_bearing;           // [rad] theta_t, goal direction relative to the heading
  double min_range;              // [m] noise-free min(laser_data_t)
  bool hull_contact;             // FCL contact of the hull with an obstacle
  double colregs_closeness = 0;  // [-] sum over approaching vessels (env_traffic.cpp)
  int colregs_violations = 0;    // violation flags committed this step
};

struct StepReward {
  float terms[kNumRewardTerms];
  float total;
  bool success;
  bool collision;
};

/// Collision (Eq. 14, and hull contact) takes precedence over the goal when both happen.
inline StepReward compute_reward(const RewardSpec& r, CollisionRule rule, const StepFacts& f) {
  StepReward out{};
  out.collision =
      f.hull_contact || (rule == CollisionRule::kHullOrLidar && f.min_range < r.collision_range);
  out.success = !out.collision && f.goal_distance < r.goal_radius;
  out.terms[kGoalTerm] = out.success ? static_cast<float>(r.goal_reward) : 0.0f;
  out.terms[kCollisionTerm] = out.collision ? static_cast<float>(r.collision_reward) : 0.0f;
  // Eq. 15: -1 inside eta_d, -1/min between eta_d and eta_u, 0 beyond
  double avoidance = 0.0;
  if (f.min_range < r.avoid_inner) {
    avoidance = -1.0;
  } else if (f.min_range < r.avoid_outer) {
    avoidance = -1.0 / f.min_range;
  }
  out.terms[kAvoidanceTerm] = static_cast<float>(avoidance);
  out.terms[kHeadingTerm] = static_cast<float>(
      std::fabs(f.goal_bearing) < r.heading_window ? r.heading_reward : -r.heading_reward);
  out.terms[kDistanceTerm] =
      static_cast<float>(r.distance_coefficient * (f.goal_distance - f.previous_distance));
  out.terms[kTimeTerm] = static_cast<float>(r.time_reward);
  out.terms[kColregsTerm] = static_cast<float>(r.colregs_violation_reward * f.colregs_violations +
                                               r.colregs_closeness_reward * f.colregs_closeness);
  out.total = 0;
  for (const float term : out.terms) out.total += term;
  return out;
}

}  // namespace usv::detail

#pragma once
/// @file mission_guide.hpp
/// One mission's guidance (Sec. 4.3, Fig. 19(b)): its current global path, the pure-pursuit
/// tracker that picks the local target on it, and the replanning rule. Each action it takes the
/// boat's pose and answers with the local target and whether it is the mission's goal.

#include "usvrl/nav/navigation_settings.hpp"
#include "usvrl/nav/replanning.hpp"

#include <vector>

namespace usv::rl::nav {

class MissionGuide {
 public:
  /// Follows `plan` (found) toward (goal_x, goal_y) [m]; `action_period` [s].
  MissionGuide(const Plan& plan, double goal_x, double goal_y, const NavigationSettings& settings,
               double action_period);

  struct Guidance {
    polygon::Point target;                         // [m] the local target
    bool terminal = false;                         // the target is the mission's goal
    ReplanReason replanned = ReplanReason::kNone;  // a new plan was made this action
    double planning_seconds = 0;                   // [s] wall-clock of that plan
  };
  /// Advances one action with the boat at (x, y) [m] moving at surge u [m/s]: tracks, replans
  /// when the rule asks and the last plan is at least replan_interval old (on a failed plan the
  /// old path is kept), and returns the target.
  Guidance update(GlobalPlanner& planner, const OccupancyGrid& grid, double x, double y, double u);

  const PathTracker& tracker() const { return tracker_; }
  int replans() const { return replans_; }
  int failed_replans() const { return failed_replans_; }

 private:
  NavigationSettings settings_;
  double goal_x_, goal_y_;
  int replan_interval_steps_;
  PathTracker tracker_;
  int steps_since_plan_ = 0;
  int replans_ = 0, failed_replans_ = 0;
};

}  // namespace usv::rl::nav

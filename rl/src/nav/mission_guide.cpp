// One mission's guidance (usvrl/nav/mission_guide.hpp).
#include "usvrl/nav/mission_guide.hpp"

#include <chrono>
#include <cmath>

namespace usv::rl::nav {

MissionGuide::MissionGuide(const Plan& plan, double goal_x, double goal_y,
                           const NavigationSettings& settings, double action_period)
    : settings_(settings),
      goal_x_(goal_x),
      goal_y_(goal_y),
      replan_interval_steps_(
          static_cast<int>(std::ceil(settings.replan_interval / action_period - 1e-9))),
      tracker_(plan.waypoints, settings.pursuit) {}

MissionGuide::Guidance MissionGuide::update(GlobalPlanner& planner, const OccupancyGrid& grid,
                                            double x, double y, double u) {
  Guidance g;
  const TrackPoint* point = &tracker_.update(x, y, u);
  ++steps_since_plan_;
  const ReplanReason reason = replan_reason(*point, grid, settings_.replan_distance);
  if (reason != ReplanReason::kNone && steps_since_plan_ >= replan_interval_steps_) {
    const auto t0 = std::chrono::steady_clock::now();
    const Plan plan = plan_from_boat(planner, grid, x, y, goal_x_, goal_y_);
    g.planning_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    steps_since_plan_ = 0;
    if (plan.found()) {
      tracker_ = PathTracker(plan.waypoints, settings_.pursuit);
      point = &tracker_.update(x, y, u);
      g.replanned = reason;
      ++replans_;
    } else {
      ++failed_replans_;
    }
  }
  g.target = point->target;
  g.terminal = point->at_end;
  return g;
}

}  // namespace usv::rl::nav

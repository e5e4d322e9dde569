// usv navigate's counts and means (usvrl/nav/navigation_summary.hpp).
#include "usvrl/nav/navigation_summary.hpp"

namespace usv::rl::nav {

NavigationSummary summarize(const std::vector<MissionRecord>& missions) {
  NavigationSummary s;
  s.missions = static_cast<int>(missions.size());
  std::vector<double> times;
  double driven = 0, planned = 0, ratios = 0;
  long long steps = 0, policy_steps = 0;
  for (const MissionRecord& r : missions) {
    steps += r.steps;
    policy_steps += r.policy_steps;
    s.replans += r.replans;
    s.failed_replans += r.failed_replans;
    s.planning_seconds += r.planning_seconds;
    switch (r.outcome) {
      case Outcome::kSuccess:
        ++s.success;
        driven += r.driven_path;
        planned += r.planned_path;
        ratios += r.planned_path > 0 ? r.driven_path / r.planned_path : 1.0;
        times.push_back(r.time);
        break;
      case Outcome::kCollision: {
        ++s.collision;
        const int kind = r.collision_chart_kind;
        const bool known = kind >= 0 && kind < kChartKinds;
        if (r.collision_charted == 1) {
          ++s.collision_charted;
          if (known) ++s.charted_by_kind[kind];
        } else if (r.collision_charted == 0) {
          ++s.collision_uncharted;
          if (known) ++s.uncharted_by_kind[kind];
        }
        break;
      }
      case Outcome::kDiverged:
        ++s.diverged;
        break;
      default:
        ++s.lost;
        break;
    }
    if (r.uncharted_on_path > 0) {
      ++s.obstructed;
      s.obstructed_arrived += r.outcome == Outcome::kSuccess;
      s.obstructed_uncharted_collisions +=
          r.outcome == Outcome::kCollision && r.collision_charted == 0;
    }
    if (r.outcome != Outcome::kCollision && r.closest_uncharted.gap < kCloseEncounter) {
      ++s.close_encounters;
    }
  }
  s.success_ci = wilson_interval(s.success, s.missions);
  s.collision_ci = wilson_interval(s.collision, s.missions);
  s.lost_ci = wilson_interval(s.lost, s.missions);
  if (s.success > 0) {
    s.mean_driven_path = driven / s.success;
    s.mean_planned_path = planned / s.success;
    s.path_ratio = planned > 0 ? driven / planned : 0;
    s.mean_path_ratio = ratios / s.success;
  }
  s.time = mean_interval(times);
  s.policy_share = steps > 0 ? static_cast<double>(policy_steps) / steps : 0;
  s.mean_planning_seconds = s.missions > 0 ? s.planning_seconds / s.missions : 0;
  return s;
}

}  // namespace usv::rl::nav

// usv navigate's table and JSON (navigate_report.hpp).
#include "navigate_report.hpp"

#include "cli_support.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace usv::cli {
namespace {

using nlohmann::ordered_json;

ordered_json number_json(double x) {
  return std::isfinite(x) ? ordered_json(x) : ordered_json(nullptr);
}

ordered_json interval_json(const rl::Interval& i) {
  return ordered_json::array({number_json(i.low), number_json(i.high)});
}

ordered_json kinds_json(const int (&counts)[kChartKinds]) {
  ordered_json out = ordered_json::object();
  for (int k = 0; k < kChartKinds; ++k) {
    if (counts[k] > 0) out[chart_kind_name(static_cast<ChartKind>(k))] = counts[k];
  }
  return out;
}

std::string kinds_text(const int (&counts)[kChartKinds]) {
  std::string text;
  for (int k = 0; k < kChartKinds; ++k) {
    if (counts[k] == 0) continue;
    text += (text.empty() ? "" : ", ") + std::to_string(counts[k]) + " " +
            chart_kind_name(static_cast<ChartKind>(k));
  }
  return text.empty() ? "" : " (" + text + ")";
}

}  // namespace

ordered_json navigation_json(const rl::nav::NavigationSummary& s,
                             const rl::nav::NavigationRun& run) {
  // means over the successful missions: null without one
  const auto over_successes = [&s](double x) {
    return s.success > 0 ? number_json(x) : ordered_json(nullptr);
  };
  char hash[24];
  std::snprintf(hash, sizeof hash, "%016" PRIx64, run.hash);
  return ordered_json{{"success", s.success},
                      {"collision", s.collision},
                      {"lost", s.lost},
                      {"diverged", s.diverged},
                      {"collision_charted", s.collision_charted},
                      {"collision_uncharted", s.collision_uncharted},
                      {"collision_by_kind",
                       {{"charted", kinds_json(s.charted_by_kind)},
                        {"uncharted", kinds_json(s.uncharted_by_kind)}}},
                      {"success_ci", interval_json(s.success_ci)},
                      {"collision_ci", interval_json(s.collision_ci)},
                      {"lost_ci", interval_json(s.lost_ci)},
                      {"mean_driven_path_m", over_successes(s.mean_driven_path)},
                      {"mean_planned_path_m", over_successes(s.mean_planned_path)},
                      {"path_ratio", over_successes(s.path_ratio)},
                      {"mean_path_ratio", over_successes(s.mean_path_ratio)},
                      {"mean_time_s", number_json(s.time.mean)},
                      {"mean_time_s_ci", interval_json(s.time.ci)},
                      {"policy_share", s.policy_share},
                      {"replans", s.replans},
                      {"failed_replans", s.failed_replans},
                      {"planning_s", s.planning_seconds},
                      {"mean_planning_s", s.mean_planning_seconds},
                      {"obstructed", s.obstructed},
                      {"obstructed_arrived", s.obstructed_arrived},
                      {"obstructed_uncharted_collisions", s.obstructed_uncharted_collisions},
                      {"close_encounters", s.close_encounters},
                      {"steps", run.steps},
                      {"hash", hash}};
}

void print_navigation_table(const rl::nav::NavigationSummary& s, const rl::nav::NavigationRun& run,
                            double seconds) {
  print_outcome_header("missions");
  print_outcome_row("success", s.success, s.missions, s.success_ci);
  print_outcome_row("collision", s.collision, s.missions, s.collision_ci);
  print_outcome_row("lost", s.lost, s.missions, s.lost_ci);
  if (s.diverged > 0) std::printf("%-10s %9d\n", "diverged", s.diverged);
  std::printf("collisions: %d with charted obstacles%s, %d with uncharted ones%s\n",
              s.collision_charted, kinds_text(s.charted_by_kind).c_str(), s.collision_uncharted,
              kinds_text(s.uncharted_by_kind).c_str());
  if (s.success > 0) {
    std::printf(
        "path (successful missions): driven %.1f m, planned %.1f m on average: %.3f x "
        "(mean of the ratios %.3f)\n",
        s.mean_driven_path, s.mean_planned_path, s.path_ratio, s.mean_path_ratio);
    std::printf("mission time %.1f s, 95 %% CI [%.1f, %.1f] s\n", s.time.mean, s.time.ci.low,
                s.time.ci.high);
  }
  std::printf("policy at the helm: %.1f %% of the actions\n", 100 * s.policy_share);
  std::printf(
      "planning: %d first plans and %d replans (%d failed), %.3f s in all, %.4f s per "
      "mission\n",
      s.missions, s.replans, s.failed_replans, s.planning_seconds, s.mean_planning_seconds);
  std::printf(
      "an uncharted obstacle on the planned path: %d missions, %d of them arrived, %d hit "
      "an uncharted obstacle\n",
      s.obstructed, s.obstructed_arrived, s.obstructed_uncharted_collisions);
  std::printf("uncharted obstacles passed within %.0f m without a collision: %d missions\n",
              rl::nav::kCloseEncounter, s.close_encounters);
  std::printf("%lld lockstep actions in %.1f s, result hash %016" PRIx64 "\n",
              static_cast<long long>(run.steps), seconds, run.hash);
}

int uncharted_collisions_avoided(const rl::nav::NavigationRun& pursuit,
                                 const rl::nav::NavigationRun& policy) {
  int count = 0;
  for (std::size_t m = 0; m < pursuit.missions.size() && m < policy.missions.size(); ++m) {
    const rl::nav::MissionRecord& a = pursuit.missions[m];
    count += a.outcome == Outcome::kCollision && a.collision_charted == 0 &&
             policy.missions[m].outcome == Outcome::kSuccess;
  }
  return count;
}

}  // namespace usv::cli

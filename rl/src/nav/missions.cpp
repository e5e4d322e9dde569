// The missions of usv navigate (usvrl/nav/missions.hpp).
#include "usvrl/nav/missions.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <cmath>
#include <string>

namespace usv::rl::nav {
namespace {

bool clear_of(const std::vector<ChartObstacle>& obstacles, double x, double y, double clearance) {
  for (const ChartObstacle& o : obstacles) {
    if (chart_footprint_gap(o, x, y) < clearance) return false;
  }
  return true;
}

int cell_index(const OccupancyGrid& grid, double x, double y) {
  const int i = static_cast<int>(std::floor(x / grid.cell()));
  const int j = static_cast<int>(std::floor(y / grid.cell()));
  return j * grid.nx() + i;
}

// The heading of the path's first segment (the start's own when the path is one point).
double first_segment_heading(const Plan& plan, double fallback) {
  if (plan.waypoints.size() < 2) return fallback;
  const polygon::Point a = plan.waypoints[0], b = plan.waypoints[1];
  return std::atan2(b.y - a.y, b.x - a.x);
}

}  // namespace

std::vector<ChartObstacle> world_uncharted(const ChartSpec& chart, std::uint64_t seed,
                                           std::uint32_t world_key) {
  std::vector<ChartObstacle> uncharted = draw_uncharted(chart, seed, world_key);
  for (const ChartObstacle& o : chart.obstacles) {
    if (!o.charted) uncharted.push_back(o);
  }
  return uncharted;
}

PlannedMission draw_mission(const ChartSpec& chart, const OccupancyGrid& grid,
                            GlobalPlanner& planner, std::uint64_t seed, std::uint32_t index,
                            const MissionSettings& settings) {
  const std::vector<ChartObstacle> uncharted = world_uncharted(chart, seed, index);
  const double w = chart.width, h = chart.height;
  for (int attempt = 0; attempt < settings.attempts; ++attempt) {
    Rng rng(seed, index, 0, static_cast<std::uint32_t>(attempt), RngStream::kGoal);
    // one draw per statement: the order of a call's arguments is the compiler's
    const double sx = rng.uniform(0.0, w);
    const double sy = rng.uniform(0.0, h);
    const double gx = rng.uniform(0.0, w);
    const double gy = rng.uniform(0.0, h);
    if (std::hypot(gx - sx, gy - sy) < settings.min_distance) continue;
    if (grid.blocked_at(sx, sy) || grid.blocked_at(gx, gy)) continue;
    if (grid.area(cell_index(grid, sx, sy)) != grid.area(cell_index(grid, gx, gy))) continue;
    if (!clear_of(uncharted, sx, sy, settings.uncharted_clearance) ||
        !clear_of(uncharted, gx, gy, settings.uncharted_clearance)) {
      continue;
    }
    PlannedMission m;
    m.plan = planner.plan(sx, sy, gx, gy);
    if (!m.plan.found()) continue;  // not expected: same area, both free
    m.mission = ChartMission{sx, sy, first_segment_heading(m.plan, 0.0), gx, gy};
    m.attempts = attempt + 1;
    return m;
  }
  throw InputError(chart.source + ": no mission " + std::to_string(index) + " after " +
                   std::to_string(settings.attempts) + " draws: no two free points " +
                   std::to_string(static_cast<int>(settings.min_distance)) +
                   " m apart in one water area, clear of the uncharted obstacles");
}

PlannedMission chart_mission(const ChartSpec& chart, GlobalPlanner& planner, std::uint64_t seed,
                             std::uint32_t index, const MissionSettings& settings) {
  if (chart.missions.empty()) {
    throw InputError(chart.source +
                     ": [[mission]]: the chart has no missions (leave out "
                     "--missions-from-map to draw random ones)");
  }
  const std::size_t k = index % chart.missions.size();
  const std::string where = chart.source + ": [[mission]] " + std::to_string(k + 1) + ": ";
  PlannedMission m;
  m.mission = chart.missions[k];
  m.plan = planner.plan(m.mission.start_x, m.mission.start_y, m.mission.goal_x, m.mission.goal_y);
  if (!m.plan.found()) throw InputError(where + m.plan.message);
  const std::vector<ChartObstacle> uncharted = world_uncharted(chart, seed, index);
  const ChartMission& c = m.mission;
  if (!clear_of(uncharted, c.start_x, c.start_y, settings.uncharted_clearance) ||
      !clear_of(uncharted, c.goal_x, c.goal_y, settings.uncharted_clearance)) {
    throw InputError(where + "its start or goal lies within " +
                     std::to_string(settings.uncharted_clearance) +
                     " m of an uncharted obstacle of mission " + std::to_string(index));
  }
  return m;
}

}  // namespace usv::rl::nav

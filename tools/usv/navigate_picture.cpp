// usv navigate's Fig. 19-like picture (navigate_picture.hpp).
#include "navigate_picture.hpp"

#include "chart_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace usv::cli {
namespace {

constexpr int kInsets = 5;
constexpr double kInsetSide = 50;  // [m]
const plot::Color kPlanned{0.1, 0.3, 0.9};
const plot::Color kTrack{0.1, 0.1, 0.1};
const plot::Color kTarget{0.6, 0.1, 0.7};

// The parts of `points` inside `window` (all of it without one), as polylines.
void add_polyline(plot::Scene& scene, const std::vector<polygon::Point>& points,
                  const std::string& label, plot::Color color, double width, bool dashed,
                  const ChartWindow* window) {
  plot::Polyline line{label, {}, {}, color, width, dashed};
  for (std::size_t k = 0; k < points.size(); ++k) {
    const bool inside = window == nullptr || window->touches(points[k].x, points[k].y, 2);
    if (!inside) {
      if (line.x.size() > 1) scene.paths.push_back(line);
      line.x.clear();
      line.y.clear();
      continue;
    }
    line.x.push_back(points[k].x);
    line.y.push_back(points[k].y);
  }
  if (line.x.size() > 1) scene.paths.push_back(std::move(line));
}

void add_mission(plot::Scene& scene, const rl::nav::MissionRecord& r, bool targets,
                 const ChartWindow* window) {
  add_polyline(scene, r.planned, "planned path", kPlanned, 1.2, true, window);
  add_polyline(scene, r.track, "driven track", kTrack, 1.0, false, window);
  if (targets) {
    for (const polygon::Point& t : r.targets) {
      if (window != nullptr && !window->touches(t.x, t.y, 0)) continue;
      scene.markers.push_back(
          plot::Marker{"local target", t.x, t.y, plot::MarkerShape::kDiamond, kTarget, 4});
    }
  }
  const ChartMission& m = r.mission;
  scene.markers.push_back(
      plot::Marker{"start", m.start_x, m.start_y, plot::MarkerShape::kCircle, kPlanned, 7});
  scene.markers.push_back(
      plot::Marker{"goal", m.goal_x, m.goal_y, plot::MarkerShape::kStar, kPlanned, 10});
}

const char* outcome_word(Outcome o) {
  return o == Outcome::kSuccess ? "arrived" : o == Outcome::kCollision ? "collision" : "lost";
}

}  // namespace

void save_navigation_picture(const ChartSpec& chart, const rl::nav::NavigationRun& run,
                             int missions_drawn, const std::string& path) {
  plot::Figure figure;
  const int n = static_cast<int>(run.missions.size());
  {
    plot::Scene scene;
    int arrived = 0;
    for (const auto& r : run.missions) arrived += r.outcome == Outcome::kSuccess;
    char title[200];
    std::snprintf(title, sizeof title, "%s: %d missions, %d arrived (first %d drawn)",
                  chart.name.c_str(), n, arrived, std::min(n, missions_drawn));
    scene.title = title;
    scene.x_limits = {0.0, chart.width};
    scene.y_limits = {0.0, chart.height};
    add_chart_obstacles(scene, chart.obstacles, 1.5);
    for (int m = 0; m < n; ++m) {
      if (m < missions_drawn) {
        add_mission(scene, run.missions[m], true, nullptr);
      } else {
        add_polyline(scene, run.missions[m].planned, "planned path", kPlanned, 0.4, false, nullptr);
      }
    }
    figure.panels.push_back(scene);
  }
  // the encounters: collisions, then the closest passes without one
  std::vector<int> order;
  for (int m = 0; m < n; ++m) {
    if (run.missions[m].outcome == Outcome::kCollision) order.push_back(m);
  }
  std::vector<int> passes;
  for (int m = 0; m < n; ++m) {
    const auto& r = run.missions[m];
    if (r.outcome != Outcome::kCollision && std::isfinite(r.closest_uncharted.gap)) {
      passes.push_back(m);
    }
  }
  std::stable_sort(passes.begin(), passes.end(), [&](int a, int b) {
    return run.missions[a].closest_uncharted.gap < run.missions[b].closest_uncharted.gap;
  });
  order.insert(order.end(), passes.begin(), passes.end());
  if (order.size() > kInsets) order.resize(kInsets);
  for (const int m : order) {
    const rl::nav::MissionRecord& r = run.missions[m];
    const bool hit = r.outcome == Outcome::kCollision;
    const polygon::Point at = hit ? r.track.back() : r.closest_uncharted.at;
    const ChartWindow window{at.x - kInsetSide / 2, at.y - kInsetSide / 2, at.x + kInsetSide / 2,
                             at.y + kInsetSide / 2};
    plot::Scene scene;
    char title[200];
    if (hit) {
      std::snprintf(title, sizeof title, "mission %d: collision with a%s %s", m,
                    r.collision_charted == 1 ? " charted" : "n uncharted",
                    r.collision_chart_kind >= 0
                        ? chart_kind_name(static_cast<ChartKind>(r.collision_chart_kind))
                        : "obstacle");
    } else {
      std::snprintf(title, sizeof title, "mission %d (%s): %s passed at %.1f m%s", m,
                    outcome_word(r.outcome), chart_kind_name(r.closest_uncharted.obstacle.kind),
                    r.closest_uncharted.gap,
                    r.closest_uncharted.under_policy ? ", policy at the helm" : "");
    }
    scene.title = title;
    scene.x_limits = {window.x0, window.x1};
    scene.y_limits = {window.y0, window.y1};
    add_chart_obstacles(scene, chart.obstacles, 0, &window);
    add_chart_obstacles(scene, rl::nav::world_uncharted(chart, run.seed, m), 0, &window);
    add_mission(scene, r, true, &window);
    figure.panels.push_back(scene);
  }
  figure.columns = figure.panels.size() > 1 ? 3 : 1;
  figure.panel_width = 520;
  figure.panel_height = 470;
  plot::save_figure(figure, path);
}

}  // namespace usv::cli

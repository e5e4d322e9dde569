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

// The parameter range [t0, t1] of the segment a + t (b - a), t in [0, 1], inside `w`
// (Liang-Barsky); false when it misses.
bool clip_segment(polygon::Point a, polygon::Point b, const ChartWindow& w, double& t0,
                  double& t1) {
  t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - w.x0, w.x1 - a.x, a.y - w.y0, w.y1 - a.y};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0) {
      if (q[k] < 0) return false;
      continue;
    }
    const double t = q[k] / p[k];
    if (p[k] < 0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
  }
  return t0 <= t1;
}

// The parts of `points` inside `window` (all of it without one), as polylines.
void add_polyline(plot::Scene& scene, const std::vector<polygon::Point>& points,
                  const std::string& label, plot::Color color, double width, bool dashed,
                  const ChartWindow* window) {
  plot::Polyline line{label, {}, {}, color, width, dashed};
  const auto flush = [&] {
    if (line.x.size() > 1) scene.paths.push_back(line);
    line.x.clear();
    line.y.clear();
  };
  if (window == nullptr) {
    for (const polygon::Point& p : points) {
      line.x.push_back(p.x);
      line.y.push_back(p.y);
    }
    flush();
    return;
  }
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const polygon::Point a = points[k], b = points[k + 1];
    double t0 = 0, t1 = 1;
    if (!clip_segment(a, b, *window, t0, t1)) {
      flush();
      continue;
    }
    if (line.x.empty() || t0 > 0) {
      flush();
      line.x.push_back(a.x + t0 * (b.x - a.x));
      line.y.push_back(a.y + t0 * (b.y - a.y));
    }
    line.x.push_back(a.x + t1 * (b.x - a.x));
    line.y.push_back(a.y + t1 * (b.y - a.y));
    if (t1 < 1) flush();
  }
  flush();
}

// `target_every`: one local target in that many of the recorded ones
void add_mission(plot::Scene& scene, const rl::nav::MissionRecord& r, int target_every,
                 const ChartWindow* window) {
  add_polyline(scene, r.planned, "planned path", kPlanned, 1.2, true, window);
  add_polyline(scene, r.track, "driven track", kTrack, 1.0, false, window);
  for (std::size_t k = 0; k < r.targets.size(); k += target_every) {
    const polygon::Point& t = r.targets[k];
    if (window != nullptr && !window->touches(t.x, t.y, 0)) continue;
    scene.markers.push_back(
        plot::Marker{"local target", t.x, t.y, plot::MarkerShape::kDiamond, kTarget, 4});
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

// The whole chart: every mission's plan, the first `missions_drawn` with their tracks and targets.
plot::Scene overview(const ChartSpec& chart, const rl::nav::NavigationRun& run,
                     int missions_drawn) {
  const int n = static_cast<int>(run.missions.size());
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
      add_mission(scene, run.missions[m], 4, nullptr);
    } else {
      add_polyline(scene, run.missions[m].planned, "planned path", kPlanned, 0.4, false, nullptr);
    }
  }
  return scene;
}

// The encounters worth an inset: collisions, then the closest passes without one, at most
// kInsets.
std::vector<int> encounters(const rl::nav::NavigationRun& run) {
  const int n = static_cast<int>(run.missions.size());
  std::vector<int> order;
  for (int m = 0; m < n; ++m) {
    if (run.missions[m].outcome == Outcome::kCollision) order.push_back(m);
  }
  for (int m = 0; m < n; ++m) {
    const auto& r = run.missions[m];
    if (r.outcome != Outcome::kCollision && r.uncharted_on_path > 0 &&
        std::isfinite(r.on_path.gap)) {
      order.push_back(m);
    }
  }
  std::vector<int> passes;
  for (int m = 0; m < n; ++m) {
    const auto& r = run.missions[m];
    if (r.outcome != Outcome::kCollision && r.uncharted_on_path == 0 &&
        std::isfinite(r.closest_uncharted.gap)) {
      passes.push_back(m);
    }
  }
  std::stable_sort(passes.begin(), passes.end(), [&](int a, int b) {
    return run.missions[a].closest_uncharted.gap < run.missions[b].closest_uncharted.gap;
  });
  order.insert(order.end(), passes.begin(), passes.end());
  if (order.size() > kInsets) order.resize(kInsets);
  return order;
}

// Mission m's encounter, kInsetSide across, with the chart's and the world's uncharted
// obstacles.
plot::Scene inset(const ChartSpec& chart, const rl::nav::NavigationRun& run, int m) {
  const rl::nav::MissionRecord& r = run.missions[m];
  const bool hit = r.outcome == Outcome::kCollision;
  const rl::nav::Encounter& e = r.uncharted_on_path > 0 ? r.on_path : r.closest_uncharted;
  const polygon::Point at = hit ? r.track.back() : e.at;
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
    std::snprintf(title, sizeof title, "mission %d (%s): %s %s passed at %.1f m%s", m,
                  outcome_word(r.outcome), chart_kind_name(e.obstacle.kind),
                  r.uncharted_on_path > 0 ? "on the path" : "near it", e.gap,
                  e.under_policy ? ", policy" : ", pursuit");
  }
  scene.title = title;
  scene.x_limits = {window.x0, window.x1};
  scene.y_limits = {window.y0, window.y1};
  add_chart_obstacles(scene, chart.obstacles, 0, &window);
  add_chart_obstacles(scene, rl::nav::world_uncharted(chart, run.seed, m), 0, &window);
  add_mission(scene, r, 1, &window);
  return scene;
}

}  // namespace

void save_navigation_picture(const ChartSpec& chart, const rl::nav::NavigationRun& run,
                             int missions_drawn, const std::string& path) {
  plot::Figure figure;
  figure.panels.push_back(overview(chart, run, missions_drawn));
  for (const int m : encounters(run)) figure.panels.push_back(inset(chart, run, m));
  figure.columns = figure.panels.size() > 1 ? 3 : 1;
  figure.panel_width = 520;
  figure.panel_height = 470;
  plot::save_figure(figure, path);
}

}  // namespace usv::cli

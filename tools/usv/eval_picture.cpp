// usv eval --picture: trajectories of evaluated episodes (Fig. 16).
#include "eval_picture.hpp"

#include "usvplot/chart.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace usv::cli {
namespace {

// Traffic: each vessel's track (dashed), labelled with the boat's class in the encounter, and
// both at the closest approach.
void add_vessel_tracks(const rl::EpisodeTrace& t, double period, plot::Scene& scene) {
  for (std::size_t k = 0; k < t.vessel_x.size(); ++k) {
    const colregs::Result* r = k < t.encounters.size() ? &t.encounters[k] : nullptr;
    const std::string cls = r != nullptr && r->detected
                                ? colregs::kEncounterNames[static_cast<int>(r->cls)]
                                : "no encounter";
    plot::Polyline track;
    track.label = "vessel " + std::to_string(k + 1) + ": " + cls +
                  (r != nullptr && r->violations != 0 ? " (violation)" : "");
    track.x.assign(t.vessel_x[k].begin(), t.vessel_x[k].end());
    track.y.assign(t.vessel_y[k].begin(), t.vessel_y[k].end());
    track.dashed = true;
    scene.paths.push_back(track);
    if (r == nullptr || !r->detected || t.x.empty()) continue;
    const std::size_t at =
        std::min(static_cast<std::size_t>(std::lround(r->cpa_time / period)), t.x.size() - 1);
    if (at >= t.vessel_x[k].size()) continue;
    scene.markers.push_back(plot::Marker{"CPA " + std::to_string(r->cpa_range).substr(0, 4) + " m",
                                         t.x[at], t.y[at], plot::MarkerShape::kDiamond,
                                         std::nullopt, 8});
    scene.markers.push_back(plot::Marker{"", t.vessel_x[k][at], t.vessel_y[k][at],
                                         plot::MarkerShape::kDiamond, std::nullopt, 8});
  }
}

plot::Scene episode_scene(const ScenarioSpec& scenario, const rl::EpisodeTrace& t) {
  plot::Scene scene;
  scene.title = "world " + std::to_string(t.world) + ": " +
                (t.outcome == Outcome::kNone ? "running" : outcome_name(t.outcome));
  scene.x_limits = {0.0, t.arena_width};
  scene.y_limits = {0.0, t.arena_height};
  for (std::size_t i = 0; i < t.obstacles.size(); ++i) {
    // the file's obstacles keep their sizes as written; a generator's come from the trace
    const ObstacleSpec& o = i < scenario.obstacles.size() ? scenario.obstacles[i] : t.obstacles[i];
    const double x = t.obstacles[i].x, y = t.obstacles[i].y;
    if (o.kind == ObstacleKind::kVessel) {
      scene.rects.push_back(plot::RotatedRect{x, y, o.length, o.width, t.obstacles[i].yaw,
                                              "vessel (start)", plot::Color{0.2, 0.35, 0.8}});
    } else if (is_box(o.kind)) {
      scene.rects.push_back(plot::RotatedRect{x, y, o.length, o.width, t.obstacles[i].yaw, "reef",
                                              plot::Color{0.55, 0.35, 0.2}});
    } else if (o.kind == ObstacleKind::kDrum) {
      scene.circles.push_back(
          plot::Circle{x, y, o.radius, "oil drum (start)", plot::Color{0.85, 0.45, 0.1}});
    } else {
      scene.circles.push_back(plot::Circle{x, y, o.radius, "buoy", plot::Color{0.5, 0.5, 0.5}});
    }
  }
  plot::Polyline path;
  path.label = "path";
  path.x.assign(t.x.begin(), t.x.end());
  path.y.assign(t.y.begin(), t.y.end());
  scene.paths.push_back(path);
  if (!t.x.empty()) {
    scene.markers.push_back(plot::Marker{"start", t.x.front(), t.y.front(),
                                         plot::MarkerShape::kCircle, std::nullopt, 9});
  }
  scene.markers.push_back(
      plot::Marker{"goal", t.goal_x, t.goal_y, plot::MarkerShape::kStar, std::nullopt, 12});
  add_vessel_tracks(t, scenario.step.physics_dt * scenario.step.substeps, scene);
  return scene;
}

}  // namespace

void save_trajectory_picture(const ScenarioSpec& scenario,
                             const std::vector<rl::EpisodeTrace>& traces, const std::string& path) {
  plot::Figure figure;
  figure.title = "usv eval on " + scenario.name;
  figure.columns = traces.size() > 2 ? 2 : 0;
  figure.panel_width = figure.panel_height = 380;
  for (const rl::EpisodeTrace& t : traces) figure.panels.push_back(episode_scene(scenario, t));
  plot::save_figure(figure, path);
}

}  // namespace usv::cli

#include "chart_picture.hpp"

#include "usvplot/chart.hpp"

#include <algorithm>
#include <cstdio>

namespace usv::cli {
namespace {

plot::Color kind_color(ChartKind kind) {
  switch (kind) {
    case ChartKind::kCoastline:
    case ChartKind::kIsland:
      return {0.35, 0.55, 0.25};
    case ChartKind::kBreakwater:
    case ChartKind::kPier:
      return {0.35, 0.35, 0.35};
    case ChartKind::kPontoon:
      return {0.55, 0.45, 0.3};
    case ChartKind::kReef:
      return {0.55, 0.35, 0.2};
    case ChartKind::kMooring:
      return {0.95, 0.6, 0.1};
    case ChartKind::kMarker:
      return {0.1, 0.55, 0.2};
    default:
      return {0.45, 0.45, 0.55};
  }
}

}  // namespace

void add_chart_obstacles(plot::Scene& scene, const std::vector<ChartObstacle>& obstacles,
                         double min_radius, const ChartWindow* window) {
  const plot::Color uncharted{0.85, 0.1, 0.1};
  for (const ChartObstacle& o : obstacles) {
    const std::string label = o.charted ? chart_kind_name(o.kind) : "uncharted";
    const plot::Color color = o.charted ? kind_color(o.kind) : uncharted;
    switch (chart_shape(o.kind)) {
      case ChartShape::kPolygon: {
        if (window != nullptr) {
          bool near = false;
          for (const polygon::Point& p : o.vertices) near |= window->touches(p.x, p.y, 0);
          // a polygon can cover a window without a vertex in it: also its bounding box
          double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
          for (const polygon::Point& p : o.vertices) {
            x0 = std::min(x0, p.x), y0 = std::min(y0, p.y);
            x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
          }
          near |= x1 >= window->x0 && x0 <= window->x1 && y1 >= window->y0 && y0 <= window->y1;
          if (!near) break;
        }
        plot::Polyline outline{label, {}, {}, color, 1.0, false};
        for (const polygon::Point& p : o.vertices) {
          outline.x.push_back(p.x);
          outline.y.push_back(p.y);
        }
        outline.x.push_back(o.vertices.front().x);
        outline.y.push_back(o.vertices.front().y);
        scene.paths.push_back(std::move(outline));
        break;
      }
      case ChartShape::kBox:
        if (window != nullptr && !window->touches(o.x, o.y, o.length)) break;
        scene.rects.push_back(plot::RotatedRect{o.x, o.y, o.length, o.width, o.yaw, label, color});
        break;
      case ChartShape::kCylinder:
        if (window != nullptr && !window->touches(o.x, o.y, o.radius)) break;
        scene.circles.push_back(
            plot::Circle{o.x, o.y, std::max(o.radius, min_radius), label, color});
        break;
    }
  }
}

void save_chart_picture(const ChartSpec& chart,
                        const std::vector<std::vector<polygon::Point>>& paths,
                        const std::string& path) {
  plot::Scene scene;
  const ChartCounts n = count_obstacles(chart.obstacles);
  char title[200];
  std::snprintf(title, sizeof title, "%s: %.0f x %.0f m, %d charted, %d uncharted obstacles",
                chart.name.c_str(), chart.width, chart.height, n.total_charted(),
                n.total_uncharted());
  scene.title = title;
  scene.x_limits = {0.0, chart.width};
  scene.y_limits = {0.0, chart.height};
  add_chart_obstacles(scene, chart.obstacles, 1.5);
  for (const auto& p : paths) {
    plot::Polyline line{"planned path", {}, {}, plot::Color{0.1, 0.3, 0.9}, 1.2, true};
    for (const polygon::Point& w : p) {
      line.x.push_back(w.x);
      line.y.push_back(w.y);
    }
    scene.paths.push_back(std::move(line));
  }
  for (const ChartMission& m : chart.missions) {
    scene.markers.push_back(plot::Marker{"start", m.start_x, m.start_y, plot::MarkerShape::kCircle,
                                         plot::Color{0.1, 0.3, 0.9}, 7});
    scene.markers.push_back(plot::Marker{"goal", m.goal_x, m.goal_y, plot::MarkerShape::kStar,
                                         plot::Color{0.1, 0.3, 0.9}, 10});
  }
  plot::Figure figure;
  figure.panels.push_back(scene);
  figure.panel_width = 900;
  figure.panel_height = 800;
  plot::save_figure(figure, path);
}

}  // namespace usv::cli

#include "chart_picture.hpp"

#include "usvplot/chart.hpp"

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
  const plot::Color uncharted{0.85, 0.1, 0.1};
  for (const ChartObstacle& o : chart.obstacles) {
    const std::string label = o.charted ? chart_kind_name(o.kind) : "uncharted";
    const plot::Color color = o.charted ? kind_color(o.kind) : uncharted;
    switch (chart_shape(o.kind)) {
      case ChartShape::kPolygon: {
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
        scene.rects.push_back(plot::RotatedRect{o.x, o.y, o.length, o.width, o.yaw, label, color});
        break;
      case ChartShape::kCylinder:
        // drawn at least 1.5 m across, so that a buoy is a dot at kilometre scale
        scene.circles.push_back(plot::Circle{o.x, o.y, std::max(o.radius, 1.5), label, color});
        break;
    }
  }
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

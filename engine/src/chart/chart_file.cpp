// Chart files: docs/chart-format.md. Every key is checked for type and range, unknown keys are
// refused, and the geometry is checked: polygons simple with three vertices or more, every
// obstacle inside the area, mission starts and goals in open water.
#include "chart/uncharted_file.hpp"
#include "scenario/water_file.hpp"

#include "usv/chart.hpp"
#include "usv/error.hpp"
#include "usv/real.hpp"
#include "usv/toml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace usv {
namespace {

constexpr double kMinSide = 1000.0;  // [m] charts are for kilometre voyages (Sec. 4.3)
constexpr double kMaxSide = 1e5;     // [m]
constexpr std::size_t kMaxObstacles = 1000000;

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string area_text(const ChartSpec& c) {
  return "[0, " + number_text(c.width) + "] x [0, " + number_text(c.height) + "]";
}

bool inside_area(const ChartSpec& c, double x, double y) {
  return x >= 0 && y >= 0 && x <= c.width && y <= c.height;
}

void read_polygon(TomlFields& t, const ChartSpec& c, ChartObstacle& o) {
  for (const auto& [x, y] : t.point_list("vertices_m", 3, -kMaxSide, kMaxSide)) {
    if (!inside_area(c, x, y)) {
      t.fail("vertices_m", "vertex " + std::to_string(o.vertices.size()) + " (" + number_text(x) +
                               ", " + number_text(y) + ") outside the area " + area_text(c));
    }
    o.vertices.push_back(polygon::Point{x, y});
  }
  if (const auto crossing = polygon::find_self_intersection(o.vertices)) {
    const int n = static_cast<int>(o.vertices.size());
    const std::string at =
        " at (" + number_text(crossing->at.x) + ", " + number_text(crossing->at.y) + ")";
    if (crossing->first == crossing->second) {
      t.fail("vertices_m", "vertices " + std::to_string(crossing->first) + " and " +
                               std::to_string((crossing->first + 1) % n) + " coincide" + at);
    }
    t.fail("vertices_m", "edges " + std::to_string(crossing->first) + " and " +
                             std::to_string(crossing->second) + " cross" + at +
                             ": not a simple polygon");
  }
  const double area = polygon::signed_area(o.vertices);
  if (area == 0) t.fail("vertices_m", "the polygon has no area");
  if (area < 0) std::reverse(o.vertices.begin(), o.vertices.end());  // stored counter-clockwise
  const polygon::Point centre = polygon::vertex_mean(o.vertices);
  o.x = centre.x;
  o.y = centre.y;
}

// The footprint's bounding box must lie inside the area.
void check_inside(TomlFields& t, const ChartSpec& c, const ChartObstacle& o) {
  double reach_x = o.radius, reach_y = o.radius;
  if (chart_shape(o.kind) == ChartShape::kBox) {
    const double ca = std::fabs(std::cos(o.yaw)), sa = std::fabs(std::sin(o.yaw));
    reach_x = 0.5 * (o.length * ca + o.width * sa);
    reach_y = 0.5 * (o.length * sa + o.width * ca);
  }
  if (!inside_area(c, o.x - reach_x, o.y - reach_y) ||
      !inside_area(c, o.x + reach_x, o.y + reach_y)) {
    t.fail("x_m", "the footprint at (" + number_text(o.x) + ", " + number_text(o.y) +
                      ") reaches outside the area " + area_text(c));
  }
}

ChartObstacle read_obstacle(TomlFields t, const ChartSpec& c, ChartKind kind) {
  ChartObstacle o;
  o.kind = kind;
  // drums drift and boats come and go: neither is on a chart unless the file says so
  o.charted = t.boolean_or("charted", kind != ChartKind::kDrum && kind != ChartKind::kBoat);
  const ChartShape shape = chart_shape(kind);
  if (shape == ChartShape::kPolygon) {
    read_polygon(t, c, o);
    o.height = t.number("height_m", 0.0, 100.0);
  } else {
    o.x = t.number("x_m", -kMaxSide, kMaxSide);
    o.y = t.number("y_m", -kMaxSide, kMaxSide);
    if (shape == ChartShape::kBox) {
      o.length = t.number("length_m", 0.05, 2000.0);
      o.width = t.number("width_m", 0.05, 2000.0);
      o.yaw = t.number_or("yaw_deg", 0.0, -360.0, 360.0) * kDegree;
      o.height = kind == ChartKind::kReef ? t.number("height_m", 0.0, 1.0)
                                          : t.number("height_m", 0.0, 50.0);
    } else {
      o.radius = t.number("radius_m", 0.02, 20.0);
      o.height = t.number("height_m", 0.01, 20.0);
    }
    check_inside(t, c, o);
  }
  t.finish();
  return o;
}

// The obstacle a point lies inside, or -1.
int obstacle_at(const ChartSpec& c, double x, double y) {
  for (std::size_t i = 0; i < c.obstacles.size(); ++i) {
    if (chart_footprint_gap(c.obstacles[i], x, y) < 0) return static_cast<int>(i);
  }
  return -1;
}

ChartMission read_mission(TomlFields t, const ChartSpec& c) {
  ChartMission m;
  m.start_x = t.number("start_x_m", 0.0, c.width);
  m.start_y = t.number("start_y_m", 0.0, c.height);
  m.goal_x = t.number("goal_x_m", 0.0, c.width);
  m.goal_y = t.number("goal_y_m", 0.0, c.height);
  const double toward_goal = std::atan2(m.goal_y - m.start_y, m.goal_x - m.start_x) / kDegree;
  m.start_heading = t.number_or("start_heading_deg", toward_goal, -360.0, 360.0) * kDegree;
  t.finish();
  for (const bool start : {true, false}) {
    const double x = start ? m.start_x : m.goal_x, y = start ? m.start_y : m.goal_y;
    const int inside = obstacle_at(c, x, y);
    if (inside < 0) continue;
    const ChartObstacle& o = c.obstacles[inside];
    t.fail(start ? "start_x_m" : "goal_x_m",
           std::string(start ? "the start (" : "the goal (") + number_text(x) + ", " +
               number_text(y) + ") lies inside obstacle " + std::to_string(inside) + " (" +
               chart_kind_name(o.kind) + ")");
  }
  return m;
}

}  // namespace

ChartSpec parse_chart(const std::string& text, const std::string& source_name) {
  const toml::table root = parse_toml(text, source_name);
  TomlFields top(root, source_name, "");
  ChartSpec c;
  c.source = source_name;
  {
    TomlFields t = top.table("chart");
    c.name = t.string("name");
    c.width = t.number("width_m", kMinSide, kMaxSide);
    c.height = t.number("height_m", kMinSide, kMaxSide);
    t.finish();
  }
  if (top.has("water")) c.wave_level = detail::read_water(top.table("water"), c.water);
  for (int k = 0; k < kChartKinds; ++k) {
    const ChartKind kind = static_cast<ChartKind>(k);
    for (TomlFields& t : top.table_array(chart_kind_name(kind))) {
      c.obstacles.push_back(read_obstacle(t, c, kind));
    }
    if (c.obstacles.size() > kMaxObstacles) {
      top.fail(chart_kind_name(kind), "more than " + std::to_string(kMaxObstacles) + " obstacles");
    }
  }
  for (TomlFields& t : top.table_array("mission")) c.missions.push_back(read_mission(t, c));
  if (top.has("uncharted_random")) {
    c.uncharted_random = detail::read_uncharted_random(top.table("uncharted_random"));
  }
  top.finish();
  return c;
}

ChartSpec load_chart_file(const std::string& path) {
  return parse_chart(read_text_file(path), path);
}

}  // namespace usv

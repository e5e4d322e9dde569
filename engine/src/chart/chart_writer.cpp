// Charts as TOML text (usv/chart.hpp write_chart): what the generators write and parse_chart
// reads back. Metres are written in the shortest form that reads back to the same double;
// degrees to 12 significant digits.
#include "usv/chart.hpp"
#include "usv/real.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace usv {
namespace {

std::string metres(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  std::string text(buffer, result.ptr);
  // TOML reads "3" as an integer, which the reader accepts; a float is kept a float for clarity
  if (text.find_first_of(".eE") == std::string::npos) text += ".0";
  return text;
}

std::string degrees(double radians) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", radians / kDegree);
  return buffer;
}

void write_water(std::string& out, const ChartSpec& c) {
  const WaterSpec& w = c.water;
  const WaveSpec preset = wave_level(c.wave_level);
  out += "\n[water]\nlevel = \"" + wave_level_name(c.wave_level) + "\"\n";
  if (w.waves.direction != 0) out += "wave_direction_deg = " + degrees(w.waves.direction) + "\n";
  if (w.waves.significant_height != preset.significant_height) {
    out += "significant_height_m = " + metres(w.waves.significant_height) + "\n";
  }
  if (w.waves.peak_period != preset.peak_period) {
    out += "peak_period_s = " + metres(w.waves.peak_period) + "\n";
  }
  if (w.current_speed != 0) {
    out += "current_speed_mps = " + metres(w.current_speed) + "\n";
    out += "current_direction_deg = " + degrees(w.current_direction) + "\n";
  }
  if (w.wind_speed != 0) {
    out += "wind_speed_mps = " + metres(w.wind_speed) + "\n";
    out += "wind_direction_deg = " + degrees(w.wind_direction) + "\n";
  }
}

void write_obstacle(std::string& out, const ChartObstacle& o) {
  const bool default_charted = o.kind != ChartKind::kDrum && o.kind != ChartKind::kBoat;
  out += std::string("\n[[") + chart_kind_name(o.kind) + "]]\n";
  if (o.charted != default_charted) out += o.charted ? "charted = true\n" : "charted = false\n";
  switch (chart_shape(o.kind)) {
    case ChartShape::kPolygon:
      out += "height_m = " + metres(o.height) + "\nvertices_m = [\n";
      for (std::size_t k = 0; k < o.vertices.size(); ++k) {
        out += (k % 6 == 0 ? "  " : " ");
        out += '[';
        out += metres(o.vertices[k].x) + ", " + metres(o.vertices[k].y) + "],";
        if (k % 6 == 5 || k + 1 == o.vertices.size()) out += "\n";
      }
      out += "]\n";
      return;
    case ChartShape::kBox:
      out += "x_m = " + metres(o.x) + "\ny_m = " + metres(o.y) +
             "\nlength_m = " + metres(o.length) + "\nwidth_m = " + metres(o.width) + "\n";
      if (o.yaw != 0) out += "yaw_deg = " + degrees(o.yaw) + "\n";
      out += "height_m = " + metres(o.height) + "\n";
      return;
    case ChartShape::kCylinder:
      out += "x_m = " + metres(o.x) + "\ny_m = " + metres(o.y) +
             "\nradius_m = " + metres(o.radius) + "\nheight_m = " + metres(o.height) + "\n";
      return;
  }
}

std::string range(double lo, double hi) {
  if (lo == hi) return metres(lo);
  std::string text = "[";
  text += metres(lo) + ", " + metres(hi) + "]";
  return text;
}

void write_piece(std::string& out, const char* table, const UnchartedPieceSpec& p, bool box) {
  if (p.count_max == 0) return;
  out += std::string("\n[uncharted_random.") + table + "]\n";
  out += p.count_min == p.count_max ? "count = " + std::to_string(p.count_min) + "\n"
                                    : "count = [" + std::to_string(p.count_min) + ", " +
                                          std::to_string(p.count_max) + "]\n";
  if (box) {
    out += "length_m = " + range(p.size_min, p.size_max) + "\n";
    out += "width_m = " + range(p.width_min, p.width_max) + "\n";
  } else {
    out += "radius_m = " + range(p.size_min, p.size_max) + "\n";
  }
  out += "height_m = " + range(p.height_min, p.height_max) + "\n";
}

}  // namespace

std::string write_chart(const ChartSpec& c) {
  std::string out = "# " + c.name + ": a chart (docs/chart-format.md)\n\n[chart]\nname = \"" +
                    c.name + "\"\nwidth_m = " + metres(c.width) +
                    "\nheight_m = " + metres(c.height) + "\n";
  write_water(out, c);
  for (int k = 0; k < kChartKinds; ++k) {
    for (const ChartObstacle& o : c.obstacles) {
      if (static_cast<int>(o.kind) == k) write_obstacle(out, o);
    }
  }
  for (const ChartMission& m : c.missions) {
    out += "\n[[mission]]\nstart_x_m = " + metres(m.start_x) +
           "\nstart_y_m = " + metres(m.start_y) +
           "\nstart_heading_deg = " + degrees(m.start_heading) +
           "\ngoal_x_m = " + metres(m.goal_x) + "\ngoal_y_m = " + metres(m.goal_y) + "\n";
  }
  if (c.uncharted_random) {
    const UnchartedRandomSpec& u = *c.uncharted_random;
    out += "\n[uncharted_random]\nclearance_m = " + metres(u.clearance) +
           "\nattempts = " + std::to_string(u.attempts) + "\n";
    write_piece(out, "drums", u.drums, false);
    write_piece(out, "buoys", u.buoys, false);
    write_piece(out, "boats", u.boats, true);
  }
  return out;
}

}  // namespace usv

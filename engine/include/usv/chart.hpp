#pragma once
/// @file chart.hpp
/// Charts (TOML, docs/chart-format.md): kilometre maps for large-scale navigation (Sec. 4.3,
/// Fig. 19). Coastlines, islands and breakwaters are simple polygons; piers, pontoons, reefs and
/// moored boats are oriented boxes; moorings, channel markers, buoys and drums are cylinders.
/// Each obstacle is charted (known to the planner) or uncharted (in the water, absent from the
/// chart); `[uncharted_random]` draws a further uncharted set per mission.

#include "usv/polygon.hpp"
#include "usv/water.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace usv {

/// What an obstacle is. The kind fixes the shape (chart_shape).
enum class ChartKind {
  kCoastline,   // polygon: land, usually touching the chart's edge
  kIsland,      // polygon
  kBreakwater,  // polygon: a harbour's protecting arm
  kPier,        // box: fixed, on piles
  kPontoon,     // box: floating
  kReef,        // box, low: only the downward lidar rings see it (height [0, 1] m)
  kBoat,        // box: a moored boat
  kMooring,     // cylinder: mooring buoy
  kMarker,      // cylinder: channel-marker buoy
  kBuoy,        // cylinder: any other buoy
  kDrum,        // cylinder: a drifting drum
};
inline constexpr int kChartKinds = 11;

enum class ChartShape { kPolygon, kBox, kCylinder };

ChartShape chart_shape(ChartKind kind);
/// The kind's table name in files: "coastline", "island", ..., "drum".
const char* chart_kind_name(ChartKind kind);

/// One obstacle. Heights are from the still-water surface up to the obstacle's top.
struct ChartObstacle {
  ChartKind kind = ChartKind::kBuoy;
  bool charted = true;
  double x = 0, y = 0;                   // [m] centre, world frame (polygons: the vertex mean)
  double radius = 0.3;                   // [m] cylinders
  double length = 1.0;                   // [m] boxes: along their yaw
  double width = 0.5;                    // [m] boxes: across
  double yaw = 0.0;                      // [rad] boxes
  double height = 0.5;                   // [m] top above the water
  std::vector<polygon::Point> vertices;  // [m] polygons: counter-clockwise, simple, >= 3
};

/// A fixed mission: a start pose and a goal.
struct ChartMission {
  double start_x = 0, start_y = 0;  // [m]
  double start_heading = 0;         // [rad] CCW from +x
  double goal_x = 0, goal_y = 0;    // [m]
};

/// Uniform ranges of one randomly drawn kind (docs/chart-format.md#uncharted_random-optional).
struct UnchartedPieceSpec {
  int count_min = 0, count_max = 0;
  double size_min = 0, size_max = 0;          // [m] radius (cylinders) or length (boxes)
  double width_min = 0, width_max = 0;        // [m] boxes
  double height_min = 0.3, height_max = 0.3;  // [m]
};

/// The uncharted obstacles drawn per mission: uniform over the water of the area, keeping
/// `clearance` from every file obstacle (so none lands on land or on a pier).
struct UnchartedRandomSpec {
  UnchartedPieceSpec drums, buoys, boats;
  double clearance = 2.0;  // [m]
  int attempts = 64;       // [-] draws per obstacle before it is left out
};

/// A whole chart as written in its file.
struct ChartSpec {
  std::string name;
  std::string source;                  // file it was read from
  double width = 1000, height = 1000;  // [m] the area, origin at its bottom-left corner
  int wave_level = 0;                  // [-] the [water] table's preset (0 calm, 1-3 Levels I-III)
  WaterSpec water;                     // the preset with the table's overrides
  std::vector<ChartObstacle> obstacles;
  std::vector<ChartMission> missions;
  std::optional<UnchartedRandomSpec> uncharted_random;
};

/// Loads and validates a chart file. Any bad key, type or range, a polygon with fewer than
/// three vertices or self-intersecting, an obstacle outside the area, an area below 1 km x 1 km
/// or a mission start or goal inside an obstacle throws InputError naming file, line and key;
/// nothing is returned half-loaded.
ChartSpec load_chart_file(const std::string& path);

/// Parses chart TOML text (`source_name` for messages).
ChartSpec parse_chart(const std::string& text, const std::string& source_name);

/// The chart as TOML text that parse_chart reads back to the same spec (numbers are written
/// with enough digits to round-trip; angles in degrees as in files).
std::string write_chart(const ChartSpec& chart);

/// The counts of a chart's obstacles, by kind and charted or not.
struct ChartCounts {
  int charted[kChartKinds] = {};
  int uncharted[kChartKinds] = {};
  int total_charted() const;
  int total_uncharted() const;
};
ChartCounts count_obstacles(const std::vector<ChartObstacle>& obstacles);

/// Horizontal gap [m] from (x, y) to the obstacle's footprint, negative inside.
double chart_footprint_gap(const ChartObstacle& obstacle, double x, double y);

/// The uncharted obstacles `[uncharted_random]` draws for one mission (empty without it): a
/// pure function of (seed, mission), from the counter-based RNG keyed by (seed, world = mission,
/// episode 0, step = obstacle attempt, stream kObstacles), so missions run in any order or
/// number of threads see the same obstacles.
std::vector<ChartObstacle> draw_uncharted(const ChartSpec& chart, std::uint64_t seed,
                                          std::uint32_t mission);

}  // namespace usv

#pragma once
/// @file generator.hpp
/// Scenario generators (docs/scenario-format.md#generator-optional): ranges from which every world
/// draws a fresh layout and water at each episode, from the counter-based RNG keyed by (seed,
/// world, episode), so runs stay bitwise identical for any thread count.

#include <optional>

namespace usv {

/// Inclusive range of a real quantity; min == max is a fixed value.
struct Range {
  double min = 0, max = 0;
};

/// Inclusive range of a count.
struct CountRange {
  int min = 0, max = 0;
};

/// Single obstacles of one kind: buoys, drums, reefs or large moored objects (static cylinders).
struct PieceSpec {
  CountRange count;                     // [-] per layout
  Range radius{0.25, 0.25};             // [m] cylinders
  Range length{1, 1}, width{0.5, 0.5};  // [m] reefs
  Range height{0.5, 0.5};               // [m] top above the water
};

/// Lines of buoys with gaps: channel markers, gates, breakwaters. Each line has `buoys` buoys
/// `spacing` apart along a random direction; each of its `gaps` gaps removes the buoys within
/// half a `gap` of a random point of the line.
struct LineSpec {
  CountRange count;         // [-] lines per layout
  CountRange buoys{6, 6};   // [-] buoys per line before the gaps
  CountRange gaps{1, 1};    // [-] gaps per line
  Range spacing{1.0, 1.0};  // [m] between neighbouring buoys
  Range gap{3.0, 3.0};      // [m] width of a gap
  Range radius{0.2, 0.2};   // [m]
  Range height{0.5, 0.5};   // [m]
};

/// Lines of buoys laid across the course, between the start and the goal: the channel fences,
/// gates and breakwaters a boat must find the gap of. Each crosses the straight course at a
/// uniform fraction `at` of it, turned from square to the course by up to `skew` either way, and
/// is centred on the course (its gaps are uniform along it, so they may lie well off the course).
/// Drawn after the start and goal, which keep their clearance from its buoys.
struct BarrierSpec {
  LineSpec line;                     // count, buoys, gaps, spacing and sizes as for lines
  Range at{0.3, 0.7};                // [-] where along the course, from the start
  double skew = 0.5235987755982988;  // [rad] most turn from square to the course (30 deg)
};

/// Groups of obstacles scattered uniformly over a disc of radius `spread`: clusters of buoys, or
/// reef fields (the member sizes of `piece`, its count unused).
struct GroupSpec {
  CountRange count;          // [-] groups per layout
  CountRange members{3, 3};  // [-] obstacles per group
  Range spread{2.0, 2.0};    // [m] disc radius
  PieceSpec piece;           // member sizes
};

/// A `[generator]` section. Water ranges that are absent keep the scenario's own `[water]`.
struct GeneratorSpec {
  Range arena_width, arena_height;         // [m] per world; the file's [arena] when absent
  std::optional<CountRange> wave_level;    // [-] presets 0..3 (calm, I, II, III)
  std::optional<Range> wave_direction;     // [rad]
  std::optional<Range> current_speed;      // [m/s]
  std::optional<Range> current_direction;  // [rad]
  std::optional<Range> wind_speed;         // [m/s]
  std::optional<Range> wind_direction;     // [rad]
  std::optional<Range> noise_variance;     // [m^2] lidar noise
  PieceSpec buoys, drums, reefs, moored;
  LineSpec lines;
  BarrierSpec barriers;   // lines across the course
  GroupSpec clusters;     // of buoys
  GroupSpec reef_fields;  // of reefs
  int attempts = 16;      // [-] layout draws per reset before the fallback layout

  /// Most obstacles one layout can hold (its maxima), the fixed obstacles not counted.
  int capacity() const {
    return buoys.count.max + drums.count.max + reefs.count.max + moored.count.max +
           lines.count.max * lines.buoys.max + barriers.line.count.max * barriers.line.buoys.max +
           clusters.count.max * clusters.members.max +
           reef_fields.count.max * reef_fields.members.max;
  }
};

/// Most obstacles of a world: the file's and the generator's together.
inline constexpr int kMaxWorldObstacles = 256;

}  // namespace usv

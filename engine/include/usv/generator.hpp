#pragma once
/// @file generator.hpp
/// Scenario generators (docs/scenario-format.md#generator-optional): ranges from which every world
/// draws a fresh layout and water at each episode, from the counter-based RNG keyed by (seed,
/// world, episode), so runs stay bitwise identical for any thread count.

#include <cmath>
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

/// Pairs of parallel fences of buoys across the course, each from arena edge to arena edge with
/// one gap, the two gaps at opposite ends: the way through is an S, and from one gap the other
/// mostly lies beyond a 10 m lidar's reach. The pair's middle crosses the course at the uniform
/// fraction `at` of it, both fences turned from square to the course by up to `skew`; a gap's
/// centre lies half a `gap` plus `inset` in from its fence's end. Drawn after the start and goal,
/// which lie on either side of both fences and keep their clearance from the buoys (else redrawn).
struct FenceSpec {
  CountRange count;                  // [-] pairs of fences per layout
  Range separation{4.0, 8.0};        // [m] between the two fences
  Range spacing{0.9, 1.1};           // [m] between neighbouring buoys
  Range gap{3.0, 4.0};               // [m] width of a gap
  Range inset{0.5, 2.0};             // [m] of fence between a gap and the fence's end
  Range radius{0.2, 0.3};            // [m]
  Range height{0.3, 0.8};            // [m]
  Range at{0.3, 0.7};                // [-] where along the course, from the start
  double skew = 0.5235987755982988;  // [rad] most turn from square to the course (30 deg)
};

/// U-shaped traps of buoys open toward the start: the base across the course at the uniform
/// fraction `at` of it, its middle `offset` along itself from the course, the two arms from its
/// ends toward the start, the buoys at most `spacing` apart (close enough that no boat passes
/// between them), the U's axis turned from the course by up to `skew`. A boat heading straight for
/// the goal drives into the U and must leave it and go round. The start lies beyond the mouth and
/// keeps its clearance from the buoys, as the goal does (else redrawn).
struct TrapSpec {
  CountRange count;                  // [-] traps per layout
  Range width{5.0, 9.0};             // [m] of the base, between the arms
  Range arm{4.0, 8.0};               // [m] length of each arm
  Range spacing{0.8, 1.0};           // [m] most between neighbouring buoys
  Range offset{-2.0, 2.0};           // [m] of the base's middle from the course, along the base
  Range radius{0.2, 0.3};            // [m]
  Range height{0.3, 0.8};            // [m]
  Range at{0.6, 0.8};                // [-] where along the course the base lies, from the start
  double skew = 0.3490658503988659;  // [rad] most turn of the U's axis from the course (20 deg)
};

/// Marinas: `rows` parallel rows of buoys across the course, `row_spacing` apart, each from arena
/// edge to arena edge with one gap. The gaps alternate sides of the course, each `offset` along
/// its row from where the course crosses it (in from an arena edge that is nearer), so that
/// consecutive gaps lie far apart and none on the course. The rows' middle crosses the course at
/// the uniform fraction `at` of it, the rows turned from square to the course by up to `skew`.
/// The start and goal lie on either side of every row and keep their clearance (else redrawn).
struct RowSpec {
  CountRange count;                  // [-] marinas per layout
  CountRange rows{2, 4};             // [-] rows per marina
  Range row_spacing{4.0, 7.0};       // [m] between neighbouring rows
  Range spacing{0.9, 1.1};           // [m] between neighbouring buoys
  Range gap{3.0, 4.0};               // [m] width of a gap
  Range offset{3.0, 10.0};           // [m] from the course to a gap's centre, along its row
  Range radius{0.2, 0.3};            // [m]
  Range height{0.3, 0.8};            // [m]
  Range at{0.4, 0.6};                // [-] where along the course, from the start
  double skew = 0.2617993877991494;  // [rad] most turn from square to the course (15 deg)
};

/// Buoys on a line from arena edge to arena edge `spacing` [m] apart, at most, in arenas of up to
/// `width` x `height` [m]: the chord is at most the diagonal.
inline int span_buoys(double width, double height, double spacing) {
  return static_cast<int>(std::hypot(width, height) / spacing) + 1;
}

/// Buoys of one trap at most: the base's and both arms'.
inline int trap_buoys(const TrapSpec& t) {
  return static_cast<int>(std::ceil(t.width.max / t.spacing.min)) + 1 +
         2 * static_cast<int>(std::ceil(t.arm.max / t.spacing.min));
}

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
  FenceSpec fences;       // pairs of fences across the course, gaps at opposite ends
  TrapSpec traps;         // U-shaped traps open toward the start
  RowSpec rows;           // marinas: rows across the course, gaps staggered
  GroupSpec clusters;     // of buoys
  GroupSpec reef_fields;  // of reefs
  int attempts = 16;      // [-] layout draws per reset before the fallback layout

  /// Most obstacles one layout can hold (its maxima), the fixed obstacles not counted.
  int capacity() const {
    return buoys.count.max + drums.count.max + reefs.count.max + moored.count.max +
           lines.count.max * lines.buoys.max + barriers.line.count.max * barriers.line.buoys.max +
           clusters.count.max * clusters.members.max +
           reef_fields.count.max * reef_fields.members.max + course_structure_capacity();
  }
  /// Most buoys of the fences, traps and marinas (their maxima in the largest arena).
  int course_structure_capacity() const {
    const double w = arena_width.max, h = arena_height.max;
    return (fences.count.max > 0 ? fences.count.max * 2 * span_buoys(w, h, fences.spacing.min)
                                 : 0) +
           (traps.count.max > 0 ? traps.count.max * trap_buoys(traps) : 0) +
           (rows.count.max > 0 ? rows.count.max * rows.rows.max * span_buoys(w, h, rows.spacing.min)
                               : 0);
  }
};

/// Most obstacles of a world: the file's and the generator's together.
inline constexpr int kMaxWorldObstacles = 256;

}  // namespace usv

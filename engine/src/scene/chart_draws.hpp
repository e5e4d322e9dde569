#pragma once
// The [uncharted_random] obstacles of every world of a chart scene, drawn once when the env is
// built: draw_uncharted is a pure function of (seed, world key), so each reset copies them into
// the world's slots instead of drawing (and allocating) inside a step.

#include "geometry/shapes.hpp"

#include "usv/chart.hpp"

#include <cstdint>
#include <vector>

namespace usv::detail {

struct ChartDraws {
  int capacity = 0;  // slots per world: the counts' maxima summed
  // (worlds x capacity): the world's static draws (buoys, boats) first, then its drums
  std::vector<ObstacleShape> shapes;
  std::vector<Real> x, y, yaw;          // [m], [m], [rad]
  std::vector<std::int8_t> chart_kind;  // ChartKind
  std::vector<std::int32_t> count;      // (worlds) slots used
  std::vector<std::int32_t> statics;    // (worlds) of them before the drums
};

/// The most obstacles `[uncharted_random]` can draw for one world (0 without it).
int uncharted_capacity(const ChartSpec& chart);

/// Draws every world's set; `keys` are the worlds' RNG keys.
ChartDraws draw_chart_worlds(const ChartSpec& chart, std::uint64_t seed,
                             const std::vector<std::uint32_t>& keys);

/// The engine's footprint of a drawn cylinder or box (kDrum, kBuoy or kReef by shape).
ObstacleShape drawn_footprint(const ChartObstacle& o);

}  // namespace usv::detail

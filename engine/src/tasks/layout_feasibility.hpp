#pragma once
// Whether a drawn layout can be solved, cheaply enough to decide at every reset: the straight
// line when it is clear, else A* on a coarse grid of the arena, bounded by the distance a boat
// can cover within the step limit (docs/scenario-format.md#generator-optional).

#include "geometry/shapes.hpp"

#include <cstdint>
#include <vector>

namespace usv::detail {

/// Per-thread scratch of the check, sized once for the largest arena, so the check inside a
/// step allocates nothing.
class FeasibilityGrid {
 public:
  static constexpr double kCell = 0.25;  // [m]

  /// Sizes the grid for arenas up to max_width x max_height [m] (allocates).
  void reserve(double max_width, double max_height);

  /// Length [m] of the shortest 8-connected path (no corner cutting) from the start to the goal
  /// through cells whose centres keep `inflate` [m] off every footprint, inside the w x h arena;
  /// a negative value when there is none of at most `max_path` [m]. The start's and the goal's
  /// own cells always count as free. A straight line clear by `inflate` is taken as it is.
  double shortest_path(const ObstacleView& layout, double w, double h, double inflate,
                       double start_x, double start_y, double goal_x, double goal_y,
                       double max_path);

 private:
  void push(int cell, float cost, float estimate);
  int pop();

  int nx_ = 0, ny_ = 0, capacity_ = 0;
  std::uint32_t generation_ = 0;
  std::vector<std::uint8_t> blocked_;   // (cells)
  std::vector<std::uint32_t> seen_;     // (cells) generation of the last visit
  std::vector<float> cost_;             // (cells) [m] best path so far
  std::vector<std::int32_t> heap_pos_;  // (cells) position in heap_, -1 once closed
  std::vector<std::int32_t> heap_;      // open cells, a binary heap on key_
  std::vector<float> key_;              // (cells) [m] cost + octile estimate
};

}  // namespace usv::detail

#pragma once
// What the layout generator's drawing functions share (layout.cpp, layout_structures.cpp): draws
// from a range and the writer that appends obstacles to a world's slots.

#include "tasks/layout.hpp"

#include "usv/assert.hpp"
#include "usv/rng.hpp"

#include <algorithm>

namespace usv::detail {

inline double draw(Rng& rng, const Range& r) {
  return r.min == r.max ? r.min : rng.uniform(r.min, r.max);
}

inline int draw(Rng& rng, const CountRange& r) {
  if (r.min == r.max) return r.min;
  const int n = r.min + static_cast<int>(rng.uniform() * (r.max - r.min + 1));
  return std::min(n, r.max);
}

// Appends generated obstacles to the slots of one world.
class SlotWriter {
 public:
  SlotWriter(const LayoutSlots& slots, int first, int capacity)
      : slots_(slots), count_(first), capacity_(capacity) {}

  void add(ObstacleKind kind, double x, double y, double yaw, double radius, double length,
           double width, double height) {
    USV_ASSERT(count_ < capacity_, "SlotWriter: more obstacles than the generator's maxima");
    slots_.shapes[count_] = generated_shape(kind, radius, length, width, height);
    slots_.x[count_] = static_cast<Real>(x);
    slots_.y[count_] = static_cast<Real>(y);
    slots_.yaw[count_] = static_cast<Real>(kind == ObstacleKind::kReef ? yaw : 0.0);
    ++count_;
  }
  // One obstacle of `piece`'s sizes at (x, y).
  void add(Rng& rng, ObstacleKind kind, const PieceSpec& piece, double x, double y) {
    if (kind == ObstacleKind::kReef) {
      const double length = draw(rng, piece.length), width = draw(rng, piece.width);
      const double yaw = rng.uniform(-kPi, kPi);
      add(kind, x, y, yaw, 0, length, width, draw(rng, piece.height));
    } else {
      const double radius = draw(rng, piece.radius);
      add(kind, x, y, 0, radius, 0, 0, draw(rng, piece.height));
    }
  }
  int count() const { return count_; }

 private:
  const LayoutSlots& slots_;
  int count_;
  int capacity_;
};

}  // namespace usv::detail

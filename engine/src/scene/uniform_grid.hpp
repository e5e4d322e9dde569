#pragma once
// A uniform grid of items by their bounding boxes, in compressed rows (cell_start / items):
// the static scene's spatial index. A query visits the cells a square overlaps; an item spanning
// several cells is listed in each, and the caller removes repeats (SceneQuery's stamps).
// Chosen over FCL's dynamic AABB tree by measurement (docs/benchmarks.md#chart-scenes).

#include "usv/real.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::detail {

struct ItemBox {
  Real min_x, min_y, max_x, max_y;  // [m]
};

/// `Listing` is what a cell holds of an item: its index, or a copy of what queries read first,
/// so that a query reads the cells' runs and not the items scattered in memory.
template <class Listing>
class UniformGrid {
 public:
  UniformGrid() = default;
  /// Cells of side `cell` [m] over [0, width] x [0, height]; items outside are clamped to the
  /// border cells; listing(i, spans) is item i's entry, `spans` whether its box covers more
  /// than one cell (a query may then meet it twice).
  template <class MakeListing>
  UniformGrid(const std::vector<ItemBox>& boxes, double width, double height, Real cell,
              MakeListing&& listing)
      : cell_(cell),
        nx_(std::max(1, static_cast<int>(std::ceil(width / cell)))),
        ny_(std::max(1, static_cast<int>(std::ceil(height / cell)))) {
    cell_start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (int pass = 0; pass < 2; ++pass) {  // count, then fill
      std::vector<int> next(cell_start_.begin(), cell_start_.end() - 1);
      if (pass == 1) items_.resize(cell_start_.back());
      for (std::size_t i = 0; i < boxes.size(); ++i) {
        const ItemBox& b = boxes[i];
        const int i0 = column(b.min_x), i1 = column(b.max_x);
        const int j0 = row(b.min_y), j1 = row(b.max_y);
        for (int j = j0; j <= j1; ++j) {
          for (int c = i0; c <= i1; ++c) {
            const int index = j * nx_ + c;
            if (pass == 0) {
              ++cell_start_[index + 1];
            } else {
              items_[next[index]++] = listing(static_cast<int>(i), i0 != i1 || j0 != j1);
            }
          }
        }
      }
      if (pass == 0) {
        for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
      }
    }
  }

  /// Calls visit(listing) for every listing in the cells the rectangle [x0, x1] x [y0, y1]
  /// overlaps.
  template <class Visit>
  void visit(Real x0, Real y0, Real x1, Real y1, Visit&& visit) const {
    if (items_.empty()) return;
    const int i0 = column(x0), i1 = column(x1), j0 = row(y0), j1 = row(y1);
    for (int j = j0; j <= j1; ++j) {
      const Listing* first = items_.data() + cell_start_[j * nx_ + i0];
      const Listing* last = items_.data() + cell_start_[j * nx_ + i1 + 1];
      for (const Listing* it = first; it != last; ++it) visit(*it);
    }
  }

  /// The most listings a square of half-side `radius` [m] can visit (scratch capacity).
  int max_listings(Real radius) const {
    const int span = static_cast<int>(std::ceil(2 * radius / cell_)) + 1;
    int most = 0;
    for (int j = 0; j < ny_; ++j) {
      for (int i = 0; i < nx_; ++i) {
        int sum = 0;
        for (int b = j; b < std::min(ny_, j + span); ++b) {
          sum += cell_start_[b * nx_ + std::min(nx_, i + span)] - cell_start_[b * nx_ + i];
        }
        most = std::max(most, sum);
      }
    }
    return most;
  }

  Real cell() const { return cell_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t listings() const { return items_.size(); }

 private:
  int column(Real x) const {
    return std::clamp(static_cast<int>(std::floor(x / cell_)), 0, nx_ - 1);
  }
  int row(Real y) const { return std::clamp(static_cast<int>(std::floor(y / cell_)), 0, ny_ - 1); }

  Real cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<int> cell_start_;  // (nx ny + 1) first listing of each cell, row-major
  std::vector<Listing> items_;   // (listings) cell by cell
};

}  // namespace usv::detail

// The uncharted obstacles of one mission (usv/chart.hpp draw_uncharted).
#include "chart/placement.hpp"

#include "usv/chart.hpp"
#include "usv/real.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace usv {
namespace {

// Uniform over [count_min, count_max].
int draw_count(Rng& rng, const UnchartedPieceSpec& p) {
  const int span = p.count_max - p.count_min + 1;
  return p.count_min + std::min(span - 1, static_cast<int>(rng.uniform() * span));
}

// The largest enclosing radius [m] a drawn obstacle of `p` can have (a box's half-diagonal).
double largest_bound(const UnchartedPieceSpec& p, ChartKind kind) {
  if (p.count_max == 0) return 0;
  if (chart_shape(kind) == ChartShape::kBox) return 0.5 * std::hypot(p.size_max, p.width_max);
  return p.size_max;
}

// The obstacles drawn so far, by cell of a uniform grid. Two of them can only fail keeps_clear
// when their centres are closer than both bounds and the clearance, so with cells at least that
// wide a candidate is checked against the 3 x 3 cells around its own: the draw is linear in the
// count where a scan of every earlier draw made it quadratic (10^5 drums took minutes). The
// answer is keeps_clear's over all of them, so the draw is the same.
class DrawnCells {
 public:
  explicit DrawnCells(double cell) : cell_(cell) {}

  bool keeps_clear(const ChartObstacle& o, double clearance) const {
    const std::int64_t i = index(o.x), j = index(o.y);
    for (std::int64_t di = -1; di <= 1; ++di) {
      for (std::int64_t dj = -1; dj <= 1; ++dj) {
        const auto cell = cells_.find(key(i + di, j + dj));
        if (cell != cells_.end() && !detail::keeps_clear(o, cell->second, clearance)) {
          return false;
        }
      }
    }
    return true;
  }
  void add(const ChartObstacle& o) { cells_[key(index(o.x), index(o.y))].push_back(o); }

 private:
  std::int64_t index(double v) const { return static_cast<std::int64_t>(std::floor(v / cell_)); }
  // a chart side is at most 10^5 m and a cell at least 0.04 m: indices fit in 32 bits
  static std::int64_t key(std::int64_t i, std::int64_t j) { return (i << 32) ^ (j & 0xffffffff); }

  double cell_;
  std::unordered_map<std::int64_t, std::vector<ChartObstacle>> cells_;
};

}  // namespace

std::vector<ChartObstacle> draw_uncharted(const ChartSpec& chart, std::uint64_t seed,
                                          std::uint32_t mission) {
  std::vector<ChartObstacle> drawn;
  if (!chart.uncharted_random) return drawn;
  const UnchartedRandomSpec& u = *chart.uncharted_random;
  const struct {
    ChartKind kind;
    const UnchartedPieceSpec* piece;
  } kinds[] = {
      {ChartKind::kDrum, &u.drums}, {ChartKind::kBuoy, &u.buoys}, {ChartKind::kBoat, &u.boats}};
  // step 0 keys the counts; obstacle slot s (from 1) keys all attempts at that obstacle
  Rng counts(seed, mission, 0, 0, RngStream::kObstacles);
  double bound = 0;
  for (const auto& [kind, piece] : kinds) bound = std::max(bound, largest_bound(*piece, kind));
  // a file's smallest radius is 0.02 m, so only a draw of nothing has narrower cells
  DrawnCells cells(std::max(2 * bound + u.clearance, 0.04));
  std::uint32_t slot = 0;
  for (const auto& [kind, piece] : kinds) {
    const int count = draw_count(counts, *piece);
    for (int n = 0; n < count; ++n) {
      Rng rng(seed, mission, 0, ++slot, RngStream::kObstacles);
      for (int attempt = 0; attempt < u.attempts; ++attempt) {
        ChartObstacle o;
        o.kind = kind;
        o.charted = false;
        // every attempt takes the same five draws, whatever the kind
        const double size = rng.uniform(piece->size_min, piece->size_max);
        const double width = rng.uniform(piece->width_min, piece->width_max);
        o.height = rng.uniform(piece->height_min, piece->height_max);
        const double yaw = rng.uniform(-kPi, kPi);
        if (chart_shape(kind) == ChartShape::kBox) {
          o.length = size;
          o.width = width;
          o.yaw = yaw;
        } else {
          o.radius = size;
        }
        const double margin = detail::bound_radius(o);
        o.x = rng.uniform(margin, chart.width - margin);
        o.y = rng.uniform(margin, chart.height - margin);
        if (detail::keeps_clear(o, chart.obstacles, u.clearance) &&
            cells.keeps_clear(o, u.clearance)) {
          drawn.push_back(o);
          cells.add(o);
          break;
        }
      }
    }
  }
  return drawn;
}

}  // namespace usv

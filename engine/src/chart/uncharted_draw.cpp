// The uncharted obstacles of one mission (usv/chart.hpp draw_uncharted).
#include "chart/placement.hpp"

#include "usv/chart.hpp"
#include "usv/real.hpp"
#include "usv/rng.hpp"

#include <cmath>

namespace usv {
namespace {

// Uniform over [count_min, count_max].
int draw_count(Rng& rng, const UnchartedPieceSpec& p) {
  const int span = p.count_max - p.count_min + 1;
  return p.count_min + std::min(span - 1, static_cast<int>(rng.uniform() * span));
}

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
            detail::keeps_clear(o, drawn, u.clearance)) {
          drawn.push_back(o);
          break;
        }
      }
    }
  }
  return drawn;
}

}  // namespace usv

// Random charts of a given size and density (usv/chart_generator.hpp).
#include "chart/placement.hpp"

#include "usv/chart_generator.hpp"
#include "usv/error.hpp"
#include "usv/memory.hpp"
#include "usv/real.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace usv {
namespace {

// The mix of kinds, as shares of all obstacles: mostly buoys of every kind, as in a harbour
// approach; islands are capped by area below, since each covers hectares.
struct Share {
  ChartKind kind;
  double share;
};
constexpr Share kMix[] = {
    {ChartKind::kIsland, 0.01},  {ChartKind::kReef, 0.10},    {ChartKind::kPier, 0.02},
    {ChartKind::kPontoon, 0.04}, {ChartKind::kMooring, 0.35}, {ChartKind::kMarker, 0.18},
    {ChartKind::kBuoy, 0.30},
};
constexpr double kIslandsPerKm2 = 6;  // at most
constexpr int kAttempts = 32;         // placements tried per obstacle

ChartObstacle draw_shape(Rng& rng, ChartKind kind, double size) {
  ChartObstacle o;
  o.kind = kind;
  o.x = detail::centimetres(rng.uniform(0, size));
  o.y = detail::centimetres(rng.uniform(0, size));
  switch (kind) {
    case ChartKind::kIsland: {
      const double radius = rng.uniform(15, 60);
      // drawn before the polygon's own draws: a call's argument order is the compiler's choice
      const int vertices = 10 + static_cast<int>(rng.uniform() * 20);
      o.vertices = detail::star_polygon(rng, o.x, o.y, radius, vertices);
      o.height = detail::centimetres(rng.uniform(2, 15));
      const polygon::Point mean = polygon::vertex_mean(o.vertices);
      o.x = mean.x;
      o.y = mean.y;
      break;
    }
    case ChartKind::kReef:
      o.length = detail::centimetres(rng.uniform(2, 15));
      o.width = detail::centimetres(rng.uniform(1, 6));
      o.height = detail::centimetres(rng.uniform(0, 0.15));
      break;
    case ChartKind::kPier:
    case ChartKind::kPontoon:
      o.length =
          detail::centimetres(kind == ChartKind::kPier ? rng.uniform(15, 60) : rng.uniform(6, 20));
      o.width = detail::centimetres(rng.uniform(1.5, 3.5));
      o.height = kind == ChartKind::kPier ? 1.2 : 0.4;
      break;
    default:
      o.radius = detail::centimetres(rng.uniform(0.2, kind == ChartKind::kMooring ? 0.6 : 0.5));
      o.height = detail::centimetres(rng.uniform(0.3, 1.2));
      break;
  }
  if (chart_shape(kind) == ChartShape::kBox) o.yaw = std::round(rng.uniform(-180, 180)) * kPi / 180;
  return o;
}

// Inside the area with a metre to spare (the file reader's rule, with room for rounding).
bool inside(const ChartObstacle& o, double size) {
  const double r = detail::bound_radius(o) + 1.0;
  return o.x - r >= 0 && o.y - r >= 0 && o.x + r <= size && o.y + r <= size;
}

}  // namespace

ChartSpec generate_random_chart(const RandomChartSettings& s) {
  const auto check = [](double value, double lo, double hi, const char* name) {
    if (!(value >= lo && value <= hi)) {
      throw InputError(std::string(name) + ": value " + std::to_string(value) + " out of range [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
  };
  check(s.size, 1000, 1e5, "--size");
  check(s.density, 0, 1e5, "--density");
  check(s.uncharted_share, 0, 1, "--uncharted");
  check(s.spacing, 0, 100, "--spacing");
  ChartSpec c;
  c.name = "random-" + std::to_string(static_cast<long long>(s.size)) + "m-seed" +
           std::to_string(s.seed);
  c.width = c.height = s.size;
  const double km2 = s.size * s.size * 1e-6;
  const long long total = std::llround(s.density * km2);
  // refused before any is placed: push_back's doubling keeps up to twice the obstacles in the
  // vector's block, and the old block beside the new one while they move (3 x at the peak);
  // islands hold up to 30 vertices each
  char asked[96];
  std::snprintf(asked, sizeof asked, "--size %g m and --density %g per km^2", s.size, s.density);
  require_memory(
      MemoryRequest{asked, static_cast<std::uint64_t>(total), 3 * sizeof(ChartObstacle),
                    memory_product(static_cast<std::uint64_t>(std::llround(kIslandsPerKm2 * km2)),
                                   30 * sizeof(polygon::Point)),
                    "obstacles of the random chart"});
  // one key per obstacle slot: the slot's attempts draw in sequence from it
  std::uint32_t slot = 0;
  for (const Share& share : kMix) {
    long long count = std::llround(share.share * (1 - s.uncharted_share) * total);
    if (share.kind == ChartKind::kIsland)
      count = std::min(count, std::llround(kIslandsPerKm2 * km2));
    for (long long n = 0; n < count; ++n) {
      Rng rng(s.seed, 0, 0, slot++, RngStream::kObstacles);
      for (int attempt = 0; attempt < kAttempts; ++attempt) {
        const ChartObstacle o = draw_shape(rng, share.kind, s.size);
        if (inside(o, s.size) && detail::keeps_clear(o, c.obstacles, s.spacing)) {
          c.obstacles.push_back(o);
          break;
        }
      }
    }
  }
  // the uncharted share: drums, unlisted buoys and boats, placed the same way
  const long long uncharted = std::llround(s.uncharted_share * total);
  for (long long n = 0; n < uncharted; ++n) {
    Rng rng(s.seed, 1, 0, slot++, RngStream::kObstacles);
    const ChartKind kind = n % 3 == 0   ? ChartKind::kDrum
                           : n % 3 == 1 ? ChartKind::kBuoy
                                        : ChartKind::kBoat;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      ChartObstacle o =
          draw_shape(rng, kind == ChartKind::kBoat ? ChartKind::kPontoon : kind, s.size);
      o.kind = kind;
      o.charted = false;
      if (kind == ChartKind::kBoat) {
        o.length = detail::centimetres(rng.uniform(3, 8));
        o.width = detail::centimetres(rng.uniform(1.2, 2.8));
        o.height = 0.8;
      }
      if (inside(o, s.size) && detail::keeps_clear(o, c.obstacles, s.spacing)) {
        c.obstacles.push_back(o);
        break;
      }
    }
  }
  detail::sort_by_kind(c.obstacles);
  return c;
}

}  // namespace usv

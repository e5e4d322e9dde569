#include "scene/chart_draws.hpp"

#include <cmath>

namespace usv::detail {

int uncharted_capacity(const ChartSpec& chart) {
  if (!chart.uncharted_random) return 0;
  const UnchartedRandomSpec& u = *chart.uncharted_random;
  return u.drums.count_max + u.buoys.count_max + u.boats.count_max;
}

ObstacleShape drawn_footprint(const ChartObstacle& o) {
  ObstacleShape f{};
  f.height = static_cast<Real>(o.height);
  if (chart_shape(o.kind) == ChartShape::kBox) {
    f.kind = ObstacleKind::kReef;
    f.half_length = static_cast<Real>(0.5 * o.length);
    f.half_width = static_cast<Real>(0.5 * o.width);
    f.bound_radius = static_cast<Real>(0.5 * std::hypot(o.length, o.width));
  } else {
    f.kind = o.kind == ChartKind::kDrum ? ObstacleKind::kDrum : ObstacleKind::kBuoy;
    f.radius = static_cast<Real>(o.radius);
    f.bound_radius = f.radius;
  }
  return f;
}

ChartDraws draw_chart_worlds(const ChartSpec& chart, std::uint64_t seed,
                             const std::vector<std::uint32_t>& keys) {
  ChartDraws d;
  d.capacity = uncharted_capacity(chart);
  const std::size_t n = keys.size(), slots = n * static_cast<std::size_t>(d.capacity);
  d.shapes.assign(slots, ObstacleShape{});
  d.x.assign(slots, 0), d.y.assign(slots, 0), d.yaw.assign(slots, 0);
  d.chart_kind.assign(slots, 0);
  d.count.assign(n, 0), d.statics.assign(n, 0);
  if (d.capacity == 0) return d;
  for (std::size_t w = 0; w < n; ++w) {
    const std::vector<ChartObstacle> drawn = draw_uncharted(chart, seed, keys[w]);
    std::size_t slot = w * d.capacity;
    for (const bool drums : {false, true}) {  // the drums last, where they drift
      for (const ChartObstacle& o : drawn) {
        if ((o.kind == ChartKind::kDrum) != drums) continue;
        d.shapes[slot] = drawn_footprint(o);
        d.x[slot] = static_cast<Real>(o.x), d.y[slot] = static_cast<Real>(o.y);
        d.yaw[slot] = static_cast<Real>(chart_shape(o.kind) == ChartShape::kBox ? o.yaw : 0.0);
        d.chart_kind[slot] = static_cast<std::int8_t>(o.kind);
        ++slot;
      }
      if (!drums) d.statics[w] = static_cast<std::int32_t>(slot - w * d.capacity);
    }
    d.count[w] = static_cast<std::int32_t>(slot - w * d.capacity);
  }
  return d;
}

}  // namespace usv::detail

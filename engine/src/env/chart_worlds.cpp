// Worlds on a chart (usv/chart_scenario.hpp): an episode's own obstacles (the world's
// [uncharted_random] set) and its start, and the chart's drums, which sleep at their charted
// places until a boat comes within the wake radius and then drift in the world's slots, so a
// step pays for the drums near its boat only (docs/environment.md#chart-scenes).
#include "env/env_impl.hpp"
#include "scene/scene_episode.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv {

void BatchEnv::Impl::begin_chart_episode(int w, std::uint32_t episode, Scratch& s,
                                         detail::EpisodeStart& e) {
  const detail::ChartDraws& d = env.chart_draws;
  const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
  const std::size_t from = static_cast<std::size_t>(w) * d.capacity;
  const int n = d.capacity > 0 ? d.count[w] : 0;
  for (int i = 0; i < n; ++i) {
    obstacle_shape[o + i] = d.shapes[from + i];
    obstacle_x[o + i] = d.x[from + i], obstacle_y[o + i] = d.y[from + i];
    obstacle_yaw[o + i] = d.yaw[from + i];
    obstacle_chart[o + i] = -1;
    obstacle_chart_kind[o + i] = d.chart_kind[from + i];
  }
  obstacle_count[w] = n;
  drum_first[w] = d.capacity > 0 ? d.statics[w] : 0;
  drum_count[w] = n - drum_first[w];
  std::fill_n(drum_awake.data() + static_cast<std::size_t>(w) * env.dims.drum_words,
              env.dims.drum_words, std::uint64_t{0});
  wake_x[w] = wake_y[w] = std::numeric_limits<Real>::infinity();  // check at the start
  near_x[w] = near_y[w] = std::numeric_limits<Real>::infinity();  // and gather
  if (config.world_mission.empty()) {
    e = detail::draw_scene_start(env.resets, *env.scene, obstacles_of(w), env.scene_fallback,
                                 env.seed, state.world_key[w], episode, s.query);
  }
}

void BatchEnv::Impl::wake_drums(int w) {
  const detail::StaticScene& scene = *env.scene;
  if (scene.drums.empty()) return;
  const int stride = env.dims.num_obstacles;
  const std::size_t o = static_cast<std::size_t>(w) * stride;
  std::uint64_t* awake = drum_awake.data() + static_cast<std::size_t>(w) * env.dims.drum_words;
  // checked once the hull has gone wake_stride from the last check, over the wake radius plus
  // that stride: no drum comes within the wake radius unseen, and most steps skip the grid
  const Real x = state.hull_x[w], y = state.hull_y[w];
  const Real moved_x = x - wake_x[w], moved_y = y - wake_y[w];
  if (moved_x * moved_x + moved_y * moved_y < env.wake_stride * env.wake_stride) return;
  wake_x[w] = x, wake_y[w] = y;
  const Real r = env.wake_radius + env.wake_stride;
  scene.drum_grid.visit(x - r, y - r, x + r, y + r, [&](int i) {
    if ((awake[i / 64] >> (i % 64)) & 1u) return;  // woken already (or listed in two cells)
    const detail::SceneDrum& drum = scene.drums[i];
    if (std::hypot(drum.x - x, drum.y - y) - drum.footprint.radius > r) return;
    int slot = obstacle_count[w];
    if (slot == stride) {
      // full: the woken drum farthest beyond twice the wake radius leaves the world (it has
      // drifted out of reach); none that far, and this one sleeps until a slot frees
      int farthest = -1;
      Real best = 2 * r;
      for (int j = drum_first[w]; j < obstacle_count[w]; ++j) {
        if (obstacle_chart[o + j] < 0) continue;
        const Real gap = std::hypot(obstacle_x[o + j] - x, obstacle_y[o + j] - y);
        if (gap > best) best = gap, farthest = j;
      }
      if (farthest < 0) return;
      const std::size_t last = o + stride - 1, to = o + farthest;
      obstacle_shape[to] = obstacle_shape[last];
      obstacle_x[to] = obstacle_x[last], obstacle_y[to] = obstacle_y[last];
      obstacle_yaw[to] = obstacle_yaw[last];
      obstacle_vx[to] = obstacle_vx[last], obstacle_vy[to] = obstacle_vy[last];
      obstacle_chart[to] = obstacle_chart[last];
      obstacle_chart_kind[to] = obstacle_chart_kind[last];
      slot = stride - 1;
      --drum_count[w];
      --obstacle_count[w];
    }
    awake[i / 64] |= std::uint64_t{1} << (i % 64);
    const std::size_t to = o + slot;
    obstacle_shape[to] = drum.footprint;
    obstacle_x[to] = drum.x, obstacle_y[to] = drum.y, obstacle_yaw[to] = 0;
    obstacle_vx[to] = 0, obstacle_vy[to] = 0;
    obstacle_chart[to] = drum.chart_index;
    obstacle_chart_kind[to] = static_cast<std::int8_t>(ChartKind::kDrum);
    ++drum_count[w];
    ++obstacle_count[w];
  });
}

}  // namespace usv

#include "scene/scene_episode.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {
namespace {

constexpr int kAttempts = 256;

bool clear_at(const StaticScene& scene, const ObstacleView& slots, Real x, Real y, Real gap,
              SceneQuery& query) {
  for (int i = 0; i < slots.count; ++i) {
    if (footprint_gap(slots.shapes[i], slots.x[i], slots.y[i], slots.yaw[i], x, y) < gap) {
      return false;
    }
  }
  return scene_gap(scene, x, y, gap, query) >= gap;
}

bool draw_pair(const ResetRules& rules, const StaticScene& scene, const ObstacleView& slots,
               Rng& rng, SceneQuery& query, EpisodeStart& out) {
  const EpisodeSpec& e = rules.episode;
  const double m = e.margin, w = rules.arena_width, h = rules.arena_height;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    // the same four draws every attempt
    out.start_x = static_cast<Real>(rng.uniform(m, w - m));
    out.start_y = static_cast<Real>(rng.uniform(m, h - m));
    out.start_heading = static_cast<Real>(rng.uniform(-kPi, kPi));
    const double distance = rng.uniform(e.min_goal_distance, e.max_goal_distance);
    const double bearing = rng.uniform(-kPi, kPi);
    out.goal_x = static_cast<Real>(out.start_x + distance * std::cos(bearing));
    out.goal_y = static_cast<Real>(out.start_y + distance * std::sin(bearing));
    if (out.goal_x < m || out.goal_x > w - m || out.goal_y < m || out.goal_y > h - m) continue;
    if (!clear_at(scene, slots, out.start_x, out.start_y,
                  static_cast<Real>(e.clearance + rules.half_hull), query) ||
        !clear_at(scene, slots, out.goal_x, out.goal_y, static_cast<Real>(e.clearance), query)) {
      continue;
    }
    out.fallback = false;
    return true;
  }
  return false;
}

}  // namespace

EpisodeStart draw_scene_start(const ResetRules& rules, const StaticScene& scene,
                              const ObstacleView& slots, const EpisodeStart& fallback,
                              std::uint64_t seed, std::uint32_t world, std::uint32_t episode,
                              SceneQuery& query) {
  EpisodeStart out{};
  Rng rng(seed, world, episode, 0, RngStream::kGoal);
  if (draw_pair(rules, scene, slots, rng, query, out)) return out;
  out = fallback;
  out.fallback = true;
  return out;
}

EpisodeStart find_scene_fallback(const ResetRules& rules, const StaticScene& scene) {
  SceneQuery query = make_scene_query(scene);
  const ObstacleView none{nullptr, nullptr, nullptr, nullptr, 0};
  EpisodeStart out{};
  for (std::uint32_t draw = 0; draw < 64; ++draw) {
    Rng rng(0x5eed, draw, 0, 0, RngStream::kGoal);
    if (draw_pair(rules, scene, none, rng, query, out)) return out;
  }
  throw InputError(rules.source +
                   ": chart: no start and goal keep episode.clearance from the chart's "
                   "obstacles at the episode's goal distances in 16384 draws");
}

}  // namespace usv::detail

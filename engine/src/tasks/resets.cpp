#include "tasks/resets.hpp"

#include "usv/error.hpp"
#include "usv/fast_math.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::detail {

ResetRules compile_reset_rules(const ScenarioSpec& scenario) {
  ResetRules r;
  r.episode = scenario.episode;
  r.arena_width = scenario.arena_width;
  r.arena_height = scenario.arena_height;
  r.half_hull = 0.5 * scenario.vessel.hull.length;
  r.path_clearance = passage_clearance(scenario);
  r.goal_radius = scenario.reward.goal_radius;
  r.source = scenario.source;
  return r;
}

double passage_clearance(const ScenarioSpec& scenario) {
  const double half_beam = 0.5 * scenario.vessel.hull.beam;
  if (scenario.episode.collision != CollisionRule::kHullOrLidar) return half_beam;
  return std::max(half_beam, scenario.reward.collision_range);
}

namespace {
constexpr int kAttempts = 256;
bool clear_of(const ObstacleView& layout, Real px, Real py, Real gap);
}  // namespace

bool draw_start_goal(const ResetRules& rules, double w, double h, const ObstacleView& layout,
                     Rng& rng, EpisodeStart& out) {
  const EpisodeSpec& e = rules.episode;
  const double m = e.margin;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (e.start == StartRule::kFixed) {
      out.start_x = static_cast<Real>(e.start_x);
      out.start_y = static_cast<Real>(e.start_y);
      out.start_heading = static_cast<Real>(e.start_heading);
    } else {
      out.start_x = static_cast<Real>(rng.uniform(m, w - m));
      out.start_y = static_cast<Real>(rng.uniform(m, h - m));
      out.start_heading = static_cast<Real>(rng.uniform(-kPi, kPi));
    }
    out.goal_x = static_cast<Real>(rng.uniform(m, w - m));
    out.goal_y = static_cast<Real>(rng.uniform(m, h - m));
    const double distance = std::hypot(out.goal_x - out.start_x, out.goal_y - out.start_y);
    if (distance < e.min_goal_distance || distance > e.max_goal_distance) continue;
    if (!start_goal_clear(rules, layout, out)) continue;
    if (e.face_goal) {
      out.start_heading =
          static_cast<Real>(std::atan2(out.goal_y - out.start_y, out.goal_x - out.start_x));
    }
    return true;
  }
  return false;
}

bool start_goal_clear(const ResetRules& rules, const ObstacleView& layout,
                      const EpisodeStart& start) {
  const double clearance = rules.episode.clearance;
  return clear_of(layout, start.start_x, start.start_y,
                  static_cast<Real>(clearance + rules.half_hull)) &&
         clear_of(layout, start.goal_x, start.goal_y, static_cast<Real>(clearance));
}

namespace {

bool clear_of(const ObstacleView& layout, Real px, Real py, Real gap) {
  for (int i = 0; i < layout.count; ++i) {
    if (footprint_gap(layout.shapes[i], layout.x[i], layout.y[i], layout.yaw[i], px, py) < gap) {
      return false;
    }
  }
  return true;
}

bool clear_of(const ResetContext& c, const Real* x, const Real* y, const Real* yaw, Real px,
              Real py, Real gap) {
  return clear_of(ObstacleView{c.shapes, x, y, yaw, c.num_obstacles}, px, py, gap);
}

// One draw of start and goal for a given layout; false if none fits within kAttempts.
bool draw_pair(const ResetContext& c, Rng& rng, const Real* x, const Real* y, const Real* yaw,
               EpisodeStart& out) {
  return draw_start_goal(c.rules, c.rules.arena_width, c.rules.arena_height,
                         ObstacleView{c.shapes, x, y, yaw, c.num_obstacles}, rng, out);
}

}  // namespace

EpisodeStart sample_episode(const ResetContext& c, std::uint64_t seed, std::uint32_t world,
                            std::uint32_t episode, Real* x, Real* y, Real* yaw) {
  const double jitter = c.rules.episode.obstacle_jitter;
  Rng layout(seed, world, episode, 0, RngStream::kObstacles);
  for (int i = 0; i < c.num_obstacles; ++i) {
    x[i] = c.base_x[i] + static_cast<Real>(jitter > 0 ? layout.uniform(-jitter, jitter) : 0.0);
    y[i] = c.base_y[i] + static_cast<Real>(jitter > 0 ? layout.uniform(-jitter, jitter) : 0.0);
    yaw[i] = c.base_yaw[i];
  }
  EpisodeStart out{};
  Rng rng(seed, world, episode, 0, RngStream::kGoal);
  if (draw_pair(c, rng, x, y, yaw, out)) return out;
  // the file's own layout, with a deterministic second stream
  std::copy_n(c.base_x, c.num_obstacles, x);
  std::copy_n(c.base_y, c.num_obstacles, y);
  Rng retry(seed, world, episode, 1, RngStream::kGoal);
  if (!draw_pair(c, retry, x, y, yaw, out)) out = c.fallback;
  out.fallback = true;
  return out;
}

Feasibility reset_feasibility(const ResetContext& c, double speed, double action_period,
                              int samples, std::uint64_t seed) {
  Feasibility f;
  const double cell = 0.1;
  const int nx = static_cast<int>(std::ceil(c.rules.arena_width / cell));
  const int ny = static_cast<int>(std::ceil(c.rules.arena_height / cell));
  std::vector<Real> x(c.num_obstacles), y(c.num_obstacles), yaw(c.num_obstacles);
  const double reach = speed * action_period * c.rules.episode.max_steps;
  std::vector<float> free(static_cast<std::size_t>(nx) * ny);
  std::vector<double> cost;
  int feasible = 0, fallbacks = 0, detoured = 0;
  double detour = 0;
  for (int s = 0; s < samples; ++s) {
    const EpisodeStart e =
        sample_episode(c, seed, static_cast<std::uint32_t>(s), 1, x.data(), y.data(), yaw.data());
    fallbacks += e.fallback;
    // 1 where the hull's half beam clears every footprint, 0 where blocked
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const Real px = static_cast<Real>((i + 0.5) * cell),
                   py = static_cast<Real>((j + 0.5) * cell);
        free[j * nx + i] = clear_of(c, x.data(), y.data(), yaw.data(), px, py,
                                    static_cast<Real>(c.rules.path_clearance))
                               ? 1.0f
                               : 0.0f;
      }
    }
    const auto index = [&](Real v, int n) {
      return std::clamp(static_cast<int>(v / cell), 0, n - 1);
    };
    // the start's own cell is never tested: only the cells a path enters
    const int start = index(e.start_y, ny) * nx + index(e.start_x, nx);
    free[start] = 1.0f;
    const double reached = geometry::grid_search<double>(
        free, nx, ny, cell, 8, start, index(e.goal_y, ny) * nx + index(e.goal_x, nx), cost);
    const double path = std::isfinite(reached) ? reached : -1.0;
    const double straight = std::hypot(e.goal_x - e.start_x, e.goal_y - e.start_y);
    if (path >= 0 && path - c.rules.goal_radius <= reach) ++feasible;
    if (path >= 0) detour += path / std::max(straight, 1e-9);
    detoured += path > kDetoured * straight;
  }
  f.feasible_fraction = static_cast<double>(feasible) / samples;
  f.mean_detour = detour / samples;
  f.detoured_fraction = static_cast<double>(detoured) / samples;
  f.fallback_fraction = static_cast<double>(fallbacks) / samples;
  return f;
}

}  // namespace usv::detail

namespace usv::detail {

EpisodeStart find_fallback(const ResetContext& c) {
  EpisodeStart out{};
  for (std::uint32_t draw = 0; draw < 64; ++draw) {
    Rng rng(0x5eed, draw, 0, 0, RngStream::kGoal);
    if (draw_pair(c, rng, c.base_x, c.base_y, c.base_yaw, out)) return out;
  }
  throw InputError(c.rules.source +
                   ": episode: no start and goal satisfy clearance_m, margin_m and the goal "
                   "distance range in this arena (16384 draws)");
}

}  // namespace usv::detail

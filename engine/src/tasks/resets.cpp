#include "tasks/resets.hpp"

#include "util/fast_math.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <vector>

namespace usv::detail {

Real footprint_gap(const ObstacleShape& shape, Real ox, Real oy, Real yaw, Real x, Real y) {
  const Real dx = x - ox, dy = y - oy;
  if (shape.kind != ObstacleKind::kReef) return std::sqrt(dx * dx + dy * dy) - shape.radius;
  const Real c = std::cos(yaw), s = std::sin(yaw);
  const Real lx = std::fabs(c * dx + s * dy) - shape.half_length;
  const Real ly = std::fabs(-s * dx + c * dy) - shape.half_width;
  const Real outside = std::hypot(std::max(lx, Real(0)), std::max(ly, Real(0)));
  return outside > 0 ? outside : std::max(lx, ly);
}

namespace {

constexpr int kAttempts = 256;

bool clear_of(const ResetContext& c, const Real* x, const Real* y, const Real* yaw, Real px,
              Real py, Real gap) {
  for (int i = 0; i < c.num_obstacles; ++i) {
    if (footprint_gap(c.shapes[i], x[i], y[i], yaw[i], px, py) < gap) return false;
  }
  return true;
}

// One draw of start and goal for a given layout; false if none fits within kAttempts.
bool draw_pair(const ResetContext& c, Rng& rng, const Real* x, const Real* y, const Real* yaw,
               EpisodeStart& out) {
  const EpisodeSpec& e = c.scenario.episode;
  const double half_hull = 0.5 * c.scenario.vessel.hull.length;
  const double w = c.scenario.arena_width, h = c.scenario.arena_height, m = e.margin;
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
    if (!clear_of(c, x, y, yaw, out.start_x, out.start_y,
                  static_cast<Real>(e.clearance + half_hull))) {
      continue;
    }
    if (!clear_of(c, x, y, yaw, out.goal_x, out.goal_y, static_cast<Real>(e.clearance))) continue;
    return true;
  }
  return false;
}

}  // namespace

EpisodeStart sample_episode(const ResetContext& c, std::uint64_t seed, std::uint32_t world,
                            std::uint32_t episode, Real* x, Real* y, Real* yaw) {
  const double jitter = c.scenario.episode.obstacle_jitter;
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

namespace {

// Shortest 8-connected path on a grid of free cells, Dijkstra; -1 if unreachable.
double grid_path(const std::vector<std::uint8_t>& free, int nx, int ny, double cell, int sx, int sy,
                 int gx, int gy) {
  std::vector<double> cost(free.size(), 1e300);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  const int start = sy * nx + sx, goal = gy * nx + gx;
  cost[start] = 0;
  open.push({0, start});
  while (!open.empty()) {
    const auto [d, index] = open.top();
    open.pop();
    if (index == goal) return d;
    if (d > cost[index]) continue;
    const int cx = index % nx, cy = index / nx;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cx + dx, y = cy + dy;
        if ((dx == 0 && dy == 0) || x < 0 || y < 0 || x >= nx || y >= ny) continue;
        if (!free[y * nx + x]) continue;
        const double step = cell * ((dx != 0 && dy != 0) ? std::sqrt(2.0) : 1.0);
        if (d + step < cost[y * nx + x]) {
          cost[y * nx + x] = d + step;
          open.push({d + step, y * nx + x});
        }
      }
    }
  }
  return -1;
}

}  // namespace

Feasibility reset_feasibility(const ResetContext& c, double speed, double action_period,
                              int samples, std::uint64_t seed) {
  Feasibility f;
  const double cell = 0.1;
  const int nx = static_cast<int>(std::ceil(c.scenario.arena_width / cell));
  const int ny = static_cast<int>(std::ceil(c.scenario.arena_height / cell));
  std::vector<Real> x(c.num_obstacles), y(c.num_obstacles), yaw(c.num_obstacles);
  const double reach = speed * action_period * c.scenario.episode.max_steps;
  int feasible = 0, fallbacks = 0;
  double detour = 0;
  for (int s = 0; s < samples; ++s) {
    const EpisodeStart e =
        sample_episode(c, seed, static_cast<std::uint32_t>(s), 1, x.data(), y.data(), yaw.data());
    fallbacks += e.fallback;
    std::vector<std::uint8_t> free(static_cast<std::size_t>(nx) * ny, 1);
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        const Real px = static_cast<Real>((i + 0.5) * cell),
                   py = static_cast<Real>((j + 0.5) * cell);
        free[j * nx + i] = clear_of(c, x.data(), y.data(), yaw.data(), px, py,
                                    static_cast<Real>(0.5 * c.scenario.vessel.hull.beam));
      }
    }
    const auto index = [&](Real v, int n) {
      return std::clamp(static_cast<int>(v / cell), 0, n - 1);
    };
    const double path = grid_path(free, nx, ny, cell, index(e.start_x, nx), index(e.start_y, ny),
                                  index(e.goal_x, nx), index(e.goal_y, ny));
    const double straight = std::hypot(e.goal_x - e.start_x, e.goal_y - e.start_y);
    if (path >= 0 && path - c.scenario.reward.goal_radius <= reach) ++feasible;
    if (path >= 0) detour += path / std::max(straight, 1e-9);
  }
  f.feasible_fraction = static_cast<double>(feasible) / samples;
  f.mean_detour = detour / samples;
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
  throw InputError(c.scenario.source +
                   ": episode: no start and goal satisfy clearance_m, margin_m and the goal "
                   "distance range in this arena (16384 draws)");
}

}  // namespace usv::detail

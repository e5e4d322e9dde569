// Analysis helpers of an env, outside the step: the lidar's beams for viewers, the reachability
// of the reset distribution, and the rings' reach.
#include "env/env_impl.hpp"
#include "scene/scene_lidar.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>

namespace usv {

int BatchEnv::num_beams() const { return impl_->env.lidar.beams; }

std::vector<float> BatchEnv::beam_angles() const {
  const detail::LidarModel& l = impl_->env.lidar;
  std::vector<float> angles(l.beams);
  for (int b = 0; b < l.beams; ++b) angles[b] = static_cast<float>(l.first_angle + b * l.spacing);
  return angles;
}

void BatchEnv::cast_beams(int world, float* ranges) const {
  const Impl& m = *impl_;
  const Real x = m.state.hull_x[world], y = m.state.hull_y[world], psi = m.state.hull_psi[world];
  detail::LidarScan scan =
      detail::make_scan(m.env.lidar, m.env.scene ? m.env.scene->max_candidates : 0);
  detail::cast_lidar(m.env.lidar, m.obstacles_of(world), x, y, psi, scan);
  if (m.env.scene) {
    detail::SceneQuery query = detail::make_scene_query(*m.env.scene);
    detail::cast_scene(m.env.lidar, *m.env.scene, x, y, psi, query, scan);
  }
  std::copy(scan.ranges.begin(), scan.ranges.end(), ranges);
}

namespace {

ObstacleSpec obstacle_spec(const detail::ObstacleShape& shape, Real x, Real y, Real yaw) {
  ObstacleSpec o;
  o.kind = shape.kind;
  o.x = x, o.y = y, o.yaw = yaw;
  o.radius = shape.radius;
  o.length = 2.0 * shape.half_length;
  o.width = 2.0 * shape.half_width;
  o.height = shape.height;
  return o;
}

// Slot arrays of one world for draws outside the env's state.
struct LocalSlots {
  explicit LocalSlots(int capacity) : shapes(capacity), x(capacity), y(capacity), yaw(capacity) {}
  detail::LayoutSlots view() { return {shapes.data(), x.data(), y.data(), yaw.data()}; }
  std::vector<detail::ObstacleShape> shapes;
  std::vector<Real> x, y, yaw;
};

}  // namespace

BatchEnv::WorldLayout BatchEnv::layout(int w) const {
  const Impl& m = *impl_;
  const std::size_t o = static_cast<std::size_t>(w) * m.env.dims.num_obstacles;
  WorldLayout l;
  l.arena_width = m.env.generator ? m.arena_width[w] : m.scenario.arena_width;
  l.arena_height = m.env.generator ? m.arena_height[w] : m.scenario.arena_height;
  for (int i = 0; i < m.obstacle_count[w]; ++i) {
    l.obstacles.push_back(obstacle_spec(m.obstacle_shape[o + i], m.obstacle_x[o + i],
                                        m.obstacle_y[o + i], m.obstacle_yaw[o + i]));
  }
  l.goal_x = m.goal_x[w];
  l.goal_y = m.goal_y[w];
  l.attempts = m.layout_attempts[w];
  return l;
}

namespace {

void refuse_chart(const BatchEnv& env, const char* what) {
  if (env.scenario().chart) {
    throw InputError(env.scenario().source + ": " + what +
                     " draws a scenario's own layouts; on a chart the layout is the chart's "
                     "(usv chart check)");
  }
}

}  // namespace

BatchEnv::WorldLayout BatchEnv::draw_layout(std::uint32_t world_key, std::uint32_t episode) const {
  refuse_chart(*this, "draw_layout");
  const Impl& m = *impl_;
  WorldLayout l;
  LocalSlots slots(m.env.dims.num_obstacles);
  detail::EpisodeStart e{};
  int count = m.env.dims.num_fixed;
  if (m.env.generator) {
    const detail::GeneratorModel& g = *m.env.generator;
    detail::FeasibilityGrid grid;
    grid.reserve(g.max_width, g.max_height);
    const detail::DrawnLayout d = detail::draw_layout(g, m.reset_context(), m.env.seed, world_key,
                                                      episode, slots.view(), grid);
    const detail::WorldWater water = detail::draw_water(g, m.env.seed, world_key, episode);
    e = d.start;
    count = d.count;
    l.arena_width = d.arena_width, l.arena_height = d.arena_height;
    l.attempts = d.attempts;
    l.wave_level = water.wave_level;
    l.current_speed = std::hypot(water.current_x, water.current_y);
    l.wind_speed = std::hypot(water.wind_x, water.wind_y);
    l.noise_variance = static_cast<double>(water.noise_sigma) * water.noise_sigma;
  } else {
    std::copy(m.env.shapes.begin(), m.env.shapes.end(), slots.shapes.begin());
    e = detail::sample_episode(m.reset_context(), m.env.seed, world_key, episode, slots.x.data(),
                               slots.y.data(), slots.yaw.data());
    l.arena_width = m.scenario.arena_width, l.arena_height = m.scenario.arena_height;
  }
  for (int i = 0; i < count; ++i) {
    l.obstacles.push_back(obstacle_spec(slots.shapes[i], slots.x[i], slots.y[i], slots.yaw[i]));
  }
  l.start_x = e.start_x, l.start_y = e.start_y, l.goal_x = e.goal_x, l.goal_y = e.goal_y;
  l.fallback = e.fallback;
  return l;
}

BatchEnv::ResetFeasibility BatchEnv::reset_feasibility(double speed, int samples) const {
  refuse_chart(*this, "reset_feasibility");
  const Impl& m = *impl_;
  if (m.env.generator) {
    // the reset's own rule decides; this counts how often it redraws or falls back
    const detail::GeneratorModel& g = *m.env.generator;
    detail::FeasibilityGrid grid;
    grid.reserve(g.max_width, g.max_height);
    LocalSlots slots(m.env.dims.num_obstacles);
    long long attempts = 0;
    int redrawn = 0, fallbacks = 0, detoured = 0;
    double detour = 0, obstacles = 0;
    for (int s = 0; s < samples; ++s) {
      const detail::DrawnLayout d = detail::draw_layout(
          g, m.reset_context(), m.env.seed, static_cast<std::uint32_t>(s), 1, slots.view(), grid);
      attempts += d.attempts;
      obstacles += d.count;
      redrawn += d.attempts > 1 || d.start.fallback;
      fallbacks += d.start.fallback;
      const detail::ObstacleView view{slots.shapes.data(), slots.x.data(), slots.y.data(),
                                      slots.yaw.data(), d.count};
      const detail::EpisodeStart& e = d.start;
      const double path = grid.shortest_path(view, d.arena_width, d.arena_height, g.inflate,
                                             e.start_x, e.start_y, e.goal_x, e.goal_y, 1e9);
      const double straight = std::hypot(e.goal_x - e.start_x, e.goal_y - e.start_y);
      if (path >= 0) detour += path / std::max(straight, 1e-9);
      detoured += path > detail::kDetoured * straight;
    }
    ResetFeasibility f;
    f.feasible = static_cast<double>(samples - fallbacks) / static_cast<double>(attempts);
    f.mean_detour = detour / samples;
    f.detoured = static_cast<double>(detoured) / samples;
    f.fallback = static_cast<double>(fallbacks) / samples;
    f.redrawn = static_cast<double>(redrawn) / samples;
    f.mean_attempts = static_cast<double>(attempts) / samples;
    f.mean_obstacles = obstacles / samples;
    return f;
  }
  const detail::Feasibility f = detail::reset_feasibility(
      m.reset_context(), speed, m.env.spec.action_period, samples, m.env.seed);
  ResetFeasibility out;
  out.feasible = f.feasible_fraction;
  out.mean_detour = f.mean_detour;
  out.detoured = f.detoured_fraction;
  out.fallback = f.fallback_fraction;
  out.mean_obstacles = static_cast<double>(m.env.dims.num_fixed);
  return out;
}

std::vector<float> BatchEnv::ring_reach() const { return impl_->env.spec.ring_reach; }

}  // namespace usv

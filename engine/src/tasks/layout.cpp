#include "tasks/layout.hpp"

#include "collision/shapes.hpp"
#include "tasks/layout_structures.hpp"
#include "tasks/layout_writer.hpp"

#include "usv/assert.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {
namespace {

// The cruise speed of the reachability rule: the one `usv scenario check` reports with.
constexpr double kCruiseSpeed = 1.0;  // [m/s]

void add_pieces(Rng& rng, SlotWriter& out, ObstacleKind kind, const PieceSpec& p, double w,
                double h) {
  const int n = draw(rng, p.count);
  for (int k = 0; k < n; ++k) {
    const double x = rng.uniform(0.0, w), y = rng.uniform(0.0, h);
    out.add(rng, kind, p, x, y);
  }
}

// One line of `l`'s buoys centred on (cx, cy) along `angle` [rad], with its gaps.
void lay_line(Rng& rng, SlotWriter& out, const LineSpec& l, double cx, double cy, double angle) {
  const int buoys = draw(rng, l.buoys), gaps = draw(rng, l.gaps);
  const double spacing = draw(rng, l.spacing), radius = draw(rng, l.radius);
  const double height = draw(rng, l.height);
  const double half = 0.5 * (buoys - 1) * spacing;
  double gap_centre[16], gap_half[16];
  for (int g = 0; g < gaps; ++g) {
    gap_centre[g] = rng.uniform(-half, half);
    gap_half[g] = 0.5 * draw(rng, l.gap);
  }
  const double c = std::cos(angle), s = std::sin(angle);
  for (int b = 0; b < buoys; ++b) {
    const double t = -half + b * spacing;
    bool in_gap = false;
    for (int g = 0; g < gaps; ++g) in_gap |= std::fabs(t - gap_centre[g]) < gap_half[g];
    if (!in_gap) out.add(ObstacleKind::kBuoy, cx + t * c, cy + t * s, 0, radius, 0, 0, height);
  }
}

void add_lines(Rng& rng, SlotWriter& out, const LineSpec& l, double w, double h) {
  const int lines = draw(rng, l.count);
  for (int k = 0; k < lines; ++k) {
    const double cx = rng.uniform(0.0, w), cy = rng.uniform(0.0, h);
    const double angle = rng.uniform(0.0, kPi);
    lay_line(rng, out, l, cx, cy, angle);
  }
}

void add_barriers(Rng& rng, SlotWriter& out, const BarrierSpec& b, const EpisodeStart& e) {
  const int lines = draw(rng, b.line.count);
  const double dx = e.goal_x - e.start_x, dy = e.goal_y - e.start_y;
  const double square = std::atan2(dy, dx) + 0.5 * kPi;
  for (int k = 0; k < lines; ++k) {
    const double at = draw(rng, b.at);
    const double angle = square + (b.skew > 0 ? rng.uniform(-b.skew, b.skew) : 0.0);
    lay_line(rng, out, b.line, e.start_x + at * dx, e.start_y + at * dy, angle);
  }
}

void add_groups(Rng& rng, SlotWriter& out, ObstacleKind kind, const GroupSpec& g, double w,
                double h) {
  const int groups = draw(rng, g.count);
  for (int k = 0; k < groups; ++k) {
    const double cx = rng.uniform(0.0, w), cy = rng.uniform(0.0, h);
    const double spread = draw(rng, g.spread);
    const int members = draw(rng, g.members);
    for (int m = 0; m < members; ++m) {
      // uniform over the disc
      const double r = spread * std::sqrt(rng.uniform()), a = rng.uniform(-kPi, kPi);
      out.add(rng, kind, g.piece, cx + r * std::cos(a), cy + r * std::sin(a));
    }
  }
}

}  // namespace

ObstacleShape generated_shape(ObstacleKind kind, double radius, double length, double width,
                              double height) {
  ObstacleShape s{};
  s.kind = kind;
  // the top of the 3D shape above the water, as lidar_shape reads it back from FCL
  const double vertical = height + kObstacleDepth, centre_z = 0.5 * (height - kObstacleDepth);
  s.height = static_cast<Real>(centre_z + 0.5 * vertical);
  if (kind == ObstacleKind::kReef) {
    s.half_length = static_cast<Real>(0.5 * length);
    s.half_width = static_cast<Real>(0.5 * width);
    s.bound_radius = static_cast<Real>(std::hypot(0.5 * length, 0.5 * width));
  } else {
    s.radius = static_cast<Real>(radius);
    s.bound_radius = s.radius;
  }
  return s;
}

GeneratorModel compile_generator(const ScenarioSpec& scenario, double action_period) {
  GeneratorModel g;
  g.spec = *scenario.generator;
  g.water = scenario.water;
  g.noise_sigma = static_cast<Real>(std::sqrt(scenario.lidar.noise_variance));
  g.windage = scenario.drums.windage;
  g.num_fixed = static_cast<int>(scenario.obstacles.size());
  g.capacity = g.num_fixed + g.spec.capacity();
  g.max_width = std::max(g.spec.arena_width.max, scenario.arena_width);
  g.max_height = std::max(g.spec.arena_height.max, scenario.arena_height);
  g.inflate = passage_clearance(scenario);
  g.max_path =
      kCruiseSpeed * action_period * scenario.episode.max_steps + scenario.reward.goal_radius;
  return g;
}

WorldWater draw_water(const GeneratorModel& g, std::uint64_t seed, std::uint32_t world,
                      std::uint32_t episode) {
  const GeneratorSpec& s = g.spec;
  Rng rng(seed, world, episode, 0, RngStream::kWind);
  WorldWater out;
  out.wave_level = s.wave_level ? draw(rng, *s.wave_level) : -1;
  out.wave_direction = s.wave_direction ? draw(rng, *s.wave_direction) : g.water.waves.direction;
  const double current = s.current_speed ? draw(rng, *s.current_speed) : g.water.current_speed;
  const double current_direction =
      s.current_direction ? draw(rng, *s.current_direction) : g.water.current_direction;
  const double wind = s.wind_speed ? draw(rng, *s.wind_speed) : g.water.wind_speed;
  const double wind_direction =
      s.wind_direction ? draw(rng, *s.wind_direction) : g.water.wind_direction;
  // as compile_model and compile_env derive them from a file's [water]
  out.current_x = static_cast<Real>(current * std::cos(current_direction));
  out.current_y = static_cast<Real>(current * std::sin(current_direction));
  out.wind_x = static_cast<Real>(wind * std::cos(wind_direction));
  out.wind_y = static_cast<Real>(wind * std::sin(wind_direction));
  out.drum_windage_x = static_cast<Real>(out.wind_x * g.windage);
  out.drum_windage_y = static_cast<Real>(out.wind_y * g.windage);
  out.noise_sigma =
      s.noise_variance ? static_cast<Real>(std::sqrt(draw(rng, *s.noise_variance))) : g.noise_sigma;
  return out;
}

DrawnLayout draw_layout(const GeneratorModel& g, const ResetContext& base, std::uint64_t seed,
                        std::uint32_t world, std::uint32_t episode, const LayoutSlots& slots,
                        FeasibilityGrid& grid) {
  const GeneratorSpec& s = g.spec;
  const double jitter = base.rules.episode.obstacle_jitter;
  for (int attempt = 0; attempt < s.attempts; ++attempt) {
    const auto step = static_cast<std::uint32_t>(attempt);
    Rng rng(seed, world, episode, step, RngStream::kObstacles);
    const double w = draw(rng, s.arena_width), h = draw(rng, s.arena_height);
    // the file's obstacles, jittered as in a scenario without a generator
    for (int i = 0; i < g.num_fixed; ++i) {
      slots.shapes[i] = base.shapes[i];
      slots.x[i] =
          base.base_x[i] + static_cast<Real>(jitter > 0 ? rng.uniform(-jitter, jitter) : 0.0);
      slots.y[i] =
          base.base_y[i] + static_cast<Real>(jitter > 0 ? rng.uniform(-jitter, jitter) : 0.0);
      slots.yaw[i] = base.base_yaw[i];
    }
    SlotWriter out(slots, g.num_fixed, g.capacity);
    add_pieces(rng, out, ObstacleKind::kDrum, s.drums, w, h);  // drums first: they drift
    const int drums = out.count() - g.num_fixed;
    add_pieces(rng, out, ObstacleKind::kBuoy, s.buoys, w, h);
    add_pieces(rng, out, ObstacleKind::kBuoy, s.moored, w, h);
    add_pieces(rng, out, ObstacleKind::kReef, s.reefs, w, h);
    add_lines(rng, out, s.lines, w, h);
    add_groups(rng, out, ObstacleKind::kBuoy, s.clusters, w, h);
    add_groups(rng, out, ObstacleKind::kReef, s.reef_fields, w, h);
    ObstacleView view{slots.shapes, slots.x, slots.y, slots.yaw, out.count()};
    Rng pair(seed, world, episode, step, RngStream::kGoal);
    EpisodeStart start{};
    if (!draw_start_goal(base.rules, w, h, view, pair, start)) continue;
    if (s.barriers.line.count.max > 0) {
      // drawn last, so that the other obstacles of a draw are those of a generator without them
      add_barriers(rng, out, s.barriers, start);
      view.count = out.count();
      if (!start_goal_clear(base.rules, view, start)) continue;
    }
    if (has_course_structures(s)) {
      // after the barriers, so that a generator without structures draws as it did before them
      if (!add_course_structures(rng, out, s, start, w, h)) continue;
      view.count = out.count();
      if (!start_goal_clear(base.rules, view, start)) continue;
    }
    if (grid.shortest_path(view, w, h, g.inflate, start.start_x, start.start_y, start.goal_x,
                           start.goal_y, g.max_path) < 0) {
      continue;
    }
    DrawnLayout d;
    d.arena_width = static_cast<Real>(w);
    d.arena_height = static_cast<Real>(h);
    d.count = out.count();
    d.drums = drums;
    d.attempts = attempt + 1;
    d.start = start;
    return d;
  }
  // no draw was solvable: the file's own layout, arena and valid pair
  for (int i = 0; i < g.num_fixed; ++i) {
    slots.shapes[i] = base.shapes[i];
    slots.x[i] = base.base_x[i];
    slots.y[i] = base.base_y[i];
    slots.yaw[i] = base.base_yaw[i];
  }
  DrawnLayout d;
  d.arena_width = static_cast<Real>(base.rules.arena_width);
  d.arena_height = static_cast<Real>(base.rules.arena_height);
  d.count = g.num_fixed;
  d.attempts = s.attempts;
  d.start = base.fallback;
  d.start.fallback = true;
  return d;
}

}  // namespace usv::detail

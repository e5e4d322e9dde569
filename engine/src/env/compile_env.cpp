// Compiling an env: the immutable env model from the scenario and the allocation of every
// per-world field; the per-world variants of EnvConfig are world_variants.cpp.
#include "env/env_impl.hpp"
#include "scene/scene_episode.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace usv {

namespace {

// Side of the static scene's grid cells [m]: docs/benchmarks.md#chart-scenes measures it.
constexpr Real kSceneCell = 10;
// Slots for a world's woken chart drums: a boat meets a handful at a time; a full world lets the
// farthest go (env/chart_worlds.cpp).
constexpr int kWakeSlots = 32;

// docs/environment.md#divergence gives the reason for each number. A sane run stays far inside
// them; a world past one has blown up, and its numbers are no longer a boat's.
DivergenceLimits divergence_limits(const Model& model, const ScenarioSpec& scenario) {
  DivergenceLimits l;
  l.max_speed = static_cast<Real>(std::max(10.0 * model.top_speed, 10.0));
  l.max_yaw_rate = static_cast<Real>(20.0);
  // a generator's worlds: its largest arena
  const double w = std::max(scenario.arena_width,
                            scenario.generator ? scenario.generator->arena_width.max : 0.0);
  const double h = std::max(scenario.arena_height,
                            scenario.generator ? scenario.generator->arena_height.max : 0.0);
  const double pad = std::hypot(w, h) + scenario.lidar.max_range;
  l.min_x = static_cast<Real>(-pad), l.max_x = static_cast<Real>(w + pad);
  l.min_y = static_cast<Real>(-pad), l.max_y = static_cast<Real>(h + pad);
  return l;
}

// The Box2D lidar reference holds one fixed layout; `what` of the scenario moves or redraws it.
void refuse_box2d(const ScenarioSpec& scenario, const EnvConfig& config, const char* what) {
  if (config.lidar != LidarBackend::kBox2D) return;
  throw InputError(scenario.source + ": " + what +
                   ": the Box2D lidar reference needs a fixed layout; use the vectorized lidar");
}

// A chart's static scene and the world slots its drawn obstacles and woken drums need.
void compile_chart(const ScenarioSpec& scenario, const EnvConfig& config, EnvModel& m) {
  const ChartSpec& chart = *scenario.chart;
  if (scenario.generator || !scenario.obstacles.empty()) {
    throw InputError(scenario.source + ": a chart scenario takes its layout from the chart (" +
                     chart.source + "): no [generator] or obstacles of its own");
  }
  m.scene = std::make_shared<const detail::StaticScene>(
      detail::compile_scene(chart, kSceneCell, m.lidar.max_range));
  const detail::StaticScene& scene = *m.scene;
  const int drawn = detail::uncharted_capacity(chart);
  if (config.lidar == LidarBackend::kBox2D && (drawn > 0 || !scene.drums.empty())) {
    throw InputError(chart.source +
                     ": the Box2D lidar reference needs a fixed layout: a chart without drums "
                     "or [uncharted_random]; use the vectorized lidar");
  }
  m.wake_slots = std::min(kWakeSlots, static_cast<int>(scene.drums.size()));
  if (drawn + m.wake_slots > kMaxWorldObstacles) {
    throw InputError(chart.source + ": uncharted_random: up to " + std::to_string(drawn) +
                     " obstacles per mission and " + std::to_string(m.wake_slots) +
                     " slots for woken drums exceed the " + std::to_string(kMaxWorldObstacles) +
                     " a world holds");
  }
  Real drum_radius = 0;
  for (const detail::SceneDrum& d : scene.drums) {
    drum_radius = std::max(drum_radius, d.footprint.radius);
  }
  // any drum the lidar or the hull could meet this step is awake
  m.wake_radius = m.lidar.max_range + drum_radius + m.collision.hull_bound_radius + Real(1);
  m.wake_stride = Real(2);
  m.dims.num_obstacles = drawn + m.wake_slots;
  m.dims.max_drums =
      (chart.uncharted_random ? chart.uncharted_random->drums.count_max : 0) + m.wake_slots;
  m.dims.drum_words = scene.drum_words;
  m.scene_fallback = detail::find_scene_fallback(m.resets, scene);
}

// The obstacle memory's grid: stamps are 16-bit steps, and a policy vessel's own observation has
// no memory of its own.
void compile_memory_channel(const ScenarioSpec& scenario, EnvModel& m) {
  m.memory = detail::compile_memory(scenario.observation.memory, m.spec.action_period);
  if (m.memory.sectors == 0) return;
  if (scenario.episode.max_steps > 65000) {
    throw InputError(scenario.source +
                     ": observation.memory: episodes of at most 65,000 steps (episode.max_steps)");
  }
  if (m.dims.pilot_lanes > 0) {
    throw InputError(scenario.source +
                     ": observation.memory: policy vessels observe without a memory channel; "
                     "drop the [observation.memory] table or the policy vessels");
  }
  m.dims.memory_cells = m.memory.side * m.memory.side;
}

}  // namespace

EnvModel compile_env(const ScenarioSpec& scenario, const EnvConfig& config) {
  EnvModel m;
  m.model = compile_model(scenario.vessel, scenario.water, scenario.step);
  m.spec = describe(scenario);
  m.lidar = detail::compile_lidar(scenario.lidar);
  m.lidar_backend = config.lidar;
  m.collision = detail::make_collision_shapes(scenario, m.model.draft);
  const int num_obstacles = static_cast<int>(scenario.obstacles.size());
  for (int i = 0; i < num_obstacles; ++i) {
    const ObstacleSpec& spec = scenario.obstacles[i];
    m.shapes.push_back(detail::lidar_shape(m.collision, spec, i));
    m.base_x.push_back(static_cast<Real>(spec.x));
    m.base_y.push_back(static_cast<Real>(spec.y));
    m.base_yaw.push_back(static_cast<Real>(is_box(spec.kind) ? spec.yaw : 0.0));
    if (spec.kind == ObstacleKind::kDrum) m.drums.push_back(i);
  }
  m.resets = detail::compile_reset_rules(scenario);
  // a chart's resets have their own fallback (compile_chart)
  if (!scenario.chart) {
    m.fallback = detail::find_fallback(detail::ResetContext{m.resets,
                                                            m.shapes.data(),
                                                            m.base_x.data(),
                                                            m.base_y.data(),
                                                            m.base_yaw.data(),
                                                            num_obstacles,
                                                            {}});
  }
  const double period = m.spec.action_period;
  m.drift.dt = static_cast<Real>(period);
  m.drift.blend = static_cast<Real>(1.0 - std::exp(-period / scenario.drums.time_constant));
  m.reward = scenario.reward;
  m.collision_rule = scenario.episode.collision;
  m.max_steps = scenario.episode.max_steps;
  m.seed = config.seed;
  m.limits = divergence_limits(m.model, scenario);
  m.dims.num_obstacles = num_obstacles;
  m.dims.num_fixed = num_obstacles;
  if (scenario.generator) {
    refuse_box2d(scenario, config, "generator");
    m.generator = detail::compile_generator(scenario, period);
    m.dims.num_obstacles = m.generator->capacity;
    m.dims.max_drums = m.generator->spec.drums.count.max;
    // the layout every world falls back to must itself be solvable
    detail::FeasibilityGrid grid;
    grid.reserve(scenario.arena_width, scenario.arena_height);
    const detail::ObstacleView file{m.shapes.data(), m.base_x.data(), m.base_y.data(),
                                    m.base_yaw.data(), num_obstacles};
    if (grid.shortest_path(file, scenario.arena_width, scenario.arena_height, m.generator->inflate,
                           m.fallback.start_x, m.fallback.start_y, m.fallback.goal_x,
                           m.fallback.goal_y, m.generator->max_path) < 0) {
      throw InputError(scenario.source +
                       ": generator: the fallback layout (the file's own obstacles and [arena]) "
                       "has no start and goal a boat can reach within episode.max_steps");
    }
  }
  if (scenario.chart) compile_chart(scenario, config, m);
  if (scenario.traffic) {
    refuse_box2d(scenario, config, "traffic");
    m.traffic = detail::compile_traffic(scenario, period);
    m.dims.max_traffic = m.traffic->capacity;
    m.dims.pilot_lanes = m.traffic->pilot_lanes;
    m.dims.num_obstacles += m.dims.max_traffic;
  }
  m.dims.num_features = m.lidar.num_rings * m.lidar.sectors;
  m.dims.obs_dim = m.spec.obs_dim;
  compile_memory_channel(scenario, m);
  compile_sensors(scenario, m);
  compile_timing(scenario, config, m);
  return m;
}

// What this allocates per world beyond the field tables is counted in env_memory.cpp too.
void BatchEnv::Impl::allocate() {
  const auto n = static_cast<std::size_t>(config.num_worlds);
  const EnvDims& dims = env.dims;
#define USV_ALLOCATE_ENV_FIELD(name, type, width) \
  name.assign(n* static_cast<std::size_t>(width), type{});
  USV_ENV_FIELDS(USV_ALLOCATE_ENV_FIELD)
#undef USV_ALLOCATE_ENV_FIELD
  records.assign(n, EpisodeRecord{});
  if (env.scene) {
    near_list.assign(n * kNearCapacity, detail::SceneListing{});
    near_count.assign(n, 0);
    near_x.assign(n, 0), near_y.assign(n, 0);
  }
  running.assign(n, EpisodeRecord{});
  if (dims.pilot_lanes > 0) {
    const std::size_t lanes = n * static_cast<std::size_t>(dims.pilot_lanes);
    if (lanes > static_cast<std::size_t>(std::numeric_limits<int>::max() / 2)) {
      throw InputError(scenario.source + ": traffic: " + std::to_string(n) + " worlds x " +
                       std::to_string(dims.pilot_lanes) + " policy vessels is more boats than a " +
                       "batch holds");
    }
    pilots = make_state(static_cast<int>(lanes), config.seed);
    pilot_of_entry.assign(env.traffic->spec.vessels.size(), nullptr);
    int widest = 0;  // an entry's lanes per world
    for (const TrafficVesselSpec& v : env.traffic->spec.vessels) {
      if (v.motion == TrafficMotion::kPolicy) widest = std::max(widest, v.count.max);
    }
    pilot_rows.assign(n * widest * dims.obs_dim, 0.0f);
    pilot_entry_actions.assign(n * widest * 2, 0.0f);
    pilot_actions.assign(lanes * 2, 0.0f);
  }
  // every world starts as the file says: its obstacles, arena and wind
  const int stride = dims.num_obstacles;
  for (std::size_t w = 0; w < n; ++w) {
    std::copy(env.shapes.begin(), env.shapes.end(), obstacle_shape.begin() + w * stride);
    obstacle_count[w] = dims.num_fixed;
    arena_width[w] = static_cast<float>(scenario.arena_width);
    arena_height[w] = static_cast<float>(scenario.arena_height);
    drum_windage_x[w] = static_cast<Real>(env.model.wind_x * scenario.drums.windage);
    drum_windage_y[w] = static_cast<Real>(env.model.wind_y * scenario.drums.windage);
    drum_first[w] = dims.num_fixed;
    goal_terminal[w] = 1;
  }
  std::fill(obstacle_chart.begin(), obstacle_chart.end(), -1);
}

BatchEnv::BatchEnv(const ScenarioSpec& scenario, const EnvConfig& config)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (config.num_worlds < 1) throw InputError("env: num_worlds must be at least 1");
  if (config.num_threads < 1) throw InputError("env: num_threads must be at least 1");
  check_world_overrides(config);
  m.scenario = scenario;
  m.config = config;
  m.env = compile_env(scenario, config);
  require_world_memory(m.env, scenario, config.num_worlds, "env: num_worlds");
  m.state = make_state(config.num_worlds, config.seed);
  m.allocate();
  m.compile_world_variants();
  compile_surface_rates(m.env);
  m.scratch.resize(config.num_threads);
  for (Impl::Scratch& s : m.scratch) {
    s.scan = detail::make_scan(m.env.lidar, m.env.scene ? m.env.scene->max_candidates : 0);
    if (m.env.scene) s.query = detail::make_scene_query(*m.env.scene);
    s.noisy_features.assign(m.env.dims.num_features, 0);
    if (m.env.dims.pilot_lanes > 0) s.view_features.assign(m.env.dims.num_features, 0);
    if (m.env.generator) s.grid.reserve(m.env.generator->max_width, m.env.generator->max_height);
    if (config.lidar == LidarBackend::kBox2D) {
      s.box2d = std::make_unique<detail::Box2dLidar>(m.env.lidar, m.env.shapes, m.env.scene.get());
    }
  }
  reset();
}

BatchEnv::~BatchEnv() = default;
BatchEnv::BatchEnv(BatchEnv&&) noexcept = default;
BatchEnv& BatchEnv::operator=(BatchEnv&&) noexcept = default;

}  // namespace usv

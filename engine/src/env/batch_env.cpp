// The batched environment: dynamics in lane blocks, then per world drums, lidar, contact,
// reward, observation and same-step auto-reset (docs/environment.md).
#include "collision/shapes.hpp"
#include "dynamics/drums.hpp"
#include "dynamics/lane_block.hpp"
#include "sensors/lidar.hpp"
#include "sensors/lidar_box2d.hpp"
#include "tasks/resets.hpp"
#include "tasks/reward.hpp"
#include "util/fast_math.hpp"

#include "usv/dynamics.hpp"
#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/rng.hpp"
#include "usv/trials.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace usv {

struct BatchEnv::Impl {
  // compiled scenario (immutable after construction)
  ScenarioSpec spec;
  EnvConfig config;
  Model model;  // steps every world; its wave lanes cover the largest sea in sea_models
  std::vector<Model> sea_models;  // [0] the scenario's sea, then one per overriding wave level
  detail::LidarModel lidar;
  detail::CollisionShapes collision;
  std::vector<detail::ObstacleShape> shapes;
  std::vector<Real> base_x, base_y, base_yaw;  // (num_obstacles) [m], [m], [rad]
  std::vector<int> drums;                      // indices of the drifting obstacles
  detail::EpisodeStart fallback{};
  detail::DrumDrift drift{};
  EnvSpec env_spec;  // the contract: observation scaling, action period, ring reach
  int num_obstacles = 0, num_features = 0, obs_dim = 0;

  // batch state, world-major
  State state;
  AlignedVector<float> obs;             // (nworld x obs_dim)
  AlignedVector<float> final_obs;       // (nworld x obs_dim)
  AlignedVector<float> reward;          // (nworld)
  AlignedVector<float> terms;           // (nworld x kNumRewardTerms) of the last step
  AlignedVector<float> true_features;   // (nworld x rings x sectors) [m]
  AlignedVector<float> goal_x, goal_y;  // (nworld) [m]
  AlignedVector<float> goal_distance;   // (nworld) [m] at the previous step
  AlignedVector<float> last_x, last_y;  // (nworld) [m] hull at the last action
  AlignedVector<float> obstacle_x, obstacle_y, obstacle_yaw;  // (nworld x nobstacle)
  AlignedVector<float> obstacle_vx, obstacle_vy;              // (nworld x nobstacle) [m/s]
  std::vector<std::uint8_t> terminated, truncated;            // (nworld)
  std::vector<std::int32_t> steps;                            // (nworld) in this episode
  std::vector<EpisodeRecord> records, running;                // (nworld) finished, current
  std::vector<std::uint8_t> world_sea;                        // (nworld) index into sea_models
  std::vector<Real> world_noise_sigma;                        // (nworld) [m] lidar noise

  // per-thread scratch
  struct Scratch {
    detail::LidarScan scan;
    AlignedVector<Real> noisy_features;  // (rings x sectors) [m]
    fcl::CollisionResultd contact;
    std::unique_ptr<detail::Box2dLidar> box2d;
  };
  std::vector<Scratch> scratch;

  detail::ResetContext reset_context() const {
    return detail::ResetContext{spec,          shapes.data(),   base_x.data(),
                                base_y.data(), base_yaw.data(), num_obstacles,
                                fallback};
  }
  detail::ObstacleView obstacles_of(int w) const {
    const std::size_t o = static_cast<std::size_t>(w) * num_obstacles;
    return detail::ObstacleView{shapes.data(), obstacle_x.data() + o, obstacle_y.data() + o,
                                obstacle_yaw.data() + o, num_obstacles};
  }

  void begin_episode(int w);
  void observe(int w, Scratch& scratch);
  int obstacle_in_contact(int w, Scratch& scratch);  // its index, or -1
  int nearest_obstacle(int w) const;
  void step_world(int w, Scratch& scratch);
  void drift_block(const detail::LaneBlock& block);
  void compile_world_variants();
};

void BatchEnv::Impl::begin_episode(int w) {
  const std::size_t o = static_cast<std::size_t>(w) * num_obstacles;
  const std::uint32_t episode = state.world_episode[w] + 1;  // reset_world increments it
  const detail::EpisodeStart e =
      detail::sample_episode(reset_context(), config.seed, state.world_key[w], episode,
                             obstacle_x.data() + o, obstacle_y.data() + o, obstacle_yaw.data() + o);
  std::fill_n(obstacle_vx.data() + o, num_obstacles, 0.0f);
  std::fill_n(obstacle_vy.data() + o, num_obstacles, 0.0f);
  WorldStart start;
  start.x = e.start_x;
  start.y = e.start_y;
  start.psi = e.start_heading;
  reset_world(sea_models[world_sea[w]], state, w, start);
  goal_x[w] = e.goal_x;
  goal_y[w] = e.goal_y;
  goal_distance[w] = std::hypot(e.goal_x - e.start_x, e.goal_y - e.start_y);
  last_x[w] = e.start_x;
  last_y[w] = e.start_y;
  steps[w] = 0;
  running[w] = EpisodeRecord{};
}

void BatchEnv::Impl::observe(int w, Scratch& s) {
  const Real x = state.hull_x[w], y = state.hull_y[w], psi = state.hull_psi[w];
  if (config.lidar == LidarBackend::kBox2D) {
    s.box2d->set_poses(obstacles_of(w));
    s.box2d->cast(x, y, psi, s.scan);
  } else {
    detail::cast_lidar(lidar, obstacles_of(w), x, y, psi, s.scan);
  }
  float* truth = true_features.data() + static_cast<std::size_t>(w) * num_features;
  detail::pool_sectors(lidar, s.scan, s.scan.ranges.data(), truth);
  const float* seen = truth;
  // Noise changes what the policy observes only: returns are perturbed before pooling, beams
  // without a return stay at max range (there is no point to perturb).
  if (world_noise_sigma[w] > 0) {
    Rng rng(config.seed, state.world_key[w], state.world_episode[w],
            static_cast<std::uint32_t>(steps[w]), RngStream::kSensorNoise);
    detail::add_noise(lidar, world_noise_sigma[w], s.scan, [&rng] { return rng.normal(); });
    detail::pool_sectors(lidar, s.scan, s.scan.noisy.data(), s.noisy_features.data());
    seen = s.noisy_features.data();
  }
  detail::clear_scan(lidar, s.scan);
  float* out = obs.data() + static_cast<std::size_t>(w) * obs_dim;
  const Real dx = goal_x[w] - x, dy = goal_y[w] - y;
  const ObservationScale& scale = env_spec.scale;
  out[kObsGoalDistance] = std::sqrt(dx * dx + dy * dy) * scale.goal_distance;
  out[kObsGoalBearing] = math::wrap_angle<Real>(math::atan2(dy, dx) - psi) * scale.goal_bearing;
  out[kObsSurge] = state.hull_u[w] * scale.surge;
  out[kObsYawRate] = state.hull_r[w] * scale.yaw_rate;
  for (int f = 0; f < num_features; ++f) out[kObsLidar + f] = seen[f] * scale.range;
}

int BatchEnv::Impl::obstacle_in_contact(int w, Scratch& s) {
  const std::size_t o = static_cast<std::size_t>(w) * num_obstacles;
  for (int i = 0; i < num_obstacles; ++i) {
    if (detail::hull_contact(collision, shapes[i], i, state.hull_x[w], state.hull_y[w],
                             state.hull_psi[w], obstacle_x[o + i], obstacle_y[o + i],
                             obstacle_yaw[o + i], s.contact)) {
      return i;
    }
  }
  return -1;
}

// A collision by the lidar rule (Eq. 14) has no contact to name: it is the obstacle whose
// footprint is nearest the lidar, at the hull centre.
int BatchEnv::Impl::nearest_obstacle(int w) const {
  const std::size_t o = static_cast<std::size_t>(w) * num_obstacles;
  int nearest = -1;
  Real best = std::numeric_limits<Real>::max();
  for (int i = 0; i < num_obstacles; ++i) {
    const Real dx = state.hull_x[w] - obstacle_x[o + i], dy = state.hull_y[w] - obstacle_y[o + i];
    Real gap;
    if (shapes[i].kind == ObstacleKind::kReef) {
      const Real c = std::cos(obstacle_yaw[o + i]), s = std::sin(obstacle_yaw[o + i]);
      const Real along = std::abs(c * dx + s * dy) - shapes[i].half_length;
      const Real across = std::abs(-s * dx + c * dy) - shapes[i].half_width;
      gap = std::hypot(std::max(along, Real(0)), std::max(across, Real(0)));
    } else {
      gap = std::hypot(dx, dy) - shapes[i].radius;
    }
    if (gap < best) best = gap, nearest = i;
  }
  return nearest;
}

void BatchEnv::Impl::drift_block(const detail::LaneBlock& block) {
  for (const int i : drums) {
    Lanes x, y, vx, vy;
    for (int l = 0; l < kLanes; ++l) {
      const std::size_t o =
          static_cast<std::size_t>(block.first + (l < block.count ? l : 0)) * num_obstacles + i;
      x[l] = obstacle_x[o], y[l] = obstacle_y[o], vx[l] = obstacle_vx[o], vy[l] = obstacle_vy[o];
    }
    detail::drift_drums(model, block, drift, x, y, vx, vy);
    for (int l = 0; l < block.count; ++l) {
      const std::size_t o = static_cast<std::size_t>(block.first + l) * num_obstacles + i;
      obstacle_x[o] = x[l], obstacle_y[o] = y[l], obstacle_vx[o] = vx[l], obstacle_vy[o] = vy[l];
    }
  }
}

void BatchEnv::Impl::step_world(int w, Scratch& s) {
  steps[w] += 1;
  observe(w, s);

  // Eqs. 13-18 on the noise-free ranges and the true geometry
  const float* truth = true_features.data() + static_cast<std::size_t>(w) * num_features;
  const Real dx = goal_x[w] - state.hull_x[w], dy = goal_y[w] - state.hull_y[w];
  detail::StepFacts facts;
  facts.goal_distance = std::sqrt(dx * dx + dy * dy);
  facts.previous_distance = goal_distance[w];
  facts.goal_bearing = math::wrap_angle<Real>(math::atan2(dy, dx) - state.hull_psi[w]);
  facts.min_range = *std::min_element(truth, truth + num_features);
  const int contact = obstacle_in_contact(w, s);
  facts.hull_contact = contact >= 0;
  const detail::StepReward r = detail::compute_reward(spec.reward, spec.episode.collision, facts);
  goal_distance[w] = static_cast<float>(facts.goal_distance);
  reward[w] = r.total;
  EpisodeRecord& episode = running[w];
  episode.episode_return += r.total;
  episode.length = steps[w];
  float* step_terms = terms.data() + static_cast<std::size_t>(w) * kNumRewardTerms;
  for (int t = 0; t < kNumRewardTerms; ++t) {
    episode.terms[t] += r.terms[t];
    step_terms[t] = r.terms[t];
  }
  const float x = state.hull_x[w], y = state.hull_y[w];
  episode.path_length += std::hypot(x - last_x[w], y - last_y[w]);
  last_x[w] = x;
  last_y[w] = y;

  const bool ended_by_limit = steps[w] >= spec.episode.max_steps;
  terminated[w] = r.success || r.collision;
  truncated[w] = !terminated[w] && ended_by_limit;
  if (terminated[w] || truncated[w]) {
    episode.outcome = r.success     ? Outcome::kSuccess
                      : r.collision ? Outcome::kCollision
                                    : Outcome::kLost;
    if (r.collision) episode.collision_obstacle = contact >= 0 ? contact : nearest_obstacle(w);
    records[w] = episode;
    std::memcpy(final_obs.data() + static_cast<std::size_t>(w) * obs_dim,
                obs.data() + static_cast<std::size_t>(w) * obs_dim, sizeof(float) * obs_dim);
    begin_episode(w);
    observe(w, s);
  }
}

namespace {

template <class T>
void check_per_world(const std::vector<T>& values, int worlds, const char* field) {
  if (!values.empty() && static_cast<int>(values.size()) != worlds) {
    throw InputError(std::string("env: ") + field + ": has " + std::to_string(values.size()) +
                     " entries for " + std::to_string(worlds) + " worlds");
  }
}

}  // namespace

// The per-world overrides of EnvConfig: RNG keys, sea states (one compiled Model per distinct
// wave level) and lidar noise. The stepping model keeps the scenario's constants and iterates
// the wave lanes of the largest sea; a smaller sea's unused lanes hold zero amplitude.
void BatchEnv::Impl::compile_world_variants() {
  const int n = config.num_worlds;
  check_per_world(config.world_key, n, "world_key");
  check_per_world(config.world_wave_level, n, "world_wave_level");
  check_per_world(config.world_noise_variance, n, "world_noise_variance");
  for (int w = 0; w < n; ++w) {
    state.world_key[w] = config.world_key.empty()
                             ? config.first_world + static_cast<std::uint32_t>(w)
                             : config.world_key[w];
  }
  sea_models.assign(1, model);
  world_sea.assign(n, 0);
  int sea_of_level[4] = {-1, -1, -1, -1};
  for (std::size_t w = 0; w < config.world_wave_level.size(); ++w) {
    const int level = config.world_wave_level[w];
    if (level == -1) continue;
    if (level < 0 || level > 3) {
      throw InputError("env: world_wave_level: " + std::to_string(level) + " of world " +
                       std::to_string(w) + " is not a wave level 0..3 (or -1)");
    }
    if (sea_of_level[level] < 0) {
      WaterSpec water = spec.water;
      water.waves = wave_level(level);
      water.waves.direction = spec.water.waves.direction;
      sea_of_level[level] = static_cast<int>(sea_models.size());
      sea_models.push_back(compile_model(spec.vessel, water, spec.step));
      model.num_wave_components =
          std::max(model.num_wave_components, sea_models.back().num_wave_components);
    }
    world_sea[w] = static_cast<std::uint8_t>(sea_of_level[level]);
  }
  world_noise_sigma.assign(n, lidar.noise_sigma);
  for (std::size_t w = 0; w < config.world_noise_variance.size(); ++w) {
    const double variance = config.world_noise_variance[w];
    if (!std::isfinite(variance) || variance < 0 || variance > 100.0) {
      throw InputError("env: world_noise_variance: " + std::to_string(variance) + " of world " +
                       std::to_string(w) + " is not a variance in [0, 100] m^2");
    }
    world_noise_sigma[w] = static_cast<Real>(std::sqrt(variance));
  }
}

BatchEnv::BatchEnv(const ScenarioSpec& scenario, const EnvConfig& config)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (config.num_worlds < 1) throw InputError("env: num_worlds must be at least 1");
  if (config.num_threads < 1) throw InputError("env: num_threads must be at least 1");
  m.spec = scenario;
  m.config = config;
  m.model = compile_model(scenario.vessel, scenario.water, scenario.step);
  m.env_spec = describe(scenario);
  m.lidar = detail::compile_lidar(scenario.lidar);
  m.collision = detail::make_collision_shapes(scenario, m.model.draft);
  m.num_obstacles = static_cast<int>(scenario.obstacles.size());
  for (int i = 0; i < m.num_obstacles; ++i) {
    const ObstacleSpec& spec = scenario.obstacles[i];
    m.shapes.push_back(detail::lidar_shape(m.collision, spec, i));
    m.base_x.push_back(static_cast<Real>(spec.x));
    m.base_y.push_back(static_cast<Real>(spec.y));
    m.base_yaw.push_back(static_cast<Real>(spec.kind == ObstacleKind::kReef ? spec.yaw : 0.0));
    if (spec.kind == ObstacleKind::kDrum) m.drums.push_back(i);
  }
  m.fallback = detail::find_fallback(m.reset_context());
  const double period = m.env_spec.action_period;
  m.drift.dt = static_cast<Real>(period);
  m.drift.blend = static_cast<Real>(1.0 - std::exp(-period / scenario.drums.time_constant));
  m.drift.wind_x = static_cast<Real>(m.model.wind_x * scenario.drums.windage);
  m.drift.wind_y = static_cast<Real>(m.model.wind_y * scenario.drums.windage);
  m.num_features = m.lidar.num_rings * m.lidar.sectors;
  m.obs_dim = m.env_spec.obs_dim;

  const auto n = static_cast<std::size_t>(config.num_worlds);
  const auto no = n * m.num_obstacles;
  m.state = make_state(config.num_worlds, config.seed);
  m.compile_world_variants();
  m.obs.assign(n * m.obs_dim, 0.0f);
  m.final_obs.assign(n * m.obs_dim, 0.0f);
  m.reward.assign(n, 0.0f);
  m.terms.assign(n * kNumRewardTerms, 0.0f);
  m.true_features.assign(n * m.num_features, 0.0f);
  m.goal_x.assign(n, 0.0f);
  m.goal_y.assign(n, 0.0f);
  m.goal_distance.assign(n, 0.0f);
  m.last_x.assign(n, 0.0f);
  m.last_y.assign(n, 0.0f);
  m.obstacle_x.assign(no, 0.0f);
  m.obstacle_y.assign(no, 0.0f);
  m.obstacle_yaw.assign(no, 0.0f);
  m.obstacle_vx.assign(no, 0.0f);
  m.obstacle_vy.assign(no, 0.0f);
  m.terminated.assign(n, 0);
  m.truncated.assign(n, 0);
  m.steps.assign(n, 0);
  m.records.assign(n, EpisodeRecord{});
  m.running.assign(n, EpisodeRecord{});
  m.scratch.resize(config.num_threads);
  for (Impl::Scratch& s : m.scratch) {
    s.scan = detail::make_scan(m.lidar);
    s.noisy_features.assign(m.num_features, 0);
    if (config.lidar == LidarBackend::kBox2D) {
      s.box2d = std::make_unique<detail::Box2dLidar>(m.lidar, m.shapes);
    }
  }
  reset();
}

BatchEnv::~BatchEnv() = default;
BatchEnv::BatchEnv(BatchEnv&&) noexcept = default;
BatchEnv& BatchEnv::operator=(BatchEnv&&) noexcept = default;

void BatchEnv::reset() {
  Impl& m = *impl_;
  const int n = m.config.num_worlds;
#pragma omp parallel for schedule(static) num_threads(m.config.num_threads)
  for (int w = 0; w < n; ++w) {
    m.begin_episode(w);
    m.observe(w, m.scratch[omp_get_thread_num()]);
    m.terminated[w] = m.truncated[w] = 0;
    m.reward[w] = 0;
    std::fill_n(m.terms.data() + static_cast<std::size_t>(w) * kNumRewardTerms, kNumRewardTerms,
                0.0f);
  }
}

void BatchEnv::step(const float* actions) {
  Impl& m = *impl_;
  const int n = m.config.num_worlds;
  const int num_blocks = (n + kLanes - 1) / kLanes;
  const int team = std::max(1, std::min(m.config.num_threads, num_blocks));
  // Blocks with resets or hull contacts cost more: dynamic chunks balance the two threads.
  // Results do not depend on which thread steps a world.
#pragma omp parallel for schedule(dynamic, 4) num_threads(team)
  for (int block_index = 0; block_index < num_blocks; ++block_index) {
    const int first = block_index * kLanes;
    const int count = std::min(kLanes, n - first);
    for (int w = first; w < first + count; ++w) {
      apply_action(m.state, w, actions[2 * w], actions[2 * w + 1]);
    }
    detail::LaneBlock block;
    detail::load_block(m.model, m.state, first, count, block);
    for (int sub = 0; sub < m.model.substeps; ++sub) detail::substep_block(m.model, block);
    detail::store_block(block, m.state);
    m.drift_block(block);
    Impl::Scratch& scratch = m.scratch[omp_get_thread_num()];
    for (int w = first; w < first + count; ++w) m.step_world(w, scratch);
  }
}

int BatchEnv::num_worlds() const { return impl_->config.num_worlds; }
int BatchEnv::obs_dim() const { return impl_->obs_dim; }
const EnvSpec& BatchEnv::spec() const { return impl_->env_spec; }
const ScenarioSpec& BatchEnv::scenario() const { return impl_->spec; }
const Model& BatchEnv::model() const { return impl_->model; }
const float* BatchEnv::observations() const { return impl_->obs.data(); }
const float* BatchEnv::final_observations() const { return impl_->final_obs.data(); }
const float* BatchEnv::rewards() const { return impl_->reward.data(); }
const std::uint8_t* BatchEnv::terminated() const { return impl_->terminated.data(); }
const std::uint8_t* BatchEnv::truncated() const { return impl_->truncated.data(); }
const EpisodeRecord* BatchEnv::episode_records() const { return impl_->records.data(); }
const float* BatchEnv::true_features() const { return impl_->true_features.data(); }
const float* BatchEnv::goal_x() const { return impl_->goal_x.data(); }
const float* BatchEnv::goal_y() const { return impl_->goal_y.data(); }
const float* BatchEnv::obstacle_x() const { return impl_->obstacle_x.data(); }
const float* BatchEnv::obstacle_y() const { return impl_->obstacle_y.data(); }
const float* BatchEnv::obstacle_yaw() const { return impl_->obstacle_yaw.data(); }
int BatchEnv::num_obstacles() const { return impl_->num_obstacles; }
const State& BatchEnv::state() const { return impl_->state; }
const std::int32_t* BatchEnv::episode_steps() const { return impl_->steps.data(); }
const float* BatchEnv::step_terms() const { return impl_->terms.data(); }
int BatchEnv::num_beams() const { return impl_->lidar.beams; }

std::vector<float> BatchEnv::beam_angles() const {
  const detail::LidarModel& l = impl_->lidar;
  std::vector<float> angles(l.beams);
  for (int b = 0; b < l.beams; ++b) angles[b] = static_cast<float>(l.first_angle + b * l.spacing);
  return angles;
}

void BatchEnv::cast_beams(int world, float* ranges) const {
  const Impl& m = *impl_;
  detail::LidarScan scan = detail::make_scan(m.lidar);
  detail::cast_lidar(m.lidar, m.obstacles_of(world), m.state.hull_x[world], m.state.hull_y[world],
                     m.state.hull_psi[world], scan);
  std::copy(scan.ranges.begin(), scan.ranges.end(), ranges);
}

}  // namespace usv

namespace usv {

BatchEnv::ResetFeasibility BatchEnv::reset_feasibility(double speed, int samples) const {
  const Impl& m = *impl_;
  const detail::Feasibility f = detail::reset_feasibility(
      m.reset_context(), speed, m.env_spec.action_period, samples, m.config.seed);
  return ResetFeasibility{f.feasible_fraction, f.mean_detour, f.fallback_fraction};
}

std::vector<float> BatchEnv::ring_reach() const { return impl_->env_spec.ring_reach; }

}  // namespace usv

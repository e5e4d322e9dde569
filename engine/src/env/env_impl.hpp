#pragma once
// BatchEnv's insides (private): the immutable env model compiled once from the scenario, the
// per-world env fields beside the vessel State, and per-thread scratch. The step reads the model
// and the mutable state only (docs/environment.md).

#include "collision/shapes.hpp"
#include "dynamics/drums.hpp"
#include "dynamics/lane_block.hpp"
#include "geometry/shapes.hpp"
#include "scene/chart_draws.hpp"
#include "scene/static_scene.hpp"
#include "sensors/lidar.hpp"
#include "sensors/lidar_box2d.hpp"
#include "sensors/lidar_faults.hpp"
#include "sensors/obstacle_memory.hpp"
#include "tasks/layout.hpp"
#include "tasks/resets.hpp"
#include "traffic/traffic.hpp"

#include "usv/env.hpp"
#include "usv/rng.hpp"
#include "usv/traffic_pilot.hpp"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace usv {

/// Sizes of the env's per-world fields.
struct EnvDims {
  int obs_dim = 0;        // kObsLidar + rings x sectors
  int num_features = 0;   // rings x sectors
  int num_obstacles = 0;  // slots per world: the file's obstacles and the generator's maxima
  int num_fixed = 0;      // the file's obstacles, slots [0, num_fixed)
  int max_drums = 0;      // generated (or woken) drums per world at most
  int drum_words = 0;     // 64-bit words of a world's awake-drum bitset (chart scenes)
  int max_traffic = 0;    // traffic vessels per world at most, after the layout's slots
  int pilot_lanes = 0;    // policy vessels per world at most (docs/traffic.md#policy-vessels)
  int memory_cells = 0;   // cells of a world's obstacle memory grid (0: no memory channel)
  int history = 0;        // steps of fresh observations and poses a world keeps (0: no delays)
  int gnss_bias = 0;      // entries of a world's GNSS bias (2 with a drifting bias, else 0)
};

/// The observation delays (usv/scenario.hpp TimingSpec) in action periods, drawn per episode.
struct TimingModel {
  Range lidar, pose, targets;  // [periods] lidar and targets round to whole periods when drawn
};

/// Hull pose entries of the pose history, per step.
inline constexpr int kPoseEntries = 5;  // x [m], y [m], psi [rad], u [m/s], r [rad/s]

/// Bounds of a sane world state, checked after each action (docs/environment.md#divergence).
struct DivergenceLimits {
  Real max_speed = 0;     // [m/s] on |u| and |v|: max(10 x top speed, 10 m/s)
  Real max_yaw_rate = 0;  // [rad/s] on |r|
  Real min_x = 0, max_x = 0, min_y = 0, max_y = 0;  // [m] arena grown by diagonal + lidar range
};

/// Everything a step reads besides the mutable state, compiled from the scenario and the
/// per-world overrides of EnvConfig; immutable once the env is built.
struct EnvModel {
  Model model;  // steps every world; its wave lanes cover the largest sea in sea_models
  std::vector<Model> sea_models;  // [0] the scenario's sea, then one per overriding wave level
  int sea_of_level[4] = {-1, -1, -1, -1};  // index into sea_models of each preset level
  detail::LidarModel lidar;
  detail::MemoryModel memory;                   // the obstacle memory channel (sectors 0: none)
  TimingModel timing;                           // observation delays (dims.history 0: none)
  SensorSpec sensors;                           // what the boat's sensors get wrong
  double gnss_bias_decay = 0;                   // [-] the GNSS bias kept over one action period
  VesselVariationSpec vessel_variation;         // the vessel drawn per world and episode
  detail::EventRate dropout_rate;               // of a lidar return
  std::vector<detail::EventRate> surface_rate;  // of a water return per sector, by sea model
  LidarBackend lidar_backend = LidarBackend::kVectorized;
  detail::CollisionShapes collision;
  std::vector<detail::ObstacleShape> shapes;   // (num_obstacles)
  std::vector<Real> base_x, base_y, base_yaw;  // (num_obstacles) [m], [m], [rad] of the file
  std::vector<int> drums;                      // indices of the drifting obstacles
  detail::ResetRules resets;                   // start and goal rules, arena
  detail::EpisodeStart fallback{};
  std::optional<detail::GeneratorModel> generator;  // per-world layouts and water
  /// A chart's obstacles shared by every world (usv/chart_scenario.hpp), null without a chart.
  std::shared_ptr<const detail::StaticScene> scene;
  detail::ChartDraws chart_draws;  // every world's [uncharted_random] set
  int wake_slots = 0;              // slots for a world's woken chart drums
  Real wake_radius = 0;            // [m] a chart drum this near the hull wakes
  Real wake_stride = 0;            // [m] the hull's travel between waking checks
  detail::EpisodeStart scene_fallback{};
  detail::DrumDrift drift{};
  std::optional<detail::TrafficModel> traffic;                 // other vessels (usv/traffic.hpp)
  RewardSpec reward;                                           // Eqs. 13-18
  CollisionRule collision_rule = CollisionRule::kHullOrLidar;  // Eq. 14 or hull contact only
  int max_steps = 0;                                           // then `truncated`
  std::uint64_t seed = 0;                                      // of every RNG key
  DivergenceLimits limits;
  EnvSpec spec;  // the contract: observation scaling, action period, ring reach
  EnvDims dims;
};

// The env's per-world fields: X(name, type, width per world, in terms of `dims`). One table
// drives allocation and the state hash, so the determinism tests cover all of them.
// clang-format off
#define USV_ENV_FIELDS(X)                                                                    \
  X(obs, float, dims.obs_dim)               /* [-] observation, scaled per the spec */      \
  X(final_obs, float, dims.obs_dim)         /* [-] last observation of an ended episode */  \
  X(reward, float, 1)                       /* [-] of the last step */                      \
  X(terms, float, kNumRewardTerms)          /* [-] reward terms of the last step */         \
  X(true_features, float, dims.num_features) /* [m] noise-free pooled ranges */             \
  X(goal_x, float, 1)                       /* [m] */                                       \
  X(goal_y, float, 1)                       /* [m] */                                       \
  X(goal_distance, float, 1)                /* [m] at the previous step */                  \
  X(last_x, float, 1)                       /* [m] hull at the last action */               \
  X(last_y, float, 1)                       /* [m] */                                       \
  X(obstacle_x, float, dims.num_obstacles)  /* [m] */                                       \
  X(obstacle_y, float, dims.num_obstacles)  /* [m] */                                       \
  X(obstacle_yaw, float, dims.num_obstacles) /* [rad] */                                    \
  X(obstacle_vx, float, dims.num_obstacles) /* [m/s] drift */                               \
  X(obstacle_vy, float, dims.num_obstacles) /* [m/s] */                                     \
  X(obstacle_shape, detail::ObstacleShape, dims.num_obstacles) /* kind and size */        \
  X(obstacle_count, std::int32_t, 1)        /* [-] active slots [0, count) */               \
  X(drum_count, std::int32_t, 1)            /* [-] generated or woken drums */              \
  X(drum_first, std::int32_t, 1)            /* [-] slot of the first of them */             \
  X(drum_awake, std::uint64_t, dims.drum_words) /* chart drums woken this episode (bits) */ \
  X(obstacle_chart, std::int32_t, dims.num_obstacles) /* chart index of a woken drum, else -1 */ \
  X(obstacle_chart_kind, std::int8_t, dims.num_obstacles) /* ChartKind (chart scenes) */    \
  X(wake_x, Real, 1)                        /* [m] hull at the last drum-waking check */  \
  X(wake_y, Real, 1)                        /* [m] */                                       \
  X(goal_terminal, std::uint8_t, 1)         /* reaching the goal ends the episode */        \
  X(layout_attempts, std::int32_t, 1)       /* [-] layouts drawn at the last reset */       \
  X(arena_width, float, 1)                  /* [m] this episode's */                        \
  X(arena_height, float, 1)                 /* [m] */                                       \
  X(drum_windage_x, Real, 1)                /* [m/s] drums' windage drift: windage x wind */ \
  X(drum_windage_y, Real, 1)                /* [m/s] */                                     \
  X(terminated, std::uint8_t, 1)            /* goal, collision or divergence this step */   \
  X(truncated, std::uint8_t, 1)             /* step limit this step */                      \
  X(steps, std::int32_t, 1)                 /* in this episode */                           \
  X(world_sea, std::uint8_t, 1)             /* index into EnvModel::sea_models */           \
  X(world_noise_sigma, Real, 1)             /* [m] lidar noise */                          \
  X(traffic_first, std::int32_t, 1)         /* [-] slot of the first traffic vessel */      \
  X(traffic_count, std::int32_t, 1)         /* [-] traffic vessels this episode */          \
  X(traffic_vessel, detail::TrafficVessel, dims.max_traffic) /* motion states */           \
  X(encounter, colregs::Tracker, dims.max_traffic) /* the boat's, one per vessel */         \
  X(encounter_result, colregs::Result, dims.max_traffic) /* of the last ended episode */    \
  X(encounter_count, std::int32_t, 1)       /* [-] vessels of the last ended episode */  \
  X(pilot_obs, float, dims.pilot_lanes * dims.obs_dim) /* [-] policy vessels' observations */ \
  X(memory_stamp, std::uint16_t, dims.memory_cells) /* 1 + step a cell last returned, 0 never */ \
  X(memory_centre, std::int32_t, 2)         /* [-] absolute cell the memory grid is centred on */ \
  X(obs_history, float, dims.history * dims.obs_dim) /* [-] fresh observations, slot step % history */ \
  X(pose_history, Real, dims.history * kPoseEntries) /* hull poses, the same slots */     \
  X(observation_delay, float, dims.history > 0 ? 3 : 0) /* [periods] lidar, pose, targets */ \
  X(gnss_bias, Real, dims.gnss_bias)        /* [m] the position fix's drifting bias, x and y */
// clang-format on

struct BatchEnv::Impl {
  ScenarioSpec scenario;  // as given, for scenario(); the step never reads it
  EnvConfig config;
  EnvModel env;

  // mutable batch state, world-major
  State state;
#define USV_DECLARE_ENV_FIELD(name, type, width) AlignedVector<type> name;
  USV_ENV_FIELDS(USV_DECLARE_ENV_FIELD)
#undef USV_DECLARE_ENV_FIELD
  std::vector<EpisodeRecord> records, running;  // (nworld) finished, current
  // Policy vessels (docs/traffic.md#policy-vessels): their boats, lane w * pilot_lanes + j, in a
  // State of their own that the same dynamics step; the pilots that steer each entry's.
  State pilots;
  std::vector<std::shared_ptr<TrafficPilot>> pilot_of_entry;  // (traffic entries)
  AlignedVector<float> pilot_rows;           // (nworld x entry lanes x obs_dim) an entry's rows
  AlignedVector<float> pilot_actions;        // (nworld x pilot_lanes x 2) (push, turn)
  AlignedVector<float> pilot_entry_actions;  // (nworld x entry lanes x 2) an entry's actions
  // Chart scenes: each world's near list, the scene's listings within the lidar's range plus
  // kNearSkin of where it was gathered, regathered once the hull has gone kNearSkin from there.
  // A cache of the static scene, not state (not hashed): the casts and contacts it serves are
  // the same as a gather's, and the lists stream in world order where a gather's cells do not.
  AlignedVector<detail::SceneListing> near_list;  // (nworld x kNearCapacity)
  AlignedVector<std::int32_t> near_count;         // (nworld) entries; -1: too many, gather
  AlignedVector<Real> near_x, near_y;             // (nworld) [m] where gathered

  // per-thread scratch
  struct Scratch {
    detail::LidarScan scan;
    AlignedVector<Real> noisy_features;  // (rings x sectors) [m]
    fcl::CollisionResultd contact;
    fcl::Cylinderd cylinder{1.0, 1.0};  // a generated obstacle's FCL shape, resized per test
    fcl::Boxd box{1.0, 1.0, 1.0};
    detail::FeasibilityGrid grid;  // the generator's reset check
    detail::SceneQuery query;      // chart scenes: elements near the boat
    std::unique_ptr<detail::Box2dLidar> box2d;
    AlignedVector<Real> view_features;  // (rings x sectors) [m] a policy vessel's pooled ranges
  };
  std::vector<Scratch> scratch;

  // the file's obstacles: a generator's layout and the traffic fill the slots after them
  detail::ResetContext reset_context() const {
    return detail::ResetContext{env.resets,        env.shapes.data(),   env.base_x.data(),
                                env.base_y.data(), env.base_yaw.data(), env.dims.num_fixed,
                                env.fallback};
  }
  detail::ObstacleView obstacles_of(int w) const {
    const std::size_t o = static_cast<std::size_t>(w) * env.dims.num_obstacles;
    return detail::ObstacleView{obstacle_shape.data() + o, obstacle_x.data() + o,
                                obstacle_y.data() + o, obstacle_yaw.data() + o, obstacle_count[w]};
  }

  void allocate();                                 // compile_env.cpp
  void compile_world_variants();                   // world_variants.cpp
  void observe(int w, Scratch& s);                 // observe.cpp
  void draw_delays(int w, std::uint32_t episode);  // env_timing.cpp
  // the observation the policy reads, assembled from the fresh ones of step steps[w] and before
  void delay_observation(int w, float* out) const;  // env_timing.cpp
  // this episode's vessel into `start`, the file's unless it varies (env_sensors.cpp)
  void draw_vessel(int w, std::uint32_t episode, WorldStart& start) const;
  // the hull pose as the boat's sensors measure it now (env_sensors.cpp)
  std::array<Real, kPoseEntries> measure_pose(int w);
  // the lidar's faults: lost and quantised returns of the scan, water returns on the pooled
  // features the policy sees (observe.cpp)
  void lose_returns(int w, Scratch& s);
  void add_water_returns(int w, Real* seen);
  // the hull pose the navigation entries read: measured now, or pose_delay ago
  std::array<Real, kPoseEntries> navigation_pose(int w) const;  // env_timing.cpp
  void begin_episode(int w, Scratch& s);                        // episode.cpp
  detail::EpisodeStart draw_generated(int w, std::uint32_t episode, Scratch& s,
                                      WorldStart& start);  // episode.cpp
  void step_world(int w, bool valid_action, Scratch& s);   // episode.cpp
  bool diverged(int w) const;                              // episode.cpp
  void end_diverged(int w, Scratch& s);                    // episode.cpp
  // a slot in [0, num_obstacles), num_obstacles + a scene element, or -1
  int obstacle_in_contact(int w, Scratch& s);                           // episode.cpp
  int nearest_obstacle(int w, Scratch& s);                              // episode.cpp
  void record_collision(int w, int hit, EpisodeRecord& episode) const;  // episode.cpp
  void cast_world(int w, Scratch& s);        // observe.cpp: the noise-free scan of world w
  void update_near_list(int w, Scratch& s);  // observe.cpp
  void begin_chart_episode(int w, std::uint32_t episode, Scratch& s,
                           detail::EpisodeStart& e);         // scene_episode.cpp
  void wake_drums(int w);                                    // chart_worlds.cpp
  void drift_block(const detail::LaneBlock& block);          // batch_env.cpp
  detail::TrafficSlots traffic_slots(int w);                 // env_traffic.cpp
  void begin_traffic(int w, const detail::EpisodeStart& e);  // env_traffic.cpp
  detail::ColregsStep step_traffic(int w);                   // env_traffic.cpp
  void close_encounters(int w);                              // env_traffic.cpp
  void observe_targets(int w, float* out) const;             // env_traffic.cpp
  detail::MemoryView memory_of(int w);                       // observe.cpp
  // the obstacle memory channel, after the scan's returns `ranges` joined it
  void observe_memory(int w, const Real* ranges, const detail::LidarScan& scan, float* out);
  void begin_pilots(int w);                // env_pilots.cpp
  void place_piloted(int w);               // env_pilots.cpp
  void observe_pilots(int w, Scratch& s);  // env_pilots.cpp
  bool pilots_diverged(int w) const;       // env_pilots.cpp
  void drive_pilots();                     // env_pilots.cpp
  // the target channel of `own`, leaving out vessel `skip` (-1: none) and listing the boat too
  // where `with_boat` (a policy vessel's view)
  void fill_targets(int w, const colregs::Ship& own, Real psi, int skip, bool with_boat, Rng& rng,
                    float* out) const;  // env_traffic.cpp
  // the navigation entries of an observation, scaled per the spec
  void write_navigation(float* out, Real x, Real y, Real psi, Real u, Real r, Real to_x,
                        Real to_y) const;  // observe.cpp
  // the pooled ranges of an observation, scaled per the spec
  void write_ranges(float* out, const float* ranges) const;  // observe.cpp
  // the navigation entries and the pooled ranges of an observation, scaled per the spec
  void write_observation(float* out, Real x, Real y, Real psi, Real u, Real r, Real to_x, Real to_y,
                         const float* ranges) const;  // observe.cpp
};

inline constexpr int kNearCapacity = 32;  // listings of a world's near list
inline constexpr Real kNearSkin = 3;      // [m]

/// Refuses per-world overrides of EnvConfig of the wrong length or out of range, before anything
/// is compiled from them (world_variants.cpp).
void check_world_overrides(const EnvConfig& config);

/// Compiles the immutable part of the env from a scenario (without the per-world variants).
EnvModel compile_env(const ScenarioSpec& scenario, const EnvConfig& config);

/// The observation delays of `scenario` and of the worlds' overrides into `env` (env_timing.cpp).
void compile_timing(const ScenarioSpec& scenario, const EnvConfig& config, EnvModel& env);

/// The sensors of `scenario` into `env` (env_sensors.cpp); the water returns' rates once the
/// sea models are known (compile_surface_rates).
void compile_sensors(const ScenarioSpec& scenario, EnvModel& env);
void compile_surface_rates(EnvModel& env);

/// Bytes [B] per world of the env compiled from `scenario` (env_memory.cpp; usv/env.hpp's
/// env_world_bytes), and its refusal of `num_worlds` that the machine cannot hold, naming `what`.
std::uint64_t world_bytes(const EnvModel& env, const ScenarioSpec& scenario);
std::uint64_t require_world_memory(const EnvModel& env, const ScenarioSpec& scenario,
                                   int num_worlds, const std::string& what);

}  // namespace usv

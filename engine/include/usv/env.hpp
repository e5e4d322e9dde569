#pragma once
/// @file env.hpp
/// The batched environment: N worlds of a scenario stepped in lockstep. Observations, rewards
/// and flags are written into preallocated world-major buffers; an episode that ends is reset in
/// the same step, its last observation kept in final_observations (docs/environment.md).

#include "usv/env_spec.hpp"
#include "usv/scenario.hpp"
#include "usv/state.hpp"
#include "usv/traffic_pilot.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace usv {

namespace colregs {
struct Result;  // usv/colregs.hpp
}

enum class LidarBackend {
  kVectorized,  // windowed ray casting against the FCL-derived cross-sections
  kBox2D,       // the reference: one b2World::RayCast per beam
};

/// A world's own start pose and first goal in place of the drawn ones (missions on a chart).
struct WorldMission {
  double start_x = 0, start_y = 0;  // [m]
  double start_heading = 0;         // [rad] CCW from +x
  double goal_x = 0, goal_y = 0;    // [m]
};

/// Run-time settings, separate from the scenario (docs/style.md#scenarios-and-run-time-settings).
struct EnvConfig {
  int num_worlds = 1;
  int num_threads = 1;
  std::uint64_t seed = 0;
  LidarBackend lidar = LidarBackend::kVectorized;
  /// Global index of world 0 in every RNG key, so a large batch split into chunks of worlds
  /// draws the same episodes as one batch (world w of this env is world first_world + w).
  std::uint32_t first_world = 0;

  // Per-world overrides, for studies whose cells are the worlds of one batch (usv sweep). Each is
  // empty (every world as the scenario says) or holds one entry per world.
  /// RNG key of each world in place of first_world + w. Worlds sharing a key draw the same
  /// episodes (starts, goals, obstacles, wave phases, noise samples): common random numbers, so
  /// two cells differ only by their settings.
  std::vector<std::uint32_t> world_key;
  /// Wave level 0..3 (wave_level()) of each world in place of the scenario's sea state, or -1 for
  /// the scenario's own; the scenario's wave direction is kept, as a file saying `level = L` would.
  std::vector<int> world_wave_level;
  /// Lidar noise variance [m^2] of each world in place of the scenario's.
  std::vector<double> world_noise_variance;
  /// Every episode of world w starts at world_mission[w] instead of a drawn start and goal
  /// (the obstacles are drawn as usual).
  std::vector<WorldMission> world_mission;
  /// At most this many of the scenario's traffic vessels in each world (-1: all it draws): a
  /// density axis (usv sweep --vessels). A world draws its first vessels as it would without the
  /// limit, so densities of one key nest: 2 vessels are the first 2 of 4. No traffic, no limit.
  std::vector<int> world_traffic_limit;
  /// Sensing delay [s] of each world in place of the scenario's timing (-1: the scenario's):
  /// the whole observation (ranges, pose and target channel) that old, a latency axis (usv sweep
  /// --latency; docs/environment.md#timing). At most kMaxObservationDelay.
  std::vector<double> world_observation_delay;
  /// Relative half-width of every vessel factor of each world in place of the scenario's
  /// [vessel_variation] (-1: the scenario's): its thrust, damping, mass and nozzle factors each
  /// drawn in [1 - s, 1 + s] per episode, a vessel-perturbation axis (usv sweep
  /// --vessel-spread; docs/environment.md#vessel-variation). At most kMaxVesselSpread.
  std::vector<double> world_vessel_spread;
};

inline constexpr double kMaxVesselSpread = 0.75;  // keeps every factor within [0.25, 1.75]

/// kDiverged: the world's state went non-finite or physically absurd, or its action was NaN/inf
/// (docs/environment.md#divergence); the world was reset, the other worlds are unaffected.
enum class Outcome : std::uint8_t {
  kNone = 0,
  kSuccess = 1,
  kCollision = 2,
  kLost = 3,
  kDiverged = 4
};

/// The outcome's lower-case name: "none", "success", "collision", "lost" or "diverged".
const char* outcome_name(Outcome o);

/// Reward terms of Eqs. 13-18 and the optional COLREG term (docs/traffic.md#colreg-reward; 0
/// unless the scenario weights it), in this order everywhere (records, metrics).
enum RewardTerm {
  kGoalTerm,
  kCollisionTerm,
  kAvoidanceTerm,
  kHeadingTerm,
  kDistanceTerm,
  kTimeTerm,
  kColregsTerm,
  kNumRewardTerms
};
inline constexpr const char* kRewardTermNames[kNumRewardTerms] = {
    "goal", "collision", "avoidance", "heading", "distance", "time", "colregs"};

/// A finished episode of one world.
struct EpisodeRecord {
  float episode_return = 0;  // sum of rewards
  std::int32_t length = 0;   // steps
  Outcome outcome = Outcome::kNone;
  float terms[kNumRewardTerms] = {};  // each term summed over the episode
  float path_length = 0;              // [m] the hull's path, summed per action period
  /// Collisions: the obstacle hit (its slot: the scenario's obstacles first, then a generator's
  /// layout), the hull's FCL contact or,
  /// by the lidar rule, the obstacle nearest the hull; -1 otherwise.
  std::int32_t collision_obstacle = -1;
  /// Collisions: the ObstacleKind of that obstacle (a generated one has no entry in the
  /// scenario's list); -1 otherwise.
  std::int32_t collision_kind = -1;
  /// Chart scenes (usv/chart_scenario.hpp): the index in ChartSpec::obstacles of what was hit
  /// (collision_obstacle is then num_obstacles() + that index), -1 for a drawn
  /// `[uncharted_random]` one or no collision.
  std::int32_t collision_chart_obstacle = -1;
  std::int32_t collision_chart_kind = -1;  // chart scenes: the ChartKind of what was hit
  std::int8_t collision_charted = -1;      // chart scenes: 1 charted, 0 uncharted, -1 none
};

class BatchEnv {
 public:
  /// Compiles the scenario and allocates every buffer; throws InputError for a bad scenario.
  BatchEnv(const ScenarioSpec& scenario, const EnvConfig& config);
  ~BatchEnv();
  BatchEnv(BatchEnv&&) noexcept;
  BatchEnv& operator=(BatchEnv&&) noexcept;

  /// Starts a new episode in every world and writes their first observations.
  void reset();
  /// Applies `actions` [num_worlds x 2] of (push, turn), advances one action period, writes
  /// observations, rewards and flags, and resets the worlds whose episode ended. A NaN or
  /// infinite action, or a state that diverged, ends its world's episode only, as
  /// Outcome::kDiverged: reward 0, terminated, final observation the last finite one (the
  /// previous step's), then the world is reset. No allocation.
  void step(const float* actions);

  /// Moves world w's goal to (x, y) [m] now: its observation's goal entries and the distance
  /// that Eq. 17 differences are rewritten, so the move earns no reward. A terminal goal ends
  /// the episode in success when reached (Eq. 13); a waypoint (terminal false) does not, and
  /// earns no goal reward. A reset makes the goal terminal again. For mission runners that
  /// feed a policy local targets (Sec. 4.3); not thread-safe against step().
  void set_goal(int w, double x, double y, bool terminal);

  int num_worlds() const;
  int obs_dim() const;  // 4 + rings x sectors
  /// The observation and action contract of this env (usv/env_spec.hpp).
  const EnvSpec& spec() const;
  const ScenarioSpec& scenario() const;
  const Model& model() const;

  /// [num_worlds x obs_dim]: (d, theta, u, r, lidar features), scaled per the scenario.
  const float* observations() const;
  /// [num_worlds x obs_dim]: where an episode ended this step, its last observation.
  const float* final_observations() const;
  const float* rewards() const;            // [num_worlds]
  const std::uint8_t* terminated() const;  // [num_worlds] goal, collision or divergence
  const std::uint8_t* truncated() const;   // [num_worlds] step limit this step
  /// [num_worlds]: the episode that ended this step where terminated or truncated is set.
  const EpisodeRecord* episode_records() const;

  /// Noise-free pooled ranges [num_worlds x rings x sectors] [m] (reward, termination, tests).
  const float* true_features() const;
  /// Goal positions [num_worlds] [m].
  const float* goal_x() const;
  const float* goal_y() const;
  /// Obstacle positions [num_worlds x num_obstacles] [m] and yaws [rad]. num_obstacles() is the
  /// slots per world; world w uses the first obstacle_counts()[w] of them (all of them without
  /// a generator).
  const float* obstacle_x() const;
  const float* obstacle_y() const;
  const float* obstacle_yaw() const;
  int num_obstacles() const;
  const std::int32_t* obstacle_counts() const;  // [num_worlds]

  /// Ground velocities [num_worlds x num_obstacles] [m/s] of the obstacles: drums' drift,
  /// traffic vessels' motion, 0 for the rest.
  const float* obstacle_vx() const;
  const float* obstacle_vy() const;

  /// Traffic (usv/traffic.hpp): world w's vessels are the obstacle slots [traffic_first()[w],
  /// traffic_first()[w] + traffic_counts()[w]), of kind kVessel.
  const std::int32_t* traffic_first() const;   // [num_worlds]
  const std::int32_t* traffic_counts() const;  // [num_worlds]
  /// Vessels per world at most (0 without traffic).
  int max_traffic() const;
  /// Where an episode ended this step, the COLREG outcome of the boat's encounter with each of
  /// its vessels (usv/colregs.hpp) [num_worlds x max_traffic()]; the first
  /// encounter_counts()[w] entries of world w are that episode's.
  const colregs::Result* encounter_results() const;
  const std::int32_t* encounter_counts() const;  // [num_worlds]

  /// Policy traffic (usv/traffic_pilot.hpp, docs/traffic.md#policy-vessels): `pilot` steers
  /// the vessels of [[traffic.vessels]] entry `entry` (one of motion "policy") from the next
  /// step on; step() refuses to run while such an entry has none. Throws InputError for another
  /// entry or a null pilot.
  void set_traffic_pilot(int entry, std::shared_ptr<TrafficPilot> pilot);
  /// Policy vessels per world at most: world w's are lanes [w * pilot_lanes(), (w + 1) *
  /// pilot_lanes()) of pilot_state(), their observations [num_worlds x pilot_lanes() x
  /// obs_dim()] in pilot_observations() (zeros for a lane without a steering vessel).
  int pilot_lanes() const;
  const State& pilot_state() const;
  const float* pilot_observations() const;

  /// One world's water and obstacles as a file would write them: its arena, its obstacles
  /// with their poses now, and for draw_layout the start; for planners, viewers and tools
  /// (allocates; not for the step loop).
  struct WorldLayout {
    double arena_width = 0, arena_height = 0;  // [m]
    std::vector<ObstacleSpec> obstacles;
    double start_x = 0, start_y = 0, goal_x = 0, goal_y = 0;  // [m] (start: draw_layout only)
    int attempts = 0;       // layouts drawn at the reset (0 without a generator)
    bool fallback = false;  // no draw was solvable: the file's own layout
    int wave_level = -1;    // a generator's drawn level, -1 for the scenario's sea
    double current_speed = 0, wind_speed = 0;  // [m/s]
    double noise_variance = 0;                 // [m^2]
  };
  /// The current layout of world w.
  WorldLayout layout(int w) const;
  /// The layout a reset of `episode` in the world of RNG key `world_key` draws, without
  /// stepping anything (usv scenario check).
  WorldLayout draw_layout(std::uint32_t world_key, std::uint32_t episode) const;
  /// The vessel dynamics state (pose, velocities, actuators, waves).
  const State& state() const;
  /// Steps taken in the current episode of each world.
  const std::int32_t* episode_steps() const;
  /// [num_worlds x kNumRewardTerms]: each reward term of the last step (Eqs. 13-18 and the
  /// COLREG term), in
  /// RewardTerm order; they add up to rewards(). Zero after reset().
  const float* step_terms() const;

  /// Number of beams per lidar ring, and each beam's angle [rad] from the bow, counter-clockwise
  /// (beam 0 at the starboard edge of the fan).
  int num_beams() const;
  std::vector<float> beam_angles() const;
  /// Casts the noise-free lidar of `world` at its current pose anew and writes the range [m] of
  /// every beam of every ring to `ranges` [rings x num_beams()], max_range where a beam returns
  /// nothing: what true_features() pools. For viewers; allocates, not for the step loop.
  void cast_beams(int world, float* ranges) const;

  /// Share of `samples` reset draws (worlds 0..samples-1, episode 1) whose goal a boat cruising
  /// at `speed` [m/s] reaches within the step limit along the shortest grid path around the
  /// obstacles; the mean ratio of that path to the straight line; and the share of draws that
  /// fell back to the file's layout after 256 rejections.
  /// With a generator, `feasible` is the share of all layouts drawn that were solvable, and
  /// `redrawn` the share of resets whose first layout was not
  /// (docs/scenario-format.md#generator-optional). `detoured`: the share of draws whose shortest
  /// path is over 1.25 x the straight line (the layout makes the boat go around, e.g. through a
  /// line's gap).
  struct ResetFeasibility {
    double feasible = 0, mean_detour = 0, fallback = 0;
    double detoured = 0;
    double redrawn = 0, mean_attempts = 1;
    double mean_obstacles = 0;  // per accepted layout
  };
  ResetFeasibility reset_feasibility(double speed, int samples) const;

  /// Range [m] at which each lidar ring's beams meet the water (max_range for rising rings).
  std::vector<float> ring_reach() const;

  /// FNV-1a hash of the whole mutable state: the vessel State and every per-world env field
  /// (observations, rewards, flags, goals, obstacles, episode bookkeeping). Equal for any
  /// thread count (determinism tests).
  std::uint64_t state_hash() const;
  /// The same over world w alone: equal for the same world whatever the batch size.
  std::uint64_t world_hash(int w) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace usv

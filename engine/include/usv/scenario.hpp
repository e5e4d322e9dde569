#pragma once
/// @file scenario.hpp
/// Scenario files (TOML, docs/scenario-format.md): the vessel, the water, the arena and its
/// obstacles, the lidar, the reward of Eqs. 13-18 and the episode rules of Sec. 4.2.

#include "usv/chart.hpp"
#include "usv/generator.hpp"
#include "usv/model.hpp"
#include "usv/traffic.hpp"
#include "usv/vessel.hpp"
#include "usv/water.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace usv {

/// kVessel: a traffic vessel's hull (usv/traffic.hpp), a box like a reef's footprint.
enum class ObstacleKind { kBuoy, kDrum, kReef, kVessel };
inline constexpr int kNumObstacleKinds = 4;
inline constexpr const char* kObstacleKindNames[kNumObstacleKinds] = {"buoy", "drum", "reef",
                                                                      "vessel"};

/// Boxes (reefs, vessels) have a length, width and yaw; the others are vertical cylinders.
constexpr bool is_box(ObstacleKind kind) {
  return kind == ObstacleKind::kReef || kind == ObstacleKind::kVessel;
}

/// One obstacle. Buoys and drums are vertical cylinders; reefs are boxes. Heights are measured
/// from the still-water surface up to the obstacle's top (what a lidar beam can hit).
struct ObstacleSpec {
  ObstacleKind kind = ObstacleKind::kBuoy;
  double x = 0, y = 0;   // [m] centre, world frame
  double radius = 0.25;  // [m] buoys and drums
  double length = 1.0;   // [m] reefs: along their yaw
  double width = 0.5;    // [m] reefs: across
  double yaw = 0.0;      // [rad] reefs
  double height = 0.5;   // [m] top above the water
};

/// Lidar: VLP-16-like rings down-sampled to 2D scans and pooled into sectors (Sec. 3.4).
struct LidarSpec {
  std::vector<double> ring_elevations = {1.0 * kPi / 180, -7.0 * kPi / 180, -15.0 * kPi / 180};
  double fan = kPi;                 // [rad] frontal fan, centred on the bow
  double beam_spacing = kPi / 180;  // [rad] horizontal beam spacing
  int sectors = 30;                 // [-] per ring (6 degrees each for a 180-degree fan)
  double max_range = 10.0;          // [m] horizontal range of "no return"
  double mount_height = 0.35;       // [m] above the water, at the hull centre
  double noise_variance = 0.0;      // [m^2] per-beam Gaussian noise on returns (observation only)
};

/// Reward of Eqs. 13-18; every coefficient can be set in the scenario file.
struct RewardSpec {
  double goal_radius = 1.0;            // [m] lambda, Eq. 13
  double goal_reward = 100.0;          // Eq. 13
  double collision_range = 0.5;        // [m] eta_c, Eq. 14
  double collision_reward = -100.0;    // Eq. 14
  double avoid_inner = 1.0;            // [m] eta_d, Eq. 15 (continuity of -1/min at 1 m)
  double avoid_outer = 2.0;            // [m] eta_u, Eq. 15
  double heading_window = 1.0;         // [rad] |theta| < window earns the heading reward, Eq. 16
  double heading_reward = 0.5;         // Eq. 16 (its negative outside the window)
  double distance_coefficient = -0.5;  // Cr, Eq. 17, times the change of goal distance [m]
  double time_reward = -0.1;           // Eq. 18, per step
  // The COLREG term (docs/traffic.md#colreg-reward), off at 0: a reward for each violation flag
  // as it is committed, and per step a reward per unit of the approaching vessels' closeness,
  // exp(-range / length), the length longer in the starboard sector.
  double colregs_violation_reward = 0.0;  // per violation flag (usv/colregs.hpp)
  double colregs_closeness_reward = 0.0;  // per step and unit of closeness
  double colregs_closeness_length = 2.0;  // [m] decay length outside the starboard sector
};

enum class CollisionRule {
  kHull,         // hull box in contact with an obstacle (FCL)
  kHullOrLidar,  // that, or the paper's Eq. 14: noise-free min(laser_data) < eta_c
};

enum class StartRule { kFixed, kRandom };

/// Episode rules and reset distributions.
struct EpisodeSpec {
  int max_steps = 200;  // Table 3, max_ep_steps; then `truncated`
  CollisionRule collision = CollisionRule::kHullOrLidar;
  StartRule start = StartRule::kFixed;
  double start_x = 1.5, start_y = 1.5;  // [m] fixed start
  double start_heading = kPi / 4;       // [rad] fixed start
  double clearance = 1.0;               // [m] start and goal keep this much water from obstacles
  double margin = 1.0;                  // [m] start and goal keep this far inside the arena
  double min_goal_distance = 3.0;       // [m] start-to-goal distance range
  double max_goal_distance = 20.0;
  double obstacle_jitter = 0.0;  // [m] uniform offset of each obstacle per episode
  bool face_goal = false;        // the boat starts heading for the goal (traffic encounters)
  bool start_underway = false;   // ... at its top speed, full push settled (not from rest)
};

/// Drifting drums: first-order relaxation toward the local water velocity plus windage
/// (docs/physics.md#drifting-drums).
struct DrumSpec {
  double windage = 0.035;      // [-] drift speed / wind speed (drag balance, ~3 %)
  double time_constant = 2.0;  // [s] relaxation of the drum's velocity
};

/// An AIS/ARPA-like target list after the lidar (docs/traffic.md#target-channel): the `count`
/// nearest traffic vessels within `range`, each as its position and velocity relative to the
/// boat in the body frame, DCPA and TCPA; empty entries where fewer are in range.
struct TargetChannelSpec {
  int count = 0;               // [-] targets K; 0: no channel (the paper's 94-input contract)
  double range = 50.0;         // [m]
  double position_sigma = 0;   // [m] noise on each relative position coordinate
  double velocity_sigma = 0;   // [m/s] noise on each relative velocity coordinate
  double dropout = 0;          // [-] probability that a target in range is missing in a step
  double tcpa_horizon = 60.0;  // [s] TCPA is clipped to [0, horizon]; the observed scale
};

inline constexpr int kMaxMemorySectors = 360;
inline constexpr int kMaxMemoryReach = 256;  // [-] range / cell at most: the grid's half side

/// The obstacle memory channel (docs/environment.md#obstacle-memory): the lidar returns of the
/// last `age` seconds, kept in the world frame on a grid of `cell` [m] around the boat, read each
/// step as the nearest remembered return per body-frame sector over the full circle.
struct MemorySpec {
  int sectors = 0;      // [-] over 360 deg, at most kMaxMemorySectors; 0: no channel
  double range = 15.0;  // [m] returns farther away are not read (and read as this)
  double age = 30.0;    // [s] returns older than this are forgotten; 0: this step's only
  double cell = 0.5;    // [m] grid cell: two returns this close are one
};

/// Observation scaling (docs/scenario-format.md#observation-optional).
struct ObservationSpec {
  bool normalize = true;  // d / arena diagonal, theta / pi, u / 1.5 m/s, r / 1 rad/s, range / max
  double goal_distance_scale = 0;  // [m] d is divided by this when > 0, else by the diagonal
  TargetChannelSpec targets;
  MemorySpec memory;
};

inline constexpr double kMaxObservationDelay = 2.0;  // [s] of any stream

/// The deployed system's timing (docs/environment.md#timing): how old each part of the
/// observation is when the policy reads it, and how long a new command waits before it acts.
/// Each observation delay is drawn per world and episode from its range; all zero (the default):
/// every observation fresh and every command acting at once, as the paper's simulator has it.
struct TimingSpec {
  Range lidar_delay;         // [s] pooled ranges and the memory channel: whole action periods
  Range pose_delay;          // [s] goal distance and bearing, surge, yaw rate: interpolated
  Range targets_delay;       // [s] the target channel: whole action periods
  double command_delay = 0;  // [s] the previous command holds this long into each period
  bool delays_observation() const {
    return lidar_delay.max > 0 || pose_delay.max > 0 || targets_delay.max > 0;
  }
};

/// What the boat's sensors get wrong (docs/environment.md#sensors), beside the lidar's range
/// noise (LidarSpec::noise_variance): all 0 by default. The observation alone sees it; the reward,
/// the collision rule and the scripted expert read the truth.
struct SensorSpec {
  double gnss_sigma = 0;        // [m] white noise on each position coordinate, per observation
  double gnss_bias_sigma = 0;   // [m] standard deviation of the drifting bias, per coordinate
  double gnss_bias_time = 60;   // [s] the bias's correlation time (first-order Gauss-Markov)
  double heading_sigma = 0;     // [rad] compass / IMU heading noise
  double yaw_rate_sigma = 0;    // [rad/s] gyro noise
  double speed_sigma = 0;       // [m/s] speed-over-ground noise on the surge reading
  double lidar_dropout = 0;     // [-] probability that a return is lost
  double lidar_resolution = 0;  // [m] returns are rounded to whole multiples of this
  double surface_returns = 0;   // [1/m] per downward beam, a water return per metre of Hs
  bool noisy_pose() const {
    return gnss_sigma > 0 || gnss_bias_sigma > 0 || heading_sigma > 0 || yaw_rate_sigma > 0 ||
           speed_sigma > 0;
  }
  bool lidar_faults() const {
    return lidar_dropout > 0 || lidar_resolution > 0 || surface_returns > 0;
  }
};

/// The vessel drawn per world and episode as a perturbation of the vessel file's
/// (docs/environment.md#vessel-variation): a factor on each of its jet thrust, hull damping,
/// mass with added mass and inertia, nozzle deflection and the jets' time constants (command
/// lag and spin-down), uniform in its range. All 1 (the default): every world the vessel of
/// the file.
struct VesselVariationSpec {
  Range thrust{1, 1}, damping{1, 1}, mass{1, 1}, nozzle{1, 1}, lag{1, 1};  // [-]
  bool varies() const {
    for (const Range* r : {&thrust, &damping, &mass, &nozzle, &lag}) {
      if (r->min != 1 || r->max != 1) return true;
    }
    return false;
  }
};

/// A whole scenario as written in its file.
struct ScenarioSpec {
  std::string name;
  std::string source;  // file it was read from
  VesselSpec vessel;
  WaterSpec water;
  StepSpec step;
  double arena_width = 15, arena_height = 15;  // [m], origin at the bottom-left corner
  std::vector<ObstacleSpec> obstacles;
  LidarSpec lidar;
  RewardSpec reward;
  EpisodeSpec episode;
  DrumSpec drums;
  ObservationSpec observation;
  TimingSpec timing;
  SensorSpec sensors;
  VesselVariationSpec vessel_variation;
  /// Per-world layouts and water drawn at every episode (usv/generator.hpp), beside the fixed
  /// obstacles above.
  std::optional<GeneratorSpec> generator;
  /// A chart under the boat (usv/chart_scenario.hpp): its obstacles a static scene shared by
  /// every world, beside the obstacles above; null without one.
  std::shared_ptr<const ChartSpec> chart;
  /// Other vessels that move (usv/traffic.hpp), none without a `[traffic]` section.
  std::optional<TrafficSpec> traffic;
};

/// Loads and validates a scenario file; the vessel file it names is resolved relative to it.
/// Any bad key, type, range, or an obstacle overlapping the fixed start, throws InputError
/// naming file, line and key; nothing is returned half-loaded. Each override is one line of TOML
/// merged over the file before validation, e.g. `lidar.rings_deg = [1]` (a single-line lidar);
/// an error in an overridden value names the override instead of a line of the file.
ScenarioSpec load_scenario_file(const std::string& path,
                                const std::vector<std::string>& overrides = {});

/// Parses scenario TOML text (`source_name` for messages, `base_dir` for the vessel path).
ScenarioSpec parse_scenario(const std::string& text, const std::string& source_name,
                            const std::string& base_dir,
                            const std::vector<std::string>& overrides = {});

/// Scenario name for a short form: "phase1" -> <scenarios>/phase1.toml, "traffic/head-on" ->
/// <scenarios>/traffic/head-on.toml; a name ending in .toml or naming a file passes through.
std::string resolve_scenario_path(const std::string& name_or_path);

/// A shipped file of one of the scenario folder's subfolders by its short name: "default" in
/// `folder` "dwa" -> <scenarios>/dwa/default.toml; anything with a '/' or ending in ".toml" is a
/// path and passes through.
std::string resolve_shipped_path(const std::string& folder, const std::string& name_or_path);

}  // namespace usv

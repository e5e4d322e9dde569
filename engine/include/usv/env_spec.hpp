#pragma once
/// @file env_spec.hpp
/// The env's contract in one place: what each observation entry means and how it is scaled, the
/// action bounds and their mapping to the jets, the action period, the lidar geometry that the
/// observation is pooled from, and the boat's top speed. Trainers, the expert, DWA, policy files,
/// the viewer, the demo recorder, the benchmarks and the deployment library all read it; none
/// re-derives it (docs/architecture.md#the-envs-contract-one-envspec).

#include "usv/scenario.hpp"

#include <string>
#include <vector>

namespace usv {

/// Indices of the observation vector: four navigation entries, then the pooled lidar,
/// ring-major (index kObsLidar + ring * sectors + sector, sector 0 at the starboard edge).
enum ObservationIndex : int {
  kObsGoalDistance = 0,  // d, Sec. 3.4
  kObsGoalBearing = 1,   // theta, > 0 to port
  kObsSurge = 2,         // u
  kObsYawRate = 3,       // r
  kObsLidar = 4,
};

/// Entries of one target of the target channel (docs/traffic.md#target-channel), in this
/// order: present (1, or 0 for an empty entry, whose other entries are 0), position of the
/// target relative to the boat in the body frame (x forward, y to port), its velocity relative
/// to the boat's in the body frame, DCPA, TCPA (clipped to [0, horizon]).
inline constexpr int kTargetFeatures = 7;

/// One named block of the observation vector; observed value = physical value * scale.
struct ObservationField {
  std::string name;  // e.g. "goal_distance"
  std::string unit;  // of the physical value, e.g. "m"
  int offset = 0;    // first index in the observation vector
  int count = 1;     // entries in the block
  float scale = 1;   // [1/unit]
};

/// Multipliers from physical values to observed ones (all 1 when observation.normalize is off).
struct ObservationScale {
  float goal_distance = 1;  // [1/m] 1 / arena diagonal
  float goal_bearing = 1;   // [1/rad] 1 / pi
  float surge = 1;          // [s/m] 1 / top speed
  float yaw_rate = 1;       // [s/rad] 1 rad/s full scale
  float range = 1;          // [1/m] 1 / lidar max range
};

/// Multipliers of the target channel's entries (all 1 when observation.normalize is off). Apart
/// from ObservationScale, which is the paper's contract that policy files carry.
struct TargetScale {
  float range = 1;     // [1/m] target positions and DCPA: 1 / the channel's range
  float velocity = 1;  // [s/m] relative velocities: 1 / top speed
  float time = 1;      // [1/s] TCPA: 1 / the channel's horizon
};

/// The action: a policy emits a in [-1, 1]^2; the env takes (push, turn) with push in [0, 1]
/// (both jets' thrust fraction) and turn in [-1, 1] (nozzle deflection, > 0 to port), and clips
/// to those bounds. The affine map between them is the policies' tanh range onto the env's.
inline constexpr int kActionDim = 2;
inline constexpr float kActionLow[kActionDim] = {0.0f, -1.0f};  // env (push, turn)
inline constexpr float kActionHigh[kActionDim] = {1.0f, 1.0f};
inline constexpr float kPolicyActionScale[kActionDim] = {0.5f, 1.0f};  // env = scale a + offset
inline constexpr float kPolicyActionOffset[kActionDim] = {0.5f, 0.0f};

/// push = (a0 + 1) / 2 and turn = a1. Written as 0.5 (a0 + 1), which equals 0.5 a0 + 0.5 to the
/// bit (halving is exact), so a policy file's scale/offset form acts the same.
inline void policy_to_env_action(const float* policy_action, float* env_action) {
  env_action[0] = 0.5f * (policy_action[0] + 1.0f);
  env_action[1] = policy_action[1];
}

/// The inverse, for recording an env action (a demonstration) in policy space.
inline void env_to_policy_action(const float* env_action, float* policy_action) {
  policy_action[0] = 2.0f * env_action[0] - 1.0f;
  policy_action[1] = env_action[1];
}

/// Everything a consumer of the env needs to know about its observations and actions.
struct EnvSpec {
  int obs_dim = 0;  // kObsLidar + num_rings * sectors + targets * kTargetFeatures + memory sectors
  int action_dim = kActionDim;
  int num_rings = 0;      // lidar rings in the observation
  int sectors = 0;        // per ring
  int beams = 0;          // per ring, across the fan (sensors/lidar.cpp)
  int targets = 0;        // entries of the target channel (0: none)
  int target_offset = 0;  // first index of the channel: after the lidar
  TargetScale target_scale;
  int memory_sectors = 0;  // entries of the obstacle memory channel (0: none)
  int memory_offset = 0;   // its first index: after the target channel
  float memory_scale = 1;  // [1/m] 1 / the memory's range (1 when observation.normalize is off)
  std::vector<ObservationField> observation;  // navigation entries, then one block per ring
  ObservationScale scale;
  double action_period = 0;  // [s] physics_dt * substeps: one action per period
  double top_speed = 0;      // [m/s] straight-line speed at full push in calm water
  double max_range = 0;      // [m] lidar range of "no return"
  /// [m] per ring: where its beams meet the water (max_range for rising rings), Sec. 3.4.
  std::vector<float> ring_reach;
  /// One line saying what each observation index means (stored in policy files).
  std::string observation_layout;
};

/// The spec of the env a scenario compiles to; throws InputError for a bad scenario.
EnvSpec describe(const ScenarioSpec& scenario);

}  // namespace usv

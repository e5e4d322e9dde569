#pragma once
/// @file policy_file.hpp
/// The deployable actor: the trained MLP, its observation normaliser, log_std and the action
/// mapping, as a self-describing little-endian binary file "USVPOL1\0" (version 2 adds the
/// observation contract, version 3 its target channel) with an FNV-1a checksum
/// (docs/policy-format.md). Loading validates everything and throws InputError naming the file and
/// the field; nothing is returned half-loaded. The actor is evaluated by a fixed-order kernel
/// (act()), so an action is a pure function of the file and the observation: independent of batch
/// size, chunking and thread count, and reproducible bitwise by a plain C loop.

#include "usvrl/nn/mlp.hpp"
#include "usvrl/ppo/ppo.hpp"

#include "usv/env_spec.hpp"
#include "usv/scenario.hpp"

#include <Eigen/Dense>

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

/// One affine layer, weights row-major (out x in) as in the file: row o holds output o's inputs.
struct PolicyLayer {
  Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> weight;
  Eigen::VectorXf bias;
};

/// The normalisation the trainer applied: o' = clip((o - mean) * inv_std, -clip, clip), with
/// inv_std = 1 / sqrt(var + eps) exactly as ObservationNormalizer::apply computed it in float.
/// Disabled, observations enter the actor as they are.
struct PolicyNormalizer {
  bool enabled = false;
  Eigen::VectorXf mean;     // (obs_dim)
  Eigen::VectorXf inv_std;  // (obs_dim)
  float clip = 10.0f;
};

/// What a deployed policy needs to build its observation from a real lidar itself (policy file
/// version 2, docs/policy-format.md#observation-contract): the lidar geometry and the
/// ObservationScale of the env it was trained in, as describe(scenario) gives them. Version-1
/// files carry none (present = false).
struct ObservationContract {
  bool present = false;
  std::vector<double> ring_elevations;  // [rad] per ring of the observation, > 0 up
  int sectors = 0;                      // per ring
  int beams = 0;                        // per ring, beam 0 at the starboard edge of the fan
  double fan = 0;                       // [rad] centred on the bow
  double beam_spacing = 0;              // [rad]
  double max_range = 0;                 // [m] horizontal range of "no return"
  double mount_height = 0;              // [m] of the lidar above the water
  double action_period = 0;             // [s] one action per period
  std::vector<float> ring_reach;        // [m] EnvSpec::ring_reach: returns beyond are water
  ObservationScale scale;               // observed = physical * scale
  /// Version 3: the target channel after the lidar (docs/traffic.md#target-channel), so that a
  /// boat can build it from its AIS/ARPA targets; target_count 0 without one (a version-2 file
  /// of a traffic policy leaves the channel's settings to the scenario).
  int target_count = 0;            // [-] K targets, nearest first
  double target_range = 0;         // [m] targets farther are left out
  double target_tcpa_horizon = 0;  // [s] TCPA is clipped to [0, horizon]
  TargetScale target_scale;        // observed = physical * scale
};

/// The contract of the env `scenario` compiles to (describe(scenario) and its lidar).
ObservationContract observation_contract(const ScenarioSpec& scenario);

struct Policy {
  MlpSpec spec;  // sizes {obs_dim, hidden..., action_dim}; ReLU hidden layers; output tanh/linear
  std::vector<PolicyLayer> layers;
  PolicyNormalizer normalizer;
  Eigen::VectorXf log_std;  // (action_dim) of the Gaussian; act() uses its mean only
  /// env action k = action_scale[k] * a_k + action_offset[k] (policy_to_env_action: push = (a0 + 1)
  /// / 2, turn = a1).
  Eigen::VectorXf action_scale, action_offset;
  std::string scenario;            // name of the scenario it was trained on
  std::string observation_layout;  // what each observation index means
  ObservationContract contract;    // the observation's lidar geometry and scales (deployment)

  int obs_dim() const { return spec.sizes.front(); }
  int action_dim() const { return spec.sizes.back(); }
  /// Weights and biases of the actor (180,482 for the paper's 94 -> 512 -> 256 -> 2).
  std::int64_t parameter_count() const { return rl::parameter_count(spec); }
  /// The actor's parameters in Mlp<float>'s flat layout (per layer column-major weight, bias).
  Vector mlp_parameters() const;

  /// Deterministic actions (the mean of the Gaussian): `observations` [n x obs_dim] world-major,
  /// raw as the env writes them; `env_actions` [n x action_dim] (push, turn). Thread-safe; each
  /// output depends only on its own observation. `threads` > 1 splits blocks of samples.
  void act(const float* observations, int n, float* env_actions, int threads = 1) const;
  /// The actor's output a in [-1, 1]^action_dim before the action mapping.
  void mean_action(const float* observations, int n, float* raw_actions, int threads = 1) const;
};

/// The deployable part of a trained model: actor, normaliser (copied as the trainer applies it),
/// log_std and the policy_to_env_action mapping. `layout` defaults to the default lidar's
/// description.
Policy policy_from_model(const ActorCritic& model, const std::string& scenario_name,
                         const std::string& layout = "");

/// Checks shapes, activations, finiteness and ranges; throws InputError naming `source`.
void validate_policy(const Policy& policy, const std::string& source);

/// Writes atomically: the binary form (docs/policy-format.md), or JSON for a ".json" path.
void save_policy(const Policy& policy, const std::string& path);

/// The scenario as the policy's boat senses it: the lidar geometry of `scenario` (rings, fan,
/// beam spacing, sectors, range, mount height) replaced by the policy's contract where the two
/// differ, as for a policy trained with the wide lidar (docs/learner.md#memory-and-view); the
/// lidar's noise and everything else stay the scenario's. False, and `scenario` untouched,
/// without a contract or when they agree (to 1e-9).
bool adopt_policy_lidar(const Policy& policy, ScenarioSpec& scenario);

/// A lidar's geometry as scenario overrides (`--set` lines, docs/scenario-format.md; noise left
/// out), e.g. the policy's for an env built elsewhere (the Python module's VectorEnv); none for a
/// policy without a contract.
std::vector<std::string> lidar_overrides(const LidarSpec& lidar);
std::vector<std::string> lidar_overrides(const Policy& policy);

/// Reads either form (binary files start with "USVPOL1\0"; versions 1 and 2), validates, and
/// refuses bad magic, unknown versions, truncation, checksum mismatches, non-finite values and,
/// when `expected_obs_dim` > 0, another observation size; InputError names the file and the field.
Policy load_policy(const std::string& path, int expected_obs_dim = 0);

/// A policy to act in `scenario`: load_policy, its own lidar brought into `scenario`
/// (adopt_policy_lidar), then its observation size checked against the scenario's (InputError
/// naming `path` and obs_dim).
Policy load_policy_for(const std::string& path, ScenarioSpec& scenario);

}  // namespace usv::rl

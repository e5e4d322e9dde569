#pragma once
/// @file profile_file.hpp
/// PPO profiles as files (scenarios/ppo/*.toml): the update's hyperparameters and the policy's
/// standard deviation. Every key is required, so a profile file is the whole configuration.

#include "usvrl/ppo/trainer.hpp"

#include <optional>
#include <string>

namespace usv::rl {

/// How demonstrations enter a ppo-demo run of this profile (`[demos]`, optional: the command
/// line's defaults otherwise; usvrl/ppo/trainer.hpp TrainSpec).
struct DemoSchedule {
  DemoMode mode = DemoMode::kBc;
  double fraction = 0.25;  // rho
  double bc_weight = 3.0;  // lambda_0
  double bc_decay = 0.97;  // lambda_1 per update
  int label_worlds = 0;    // worlds whose visited states the expert labels (0: none)
  int label_capacity = 0;  // [transitions] the newest labels the bc term keeps
};

struct LearnerProfile {
  PpoSpec ppo;
  int worlds = 30;          // [rollout] lockstep worlds (usv train --worlds overrides)
  int rollout_steps = 100;  // [rollout] steps of every world between updates
  double initial_std = 0.5;
  bool learn_std = true;
  std::optional<DemoSchedule> demos;
};

/// The trainer's settings a profile fixes: the PPO spec, the rollout's worlds and steps, the
/// policy's std, and its [demos] schedule when it has one (the caller attaches the set).
TrainSpec train_spec_of(const LearnerProfile& profile);

/// Reads a profile file; InputError names the file, line and key of anything wrong.
LearnerProfile load_profile_file(const std::string& path);

/// "paper" or "modern" name a shipped profile (scenarios/ppo/<name>.toml); anything with a '/'
/// or ending in ".toml" is a path.
std::string resolve_profile_path(const std::string& name_or_path);

}  // namespace usv::rl

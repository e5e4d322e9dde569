#pragma once
/// @file profile_file.hpp
/// PPO profiles as files (scenarios/ppo/*.toml): the update's hyperparameters and the policy's
/// standard deviation. Every key is required, so a profile file is the whole configuration.

#include "usvrl/ppo/ppo.hpp"

#include <string>

namespace usv::rl {

struct LearnerProfile {
  PpoSpec ppo;
  double initial_std = 0.5;
  bool learn_std = true;
};

/// Reads a profile file; InputError names the file, line and key of anything wrong.
LearnerProfile load_profile_file(const std::string& path);

/// "paper" or "modern" name a shipped profile (scenarios/ppo/<name>.toml); anything with a '/'
/// or ending in ".toml" is a path.
std::string resolve_profile_path(const std::string& name_or_path);

}  // namespace usv::rl

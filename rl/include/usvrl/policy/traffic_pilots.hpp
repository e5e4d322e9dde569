#pragma once
/// @file traffic_pilots.hpp
/// Frozen policy files as the pilots of a scenario's `motion = "policy"` traffic
/// (usv/traffic_pilot.hpp, docs/traffic.md#policy-vessels): self-play against a snapshot.

#include "usvrl/policy/policy_file.hpp"

#include "usv/env.hpp"

#include <string>

namespace usv::rl {

/// Why a policy of `policy_obs_dim` inputs cannot read `env`'s observations, empty when it can:
/// the same size, or the paper's prefix of a scenario with a target channel
/// (docs/traffic.md#target-channel).
std::string observation_mismatch(int policy_obs_dim, const BatchEnv& env);

/// The first field in which a policy's observation contract differs from an env's ("sectors: 30,
/// the scenario's 20"), empty when they agree or the policy carries none (version 1).
std::string contract_mismatch(const ObservationContract& policy, const ObservationContract& env);

/// Loads the policy file of every policy entry of `env`'s scenario, checks that its observation
/// is the env's, and attaches it as the entry's pilot, acting on `threads` threads. A file that
/// cannot be read or is of another contract throws InputError naming the scenario's file, line
/// and key (traffic.vessels.policy) and the policy file.
void attach_traffic_pilots(BatchEnv& env, int threads);

}  // namespace usv::rl

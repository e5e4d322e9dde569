#pragma once
/// @file controller.hpp
/// What chooses the actions of a batch of worlds: a trained policy or a planner. Evaluation,
/// sweeps and the viewer drive every method through this one interface, so the four methods of
/// the paper's comparison (Fig. 15) are counted by the same code.

#include "usvrl/policy/policy_file.hpp"

#include "usv/env.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::rl {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Writes (push, turn) [count x 2] for the worlds worlds[0..count) of `env`, in that order.
  /// A world's action may depend on that world alone (its observation, its own past), so that
  /// results do not depend on which other worlds share the batch.
  virtual void act(const BatchEnv& env, const int* worlds, int count, float* actions) = 0;
  /// Called when world w of `env` begins an episode, before its first act (stateful planners).
  virtual void begin_episode(const BatchEnv& env, int w) {
    (void)env;
    (void)w;
  }
  /// Throws InputError if this controller cannot drive `env` (e.g. another observation size).
  virtual void check(const BatchEnv& env) const { (void)env; }
  /// Learned parameters (0 for a planner).
  virtual std::int64_t parameter_count() const { return 0; }
};

/// A policy file's deterministic action (the Gaussian's mean, Policy::act).
class PolicyController final : public Controller {
 public:
  /// `source` names the policy in errors (its file).
  PolicyController(const Policy& policy, int threads, std::string source = "policy");
  void act(const BatchEnv& env, const int* worlds, int count, float* actions) override;
  void check(const BatchEnv& env) const override;
  std::int64_t parameter_count() const override { return policy_.parameter_count(); }

 private:
  const Policy& policy_;
  int threads_;
  std::string source_;
  std::vector<float> observations_;  // (count x obs_dim) gathered, grown only when count grows
};

}  // namespace usv::rl

#pragma once
// Shared helpers of the libusvpolicy tests: a policy with spread-out actions and non-trivial
// normalisation, saved with a scenario's observation contract, and a scratch folder.

#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/ppo/trainer.hpp"

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

namespace usv::test {

namespace fs = std::filesystem;

// One folder per call (support/scratch_dir.hpp), so parallel CTest processes, and two suites
// run at once, never share a file.
inline fs::path deploy_scratch(const std::string& name) {
  return scratch_folder("deploy_test_" + name);
}

/// The policy of a random actor with weights of a trained one's spread (the initialiser's small
/// output scale would keep actions near 0) and observation statistics, for `scenario`.
inline rl::Policy spread_policy(const ScenarioSpec& scenario, std::uint64_t seed) {
  const EnvSpec env = describe(scenario);
  rl::PpoSpec spec = rl::modern_profile();
  spec.normalize_observations = true;
  rl::ActorCritic model(env.obs_dim, 2, spec, 0.4, seed);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < model.actor.parameters().size(); ++i) {
    model.actor.parameters()[i] = 0.15f * normal(rng);
  }
  model.log_std << -0.7f, -1.2f;
  Eigen::MatrixXf batch(env.obs_dim, 64);
  for (Eigen::Index i = 0; i < batch.size(); ++i) batch.data()[i] = 0.5f + 0.3f * normal(rng);
  model.obs_norm.update(batch);
  rl::Policy p = rl::policy_from_model(model, scenario.name, env.observation_layout);
  p.contract = rl::observation_contract(scenario);
  return p;
}

inline std::vector<float> random_observations(int n, int obs_dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 1.5f);
  std::vector<float> obs(static_cast<std::size_t>(n) * obs_dim);
  for (float& v : obs) v = u(rng);
  return obs;
}

}  // namespace usv::test

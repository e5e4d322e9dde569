#pragma once
// Policies and observations the policy tests share (policy_file_test, policy_act_test).
#include "support/scratch_dir.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"
#include "usv/fnv.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace usv::rl::test_policy {

namespace fs = std::filesystem;

// One folder per call (support/scratch_dir.hpp), so parallel CTest processes, and two suites
// run at once, never share a file.
inline fs::path scratch(const std::string& name) {
  return usv::test::scratch_folder("policy_test_" + name);
}

inline std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_bytes(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

inline std::uint64_t fnv1a(const std::string& bytes, std::size_t length) {
  return usv::fnv1a(bytes.data(), length);
}

// A model whose actor gives actions spread over [-1, 1] (the initialiser's small output scale
// would keep them near 0) and, when `normalise`, non-trivial observation statistics.
inline ActorCritic trained_like_model(int obs_dim, bool normalise, std::uint64_t seed) {
  PpoSpec spec = modern_profile();
  spec.normalize_observations = normalise;
  ActorCritic model(obs_dim, 2, spec, 0.4, seed);
  std::mt19937 rng(static_cast<unsigned>(seed));
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::Index i = 0; i < model.actor.parameters().size(); ++i) {
    model.actor.parameters()[i] = 0.15f * normal(rng);
  }
  model.log_std << -0.7f, -1.2f;
  if (normalise) {
    Eigen::MatrixXf batch(obs_dim, 64);
    for (Eigen::Index i = 0; i < batch.size(); ++i) batch.data()[i] = 2.0f + 3.0f * normal(rng);
    model.obs_norm.update(batch);
  }
  return model;
}

inline std::vector<float> random_observations(int n, int obs_dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-1.5f, 8.0f);
  std::vector<float> obs(static_cast<std::size_t>(n) * obs_dim);
  for (float& v : obs) v = u(rng);
  return obs;
}

inline std::vector<float> act(const Policy& p, const std::vector<float>& obs, int threads = 1) {
  const int n = static_cast<int>(obs.size()) / p.obs_dim();
  std::vector<float> actions(static_cast<std::size_t>(n) * 2);
  p.act(obs.data(), n, actions.data(), threads);
  return actions;
}

inline bool bitwise_equal(const float* a, const float* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(float)) == 0;
}

}  // namespace usv::rl::test_policy

// The env side of both trainers (usvrl/train/collector.hpp).
#include "usvrl/train/collector.hpp"

#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <string>

namespace usv::rl {
namespace {

EnvConfig env_config(int worlds, int threads, std::uint64_t seed, std::uint32_t first_world) {
  EnvConfig config;
  config.first_world = first_world;
  config.num_worlds = worlds;
  config.num_threads = threads;
  config.seed = seed;
  return config;
}

}  // namespace

std::uint64_t phase_world_seed(std::uint64_t seed, int phase, int update) {
  return seed + (static_cast<std::uint64_t>(phase) << 40) +
         (static_cast<std::uint64_t>(update) << 20);
}

Collector::Collector(const ScenarioSpec& scenario, int worlds, int threads, std::uint64_t env_seed,
                     std::uint32_t first_world)
    : worlds_(worlds),
      threads_(threads),
      first_world_(first_world),
      env_(scenario, env_config(worlds, threads, env_seed, first_world)),
      env_actions_(static_cast<std::size_t>(kActionDim) * worlds) {
  attach_traffic_pilots(env_, threads_);
}

void Collector::restart(const ScenarioSpec& scenario, std::uint64_t env_seed) {
  BatchEnv env(scenario, env_config(worlds_, threads_, env_seed, first_world_));
  attach_traffic_pilots(env, threads_);
  if (env.obs_dim() != env_.obs_dim()) {
    throw InputError(scenario.name + ": observation size " + std::to_string(env.obs_dim()) +
                     " differs from the policy's " + std::to_string(env_.obs_dim()));
  }
  env_ = std::move(env);
}

void Collector::normals(std::uint64_t seed, std::uint32_t a, std::uint32_t b,
                        Eigen::MatrixXf& out) const {
  out.resize(kActionDim, worlds_);
  for (int w = 0; w < worlds_; ++w) {
    Rng rng(seed, first_world_ + static_cast<std::uint32_t>(w), a, b, RngStream::kPolicy);
    for (int k = 0; k < kActionDim; ++k) out(k, w) = static_cast<float>(rng.normal());
  }
}

void Collector::uniforms(std::uint64_t seed, std::uint32_t a, std::uint32_t b,
                         Eigen::MatrixXf& out) const {
  out.resize(kActionDim, worlds_);
  for (int w = 0; w < worlds_; ++w) {
    Rng rng(seed, first_world_ + static_cast<std::uint32_t>(w), a, b, RngStream::kPolicy);
    for (int k = 0; k < kActionDim; ++k) out(k, w) = static_cast<float>(rng.uniform(-1.0, 1.0));
  }
}

void Collector::step(const float* policy_actions, EpisodeMetrics& metrics) {
  step(policy_actions, &metrics, worlds_);
}

void Collector::step(const float* policy_actions, EpisodeMetrics* metrics, int block_worlds) {
  for (int w = 0; w < worlds_; ++w) {
    policy_to_env_action(policy_actions + static_cast<std::size_t>(kActionDim) * w,
                         &env_actions_[static_cast<std::size_t>(kActionDim) * w]);
  }
  env_.step(env_actions_.data());
  for (int w = 0; w < worlds_; ++w) {
    if (env_.terminated()[w] || env_.truncated()[w]) {
      metrics[w / block_worlds].add_episode(env_.episode_records()[w]);
    }
  }
}

}  // namespace usv::rl

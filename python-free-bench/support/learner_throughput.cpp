#include "support/learner_throughput.hpp"

#include "support/bf16_gemm.hpp"
#include "support/timed_repeats.hpp"
#include "usvrl/nn/gaussian.hpp"
#include "usvrl/ppo/ppo.hpp"

#include "usv/env.hpp"
#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <vector>

namespace usv::bench {

double gemm_ceiling_gflops(int threads) {
  Eigen::setNbThreads(threads);
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(512, 512),
                        b = Eigen::MatrixXf::Random(512, 3000);
  Eigen::MatrixXf c(512, 3000);
  c.noalias() = a * b;  // warm-up
  const int reps = 40;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) c.noalias() = a * b;
  const double gflops = 2.0 * 512 * 512 * 3000 * reps / seconds_since(t0) / 1e9;
  Eigen::setNbThreads(1);  // the learner's setting
  return gflops;
}

double bf16_ceiling_gflops(int threads) {
  if (!bf16_gemm_supported()) return 0;
  constexpr int m = 512, k = 512, n = 3000, kPanel = 12;  // kPanel: the kernel's B panel width
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(m, k), b = Eigen::MatrixXf::Random(k, n);
  std::vector<std::uint32_t> packed_a(bf16_packed_a_words(m, k)),
      packed_b(bf16_packed_b_words(k, n));
  bf16_pack_a(a.data(), m, false, m, k, packed_a.data());
  bf16_pack_b(b.data(), k, false, k, n, packed_b.data());
  Eigen::MatrixXf c(m, n);
  const int panels = (n + kPanel - 1) / kPanel;
  const std::size_t panel_words = bf16_packed_b_words(k, kPanel);
  const auto multiply = [&] {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (int t = 0; t < threads; ++t) {
      const int p0 = panels * t / threads, p1 = panels * (t + 1) / threads;
      const int j0 = p0 * kPanel, j1 = std::min(n, p1 * kPanel);
      if (j1 <= j0) continue;
      bf16_gemm_packed(packed_a.data(), packed_b.data() + p0 * panel_words, m, j1 - j0, k,
                       c.data() + static_cast<std::size_t>(j0) * m, m, false);
    }
  };
  multiply();  // warm-up
  const int reps = 40;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) multiply();
  return 2.0 * m * k * n * reps / seconds_since(t0) / 1e9;
}

namespace {

// `samples` transitions of the phase-2 scenario under the untrained policy.
rl::Rollout phase2_rollout(rl::ActorCritic& model, int samples) {
  const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path("phase2"));
  EnvConfig config;
  config.num_worlds = 15;
  config.seed = 2025;
  BatchEnv env(scenario, config);
  rl::Rollout r;
  r.worlds = config.num_worlds;
  r.steps = samples / r.worlds;
  r.obs_dim = env.obs_dim();
  const int n = r.steps * r.worlds;
  r.observations.resize(r.obs_dim, n);
  r.actions.resize(kActionDim, n);
  r.rewards.resize(n);
  r.terminated.resize(n);
  r.truncated.resize(n);
  r.truncation_values = rl::RowVector::Zero(n);
  r.last_values = rl::RowVector::Zero(r.worlds);
  Rng rng(2025, 0, 0, 0, RngStream::kPolicy);
  std::vector<float> actions(static_cast<std::size_t>(kActionDim) * r.worlds);
  for (int t = 0; t < r.steps; ++t) {
    const rl::Matrix obs = Eigen::Map<const rl::Matrix>(env.observations(), r.obs_dim, r.worlds);
    r.observations.middleCols(t * r.worlds, r.worlds) = obs;
    const rl::Matrix mean = model.actor.forward(obs);
    for (int w = 0; w < r.worlds; ++w) {
      for (int k = 0; k < kActionDim; ++k) {
        const float a = mean(k, w) + std::exp(model.log_std[k]) * static_cast<float>(rng.normal());
        r.actions(k, t * r.worlds + w) = a;
      }
      policy_to_env_action(&r.actions(0, t * r.worlds + w), &actions[kActionDim * w]);
    }
    env.step(actions.data());
    for (int w = 0; w < r.worlds; ++w) {
      r.rewards[t * r.worlds + w] = env.rewards()[w];
      r.terminated[t * r.worlds + w] = env.terminated()[w];
      r.truncated[t * r.worlds + w] = env.truncated()[w];
    }
  }
  r.values = model.critic.forward(r.observations).row(0);
  return r;
}

}  // namespace

LearnerThroughput measure_learner(const std::string& profile, int threads, int samples,
                                  int repeats) {
  if (profile != "paper" && profile != "modern") {
    throw InputError("learner profile '" + profile + "': expected paper or modern");
  }
  Eigen::setNbThreads(threads);
  const rl::PpoSpec spec = profile == "paper" ? rl::paper_profile() : rl::modern_profile();
  const EnvSpec env = describe(load_scenario_file(resolve_scenario_path("phase2")));
  rl::ActorCritic model(env.obs_dim, kActionDim, spec, 0.1, 1);
  const rl::Rollout rollout = phase2_rollout(model, samples);
  rl::RowVector returns, advantages;
  rl::compute_returns(spec, rollout, returns, advantages);
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    rl::ActorCritic fresh = model;
    const auto t0 = std::chrono::steady_clock::now();
    rl::ppo_update(spec, fresh, rollout, returns, advantages, 7, nullptr, threads);
    times.push_back(seconds_since(t0));
  }
  std::sort(times.begin(), times.end());
  LearnerThroughput r;
  r.profile = profile;
  r.threads = threads;
  r.samples = rollout.steps * rollout.worlds;
  r.epochs = spec.epochs;
  r.update_s = times[times.size() / 2];
  r.gflops = rl::ppo_update_flops(model, r.samples, spec.epochs) / r.update_s / 1e9;
  r.gemm_ceiling_gflops = gemm_ceiling_gflops(threads);
  r.bf16_ceiling_gflops = bf16_ceiling_gflops(threads);
  r.samples_per_s = static_cast<double>(r.samples) * spec.epochs / r.update_s;
  return r;
}

}  // namespace usv::bench

// Batched off-policy training with SAC (rl/include/usvrl/sac_trainer.hpp, docs/learner.md#sac).
#include "usvrl/sac/sac_trainer.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <chrono>

namespace usv::rl {
namespace {

// Worlds of phase p draw their episodes from seed + 2^40 p, as the PPO trainer's phases do.
std::uint64_t world_seed(std::uint64_t seed, int phase) {
  return seed + (static_cast<std::uint64_t>(phase) << 40);
}

EnvConfig env_config(const SacTrainSpec& spec, int phase) {
  EnvConfig config;
  config.num_worlds = spec.worlds;
  config.num_threads = spec.threads;
  config.seed = world_seed(spec.seed, phase);
  return config;
}

}  // namespace

SacTrainer::SacTrainer(const ScenarioSpec& scenario, const SacTrainSpec& spec)
    : spec_(spec),
      env_(scenario, env_config(spec, 0)),
      model_(env_.obs_dim(), 2, spec.sac, spec.seed),
      behaviour_(model_.actor.spec()),
      buffer_(env_.obs_dim(), 2, spec.sac.buffer_size),
      work_(env_.obs_dim(), 2, spec.sac.batch_size),
      obs_(env_.obs_dim(), spec.worlds),
      noise_(2, spec.worlds),
      env_actions_(2 * static_cast<std::size_t>(spec.worlds)) {
  Eigen::setNbThreads(1);
  actions_.resize(2, spec.worlds);
}

void SacTrainer::begin_phase(int phase, const ScenarioSpec& scenario, long long total_steps) {
  if (phase != phase_) {
    BatchEnv env(scenario, env_config(spec_, phase));
    if (env.obs_dim() != env_.obs_dim()) {
      throw InputError(scenario.name + ": observation size " + std::to_string(env.obs_dim()) +
                       " differs from the policy's " + std::to_string(env_.obs_dim()));
    }
    env_ = std::move(env);
    phase_ = phase;
  }
  spec_.total_steps = total_steps;
}

void SacTrainer::collect_step(UpdateMetrics& metrics) {
  const int W = spec_.worlds, D = env_.obs_dim();
  obs_ = Eigen::Map<const Matrix>(env_.observations(), D, W);
  const bool warming_up = steps_ < spec_.sac.learning_starts;
  if (!warming_up) {
    behaviour_.parameters() = model_.actor.parameters();
    const Matrix& head = behaviour_.forward(obs_);
    for (int w = 0; w < W; ++w) {
      // exploration keyed by (seed, world, vector step): the same for any thread count
      Rng rng(spec_.seed, static_cast<std::uint32_t>(w), 0,
              static_cast<std::uint32_t>(vector_steps_), RngStream::kPolicy);
      for (int k = 0; k < 2; ++k) noise_(k, w) = static_cast<float>(rng.normal());
    }
    squashed_gaussian_sample(spec_.sac, head, noise_, squashed_);
    actions_ = squashed_.action;
  } else {
    for (int w = 0; w < W; ++w) {
      // uniform over the action box before learning starts (CleanRL's learning_starts)
      Rng rng(spec_.seed, static_cast<std::uint32_t>(w), 0,
              static_cast<std::uint32_t>(vector_steps_), RngStream::kPolicy);
      for (int k = 0; k < 2; ++k) actions_(k, w) = static_cast<float>(rng.uniform(-1.0, 1.0));
    }
  }
  for (int w = 0; w < W; ++w) policy_to_env_action(&actions_(0, w), &env_actions_[2 * w]);
  env_.step(env_actions_.data());
  for (int w = 0; w < W; ++w) {
    const bool ended = env_.terminated()[w] || env_.truncated()[w];
    // the observation after the action: the episode's last one where it ended (the env has
    // already reset that world); a truncation is not terminal, so its target bootstraps
    const float* next =
        (ended ? env_.final_observations() : env_.observations()) + static_cast<std::size_t>(w) * D;
    buffer_.add(obs_.col(w).data(), actions_.col(w).data(), env_.rewards()[w], next,
                env_.terminated()[w] != 0);
    if (!ended) continue;
    metrics.add_episode(env_.episode_records()[w]);
  }
}

void SacTrainer::run(const std::function<void(const UpdateMetrics&)>& on_report) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return wall_offset_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  UpdateMetrics metrics;
  long long report_start = steps_;
  int updates = 0;
  while (steps_ < spec_.total_steps) {
    collect_step(metrics);
    steps_ += spec_.worlds;
    ++vector_steps_;
    if (steps_ >= spec_.sac.learning_starts && buffer_.size >= spec_.sac.batch_size) {
      for (int u = 0; u < spec_.sac.updates_per_step; ++u) {
        last_ = sac_update(spec_.sac, model_, buffer_, spec_.seed, gradient_steps_++, work_,
                           spec_.learner_threads);
        metrics.ppo.policy_loss += last_.actor_loss;
        metrics.ppo.value_loss += last_.critic_loss;
        metrics.ppo.entropy += last_.entropy;
        ++updates;
      }
    }
    if (steps_ - report_start < spec_.report_every && steps_ < spec_.total_steps) continue;
    // a row: per-episode means over the episodes that ended, per-update means of the losses
    metrics.phase = phase_;
    metrics.env_steps = steps_;
    metrics.wall_seconds = elapsed();
    metrics.steps_per_second = steps_ / metrics.wall_seconds;
    metrics.average_episodes();
    if (updates > 0) {
      metrics.ppo.policy_loss /= updates;
      metrics.ppo.value_loss /= updates;
      metrics.ppo.entropy /= updates;
    }
    ++reports_;
    on_report(metrics);
    metrics = UpdateMetrics{};
    report_start = steps_;
    updates = 0;
  }
  wall_offset_ = elapsed();
}

}  // namespace usv::rl

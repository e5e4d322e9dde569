// Batched off-policy training with SAC (rl/include/usvrl/sac/sac_trainer.hpp, docs/learner.md#sac).
#include "usvrl/sac/sac_trainer.hpp"

#include "usv/error.hpp"

#include <chrono>

namespace usv::rl {
SacTrainer::SacTrainer(const ScenarioSpec& scenario, const SacTrainSpec& spec)
    : spec_(spec),
      collector_(scenario, spec.worlds, spec.threads, phase_world_seed(spec.seed, 0)),
      model_(collector_.obs_dim(), kActionDim, spec.sac, spec.seed),
      behaviour_(model_.actor.spec()),
      buffer_(collector_.obs_dim(), kActionDim, spec.sac.buffer_size),
      work_(collector_.obs_dim(), kActionDim, spec.sac.batch_size),
      obs_(collector_.obs_dim(), spec.worlds),
      noise_(kActionDim, spec.worlds) {
  Eigen::setNbThreads(1);
  actions_.resize(kActionDim, spec.worlds);
}

void SacTrainer::begin_phase(int phase, const ScenarioSpec& scenario, long long total_steps) {
  if (phase != phase_) {
    // phase p's worlds draw their episodes from seed + 2^40 p, as the PPO trainer's phases do
    collector_.restart(scenario, phase_world_seed(spec_.seed, phase));
    phase_ = phase;
  }
  spec_.total_steps = total_steps;
}

void SacTrainer::collect_step(SacMetrics& metrics) {
  const BatchEnv& env = collector_.env();
  const int W = spec_.worlds, D = env.obs_dim();
  obs_ = Eigen::Map<const Matrix>(env.observations(), D, W);
  const bool warming_up = steps_ < spec_.sac.learning_starts;
  const auto step = static_cast<std::uint32_t>(vector_steps_);
  if (!warming_up) {
    behaviour_.parameters() = model_.actor.parameters();
    const Matrix& head = behaviour_.forward(obs_);
    // exploration keyed by (seed, world, vector step): the same for any thread count
    collector_.normals(spec_.seed, 0, step, noise_);
    squashed_gaussian_sample(spec_.sac, head, noise_, squashed_);
    actions_ = squashed_.action;
  } else {
    // uniform over the action box before learning starts (CleanRL's learning_starts)
    collector_.uniforms(spec_.seed, 0, step, actions_);
  }
  collector_.step(actions_.data(), metrics);
  for (int w = 0; w < W; ++w) {
    const bool ended = env.terminated()[w] || env.truncated()[w];
    // the observation after the action: the episode's last one where it ended (the env has
    // already reset that world); a truncation is not terminal, so its target bootstraps
    const float* next =
        (ended ? env.final_observations() : env.observations()) + static_cast<std::size_t>(w) * D;
    buffer_.add(obs_.col(w).data(), actions_.col(w).data(), env.rewards()[w], next,
                env.terminated()[w] != 0);
  }
}

void SacTrainer::run(const std::function<void(const SacMetrics&)>& on_report) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return wall_offset_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  SacMetrics metrics;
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
        metrics.sac.actor_loss += last_.actor_loss;
        metrics.sac.critic_loss += last_.critic_loss;
        metrics.sac.entropy += last_.entropy;
        ++updates;
      }
    }
    if (steps_ - report_start < spec_.report_every && steps_ < spec_.total_steps) continue;
    // a row: per-episode means over the episodes that ended, per-update means of the losses
    metrics.phase = phase_;
    metrics.gradient_steps = updates;
    metrics.env_steps = steps_;
    metrics.wall_seconds = elapsed();
    metrics.steps_per_second = steps_ / metrics.wall_seconds;
    metrics.average_episodes();
    if (updates > 0) {
      metrics.sac.actor_loss /= updates;
      metrics.sac.critic_loss /= updates;
      metrics.sac.entropy /= updates;
    }
    ++reports_;
    on_report(metrics);
    metrics = SacMetrics{};
    report_start = steps_;
    updates = 0;
  }
  wall_offset_ = elapsed();
}

std::string metrics_row(const SacMetrics& m) {
  LearnerColumns learner;
  learner.policy_loss = m.sac.actor_loss;
  learner.value_loss = m.sac.critic_loss;
  learner.entropy = m.sac.entropy;
  return metrics_row(m, learner);
}

}  // namespace usv::rl

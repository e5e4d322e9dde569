// Batched on-policy training (docs/learner.md), its worlds sharded over ranks
// (docs/distributed.md).
#include "usvrl/ppo/trainer.hpp"

#include "ppo_trace.hpp"
#include "usvrl/dist/tree_sum.hpp"
#include "usvrl/planners/expert.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace usv::rl {
namespace {

int rank_count(const TrainSpec& spec) { return spec.comm != nullptr ? spec.comm->size() : 1; }
int rank_of(const TrainSpec& spec) { return spec.comm != nullptr ? spec.comm->rank() : 0; }

// The worlds of this rank; refuses layouts whose sums would depend on the rank count.
int local_worlds(const TrainSpec& spec) {
  const int shards = spec.ppo.shards, ranks = rank_count(spec);
  const std::string layout = dist::shard_layout_error(shards, ranks);
  if (!layout.empty()) throw InputError("train: " + layout);
  if (spec.worlds % shards != 0) {
    throw InputError("train: " + std::to_string(spec.worlds) + " worlds do not split into " +
                     std::to_string(shards) +
                     " equal shards (--worlds must be a multiple of the "
                     "PPO profile's shards)");
  }
  return spec.worlds / ranks;
}

// A profile's minibatch size becomes a count of minibatches of the batch this run collects.
TrainSpec with_minibatch_count(TrainSpec spec) {
  if (spec.ppo.minibatch_size > 0) {
    const long long samples = static_cast<long long>(spec.worlds) * spec.rollout_steps;
    spec.ppo.minibatches = static_cast<int>(std::max(1LL, samples / spec.ppo.minibatch_size));
  }
  return spec;
}

}  // namespace

Trainer::Trainer(const ScenarioSpec& scenario, const TrainSpec& spec)
    : spec_(with_minibatch_count(spec)),
      shard_worlds_(spec.worlds / std::max(1, spec.ppo.shards)),
      first_shard_(rank_of(spec) * (spec.ppo.shards / rank_count(spec))),
      collector_(scenario, local_worlds(spec), spec.threads, spec.seed,
                 static_cast<std::uint32_t>(rank_of(spec) * local_worlds(spec))),
      model_(collector_.obs_dim(), kActionDim, spec.ppo, spec.initial_std, spec.seed),
      obs_dim_(collector_.obs_dim()) {
  model_.learn_log_std = spec.learn_std;
  // Every product of the learner is single-threaded on a shape fixed by the sample counts:
  // Eigen's blocking changes with its thread count, and so would the bits. Threads work on
  // whole tasks instead (the env's worlds, the update's networks and shards).
  Eigen::setNbThreads(1);
  shards_.resize(static_cast<std::size_t>(spec.ppo.shards / ranks()));
  for (Shard& shard : shards_) {
    Rollout& r = shard.rollout;
    const int n = shard_worlds_ * spec.rollout_steps;
    r.steps = spec.rollout_steps;
    r.worlds = shard_worlds_;
    r.obs_dim = obs_dim_;
    r.observations.resize(obs_dim_, n);
    r.actions.resize(kActionDim, n);
    r.rewards.resize(n);
    r.terminated.resize(n);
    r.truncated.resize(n);
    r.truncation_values = RowVector::Zero(n);
    r.last_values.resize(shard_worlds_);
  }
  attach_demos(spec.demos);
  start_labeller(scenario);
}

Trainer::~Trainer() = default;
Trainer::Trainer(Trainer&&) = default;
Trainer& Trainer::operator=(Trainer&&) = default;

void Trainer::restart_worlds(const ScenarioSpec& scenario) {
  collector_.restart(scenario, phase_world_seed(spec_.seed, phase_, updates_));
  start_labeller(scenario);
}

void Trainer::begin_phase(int phase, const ScenarioSpec& scenario, const DemoSet* demos,
                          long long total_steps) {
  const bool continuing = resumed_ && phase == phase_;
  const int kept_updates = phase_updates_;
  const std::size_t kept_cursor = next_demo_;
  phase_ = phase;
  restart_worlds(scenario);
  attach_demos(demos);
  if (continuing) {
    phase_updates_ = kept_updates;
    next_demo_ = kept_cursor;
  }
  resumed_ = false;
  spec_.total_steps = total_steps;
}

void Trainer::anneal_learning_rates() {
  // CleanRL: the first update runs at the full rate, the one after the budget would reach 0
  const double horizon =
      static_cast<double>(spec_.schedule_steps > 0 ? spec_.schedule_steps : spec_.total_steps);
  const double done =
      static_cast<double>(steps_) - static_cast<double>(spec_.worlds) * spec_.rollout_steps;
  const double fraction = std::clamp(1.0 - done / horizon, 0.0, 1.0);
  model_.actor_optimiser.spec().learning_rate = fraction * spec_.ppo.actor_learning_rate;
  model_.log_std_optimiser.spec().learning_rate = fraction * spec_.ppo.actor_learning_rate;
  model_.critic_optimiser.spec().learning_rate = fraction * spec_.ppo.critic_learning_rate;
}

void Trainer::run(const std::function<void(const UpdateMetrics&)>& on_update) {
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return wall_offset_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const ShardPlacement placement{spec_.ppo.shards, first_shard_, ranks() > 1 ? spec_.comm : nullptr,
                                 spec_.threads};
  while (steps_ < spec_.total_steps) {
    UpdateMetrics metrics;
    collect(metrics);
    metrics.phase = phase_;
    steps_ += static_cast<long long>(spec_.worlds) * spec_.rollout_steps;
    const auto update_start = std::chrono::steady_clock::now();
    for (Shard& s : shards_) compute_returns(spec_.ppo, s.rollout, s.returns, s.advantages);
    const std::uint64_t update_seed =
        spec_.seed * 1000003ull + static_cast<std::uint64_t>(updates_);
    if (spec_.ppo.anneal_learning_rate) anneal_learning_rates();
    const bool mixed = demos_ != nullptr && spec_.demo_mode == DemoMode::kPaper;
    if (mixed) mix_demos();
    std::vector<ShardBatch> batches;
    for (const Shard& s : shards_) {
      batches.push_back(ShardBatch{mixed ? &s.batch : &s.rollout, &s.returns, &s.advantages});
    }
    // the trace compares the actor before and after the update on this rank's batches
    std::vector<const Rollout*> traced;
    trace::Snapshot before;
    const Vector log_std_before = model_.log_std;
    if (spec_.trace) {
      for (const ShardBatch& b : batches) traced.push_back(b.rollout);
      before = trace::snapshot(model_, traced);
    }
    const bool cloning =
        spec_.demo_mode == DemoMode::kBc && (demos_ != nullptr || labels_written_ > 0);
    if (cloning) {
      const DemoTerm term = bc_term();
      metrics.demo_weight = term.weight;
      metrics.ppo = ppo_update(spec_.ppo, model_, batches, placement, update_seed, &term);
    } else {
      metrics.ppo = ppo_update(spec_.ppo, model_, batches, placement, update_seed);
    }
    metrics.times.update_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - update_start).count();
    if (spec_.trace) {
      std::vector<const RowVector*> returns, advantages;
      for (const ShardBatch& b : batches) {
        returns.push_back(b.returns);
        advantages.push_back(b.advantages);
      }
      trace::write(spec_.ppo, before, trace::snapshot(model_, traced), log_std_before, traced,
                   returns, advantages, metrics.ppo.trace);
    }
    ++updates_;
    ++phase_updates_;
    metrics.env_steps = steps_;
    metrics.wall_seconds = elapsed();
    metrics.steps_per_second = steps_ / metrics.wall_seconds;
    on_update(metrics);
  }
  wall_offset_ = elapsed();
}

std::string metrics_row(const UpdateMetrics& m) {
  LearnerColumns learner;
  learner.policy_loss = m.ppo.policy_loss;
  learner.value_loss = m.ppo.value_loss;
  learner.approx_kl = m.ppo.approx_kl;
  learner.clip_fraction = m.ppo.clip_fraction;
  learner.entropy = m.ppo.entropy;
  learner.demo_loss = m.ppo.demo_loss;
  learner.demo_weight = m.demo_weight;
  return metrics_row(m, learner);
}

}  // namespace usv::rl

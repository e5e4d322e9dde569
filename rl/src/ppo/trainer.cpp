// Batched on-policy training (docs/learner.md).
#include "usvrl/ppo/trainer.hpp"

#include "usvrl/nn/gaussian.hpp"

#include "usv/error.hpp"
#include "usv/rng.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace usv::rl {

Trainer::Trainer(const ScenarioSpec& scenario, const TrainSpec& spec)
    : spec_(spec),
      collector_(scenario, spec.worlds, spec.threads, spec.seed),
      model_(collector_.obs_dim(), kActionDim, spec.ppo, spec.initial_std, spec.seed) {
  model_.learn_log_std = spec.learn_std;
  Eigen::setNbThreads(spec.threads);
  const int n = spec.worlds * spec.rollout_steps;
  rollout_.steps = spec.rollout_steps;
  rollout_.worlds = spec.worlds;
  rollout_.obs_dim = collector_.obs_dim();
  rollout_.observations.resize(rollout_.obs_dim, n);
  rollout_.actions.resize(kActionDim, n);
  rollout_.rewards.resize(n);
  rollout_.terminated.resize(n);
  rollout_.truncated.resize(n);
  rollout_.truncation_values = RowVector::Zero(n);
  rollout_.last_values.resize(spec.worlds);
  attach_demos(spec.demos);
}

void Trainer::restart_worlds(const ScenarioSpec& scenario) {
  collector_.restart(scenario, phase_world_seed(spec_.seed, phase_, updates_));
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

void Trainer::attach_demos(const DemoSet* demos) {
  demos_ =
      demos != nullptr && spec_.demo_fraction > 0 && !demos->episodes.empty() ? demos : nullptr;
  phase_updates_ = 0;
  next_demo_ = 0;
  if (demos_ == nullptr) return;
  if (demos_->obs_dim != rollout_.obs_dim) {
    throw InputError("demonstrations of " + demos_->scenario + ": observation size " +
                     std::to_string(demos_->obs_dim) + " differs from the policy's " +
                     std::to_string(rollout_.obs_dim));
  }
  const auto n = static_cast<Eigen::Index>(demos_->transitions());
  demo_observations_raw_.resize(rollout_.obs_dim, n);
  demo_actions_.resize(kActionDim, n);
  Eigen::Index at = 0;
  for (const DemoEpisode& e : demos_->episodes) {
    demo_observations_raw_.middleCols(at, e.steps()) =
        Eigen::Map<const Matrix>(e.observations.data(), rollout_.obs_dim, e.steps());
    demo_actions_.middleCols(at, e.steps()) =
        Eigen::Map<const Matrix>(e.actions.data(), kActionDim, e.steps());
    at += e.steps();
  }
}

DemoTerm Trainer::bc_term() {
  demo_observations_ = demo_observations_raw_;
  model_.obs_norm.apply(demo_observations_);
  DemoTerm term;
  term.observations = &demo_observations_;
  term.actions = &demo_actions_;
  term.weight = spec_.bc_weight * std::pow(spec_.bc_decay, phase_updates_);
  const double on_policy =
      static_cast<double>(rollout_.steps) * rollout_.worlds / spec_.ppo.minibatches;
  term.per_minibatch =
      static_cast<int>(std::llround(spec_.demo_fraction / (1.0 - spec_.demo_fraction) * on_policy));
  return term;
}

void Trainer::collect(UpdateMetrics& metrics) {
  const BatchEnv& env = collector_.env();
  const int W = spec_.worlds, D = env.obs_dim();
  Matrix obs(D, W), final_obs(D, W), noise;
  ObservationTrace& seen = metrics.observations;
  for (int t = 0; t < spec_.rollout_steps; ++t) {
    obs = Eigen::Map<const Matrix>(env.observations(), D, W);
    for (int w = 0; w < W; ++w) {
      seen.goal_distance_mean += obs(kObsGoalDistance, w);
      seen.goal_distance_max = std::max<double>(seen.goal_distance_max, obs(kObsGoalDistance, w));
      seen.surge_mean += obs(kObsSurge, w);
      seen.nearest_range_mean += obs.col(w).tail(D - kObsLidar).minCoeff();
    }
    model_.obs_norm.update(obs);
    model_.obs_norm.apply(obs);
    rollout_.observations.middleCols(t * W, W) = obs;
    const Matrix mean = model_.actor.forward(obs);
    // exploration noise keyed by (seed, world, update, step): reproducible for any threads
    collector_.normals(spec_.seed, static_cast<std::uint32_t>(updates_),
                       static_cast<std::uint32_t>(t), noise);
    for (int w = 0; w < W; ++w) {
      for (int k = 0; k < kActionDim; ++k) {
        rollout_.actions(k, t * W + w) = mean(k, w) + std::exp(model_.log_std[k]) * noise(k, w);
      }
    }
    collector_.step(&rollout_.actions(0, t * W), metrics);
    bool any_truncated = false;
    for (int w = 0; w < W; ++w) {
      const int i = t * W + w;
      rollout_.rewards[i] = env.rewards()[w];
      rollout_.terminated[i] = env.terminated()[w];
      rollout_.truncated[i] = env.truncated()[w];
      any_truncated |= env.truncated()[w] != 0;
    }
    if (any_truncated && spec_.ppo.bootstrap_truncation) {
      final_obs = Eigen::Map<const Matrix>(env.final_observations(), D, W);
      model_.obs_norm.apply(final_obs);
      const Matrix v = model_.critic.forward(final_obs);
      for (int w = 0; w < W; ++w) rollout_.truncation_values[t * W + w] = v(0, w);
    }
  }
  obs = Eigen::Map<const Matrix>(env.observations(), D, W);
  model_.obs_norm.apply(obs);
  rollout_.last_values = model_.critic.forward(obs).row(0);
  rollout_.values = model_.critic.forward(rollout_.observations).row(0);
  const double samples = static_cast<double>(W) * spec_.rollout_steps;
  seen.goal_distance_mean /= samples;
  seen.surge_mean /= samples;
  seen.nearest_range_mean /= samples;
  metrics.average_episodes();
}

void Trainer::mix_demos(Rollout& batch, RowVector& returns, RowVector& advantages) {
  const DemoSet& set = *demos_;
  const long long on_policy = static_cast<long long>(rollout_.steps) * rollout_.worlds;
  const long long wanted =
      std::llround(spec_.demo_fraction / (1.0 - spec_.demo_fraction) * on_policy);
  // whole episodes, so that their Monte-Carlo returns end where the operator's episode ended
  Rollout demo;
  demo.worlds = 1;
  demo.obs_dim = set.obs_dim;
  std::vector<float> obs, act, rew;
  std::vector<std::uint8_t> done;
  while (static_cast<long long>(rew.size()) < wanted) {
    const DemoEpisode& e = set.episodes[next_demo_++ % set.episodes.size()];
    obs.insert(obs.end(), e.observations.begin(), e.observations.end());
    act.insert(act.end(), e.actions.begin(), e.actions.end());
    rew.insert(rew.end(), e.rewards.begin(), e.rewards.end());
    for (int t = 0; t < e.steps(); ++t) done.push_back(t + 1 == e.steps());
  }
  const int n = static_cast<int>(rew.size());
  demo.steps = n;
  demo.observations = Eigen::Map<const Matrix>(obs.data(), set.obs_dim, n);
  model_.obs_norm.apply(demo.observations);
  demo.actions = Eigen::Map<const Matrix>(act.data(), kActionDim, n);
  demo.rewards = Eigen::Map<const RowVector>(rew.data(), n);
  demo.terminated = done;
  demo.truncated.assign(n, 0);
  demo.truncation_values = RowVector::Zero(n);
  demo.last_values = RowVector::Zero(1);
  demo.values = model_.critic.forward(demo.observations).row(0);
  RowVector demo_returns, demo_advantages;
  PpoSpec monte_carlo = spec_.ppo;
  monte_carlo.bootstrap_cut = false;  // each demo episode is complete
  compute_returns(monte_carlo, demo, demo_returns, demo_advantages);
  // one batch: on-policy samples, then the demo samples
  const auto join = [](auto& a, const auto& b) {
    auto joined = a;
    joined.resize(a.rows(), a.cols() + b.cols());
    joined << a, b;
    a = joined;
  };
  batch = rollout_;
  join(batch.observations, demo.observations);
  join(batch.actions, demo.actions);
  join(batch.values, demo.values);
  join(batch.rewards, demo.rewards);
  join(returns, demo_returns);
  join(advantages, demo_advantages);
  batch.terminated.insert(batch.terminated.end(), demo.terminated.begin(), demo.terminated.end());
  batch.truncated.insert(batch.truncated.end(), demo.truncated.begin(), demo.truncated.end());
  join(batch.truncation_values, demo.truncation_values);
  batch.steps = static_cast<int>(batch.observations.cols());
  batch.worlds = 1;
  batch.demo_samples = n;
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
  RowVector returns, advantages;
  while (steps_ < spec_.total_steps) {
    UpdateMetrics metrics;
    metrics.phase = phase_;
    collect(metrics);
    steps_ += static_cast<long long>(spec_.worlds) * spec_.rollout_steps;
    compute_returns(spec_.ppo, rollout_, returns, advantages);
    const std::uint64_t update_seed =
        spec_.seed * 1000003ull + static_cast<std::uint64_t>(updates_);
    if (spec_.ppo.anneal_learning_rate) anneal_learning_rates();
    if (demos_ != nullptr && spec_.demo_mode == DemoMode::kPaper) {
      Rollout batch;
      mix_demos(batch, returns, advantages);
      metrics.ppo = ppo_update(spec_.ppo, model_, batch, returns, advantages, update_seed);
    } else if (demos_ != nullptr) {
      const DemoTerm term = bc_term();
      metrics.demo_weight = term.weight;
      metrics.ppo =
          ppo_update(spec_.ppo, model_, rollout_, returns, advantages, update_seed, &term);
    } else {
      metrics.ppo = ppo_update(spec_.ppo, model_, rollout_, returns, advantages, update_seed);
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

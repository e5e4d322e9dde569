// Demonstrations in PPO training (usvrl/ppo/trainer.hpp, docs/demos.md): the paper's mode joins
// demo transitions to the batch, the bc mode adds a separate term. Every rank holds the whole
// set; in paper mode shard s takes the s-th of S slices of the transitions.
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl {

void Trainer::attach_demos(const DemoSet* demos) {
  demos_ =
      demos != nullptr && spec_.demo_fraction > 0 && !demos->episodes.empty() ? demos : nullptr;
  phase_updates_ = 0;
  next_demo_ = 0;
  if (demos_ == nullptr) return;
  if (demos_->obs_dim != obs_dim_) {
    throw InputError("demonstrations of " + demos_->scenario + ": observation size " +
                     std::to_string(demos_->obs_dim) + " differs from the policy's " +
                     std::to_string(obs_dim_));
  }
  const auto n = static_cast<Eigen::Index>(demos_->transitions());
  demo_observations_raw_.resize(obs_dim_, n);
  demo_actions_.resize(kActionDim, n);
  Eigen::Index at = 0;
  for (const DemoEpisode& e : demos_->episodes) {
    demo_observations_raw_.middleCols(at, e.steps()) =
        Eigen::Map<const Matrix>(e.observations.data(), obs_dim_, e.steps());
    demo_actions_.middleCols(at, e.steps()) =
        Eigen::Map<const Matrix>(e.actions.data(), kActionDim, e.steps());
    at += e.steps();
  }
}

DemoTerm Trainer::bc_term() {
  const Eigen::Index demos = demos_ != nullptr ? demo_observations_raw_.cols() : 0;
  const Eigen::Index labels = std::min<long long>(labels_written_, label_observations_raw_.cols());
  bc_observations_.resize(obs_dim_, demos + labels);
  bc_actions_.resize(kActionDim, demos + labels);
  if (demos > 0) {
    bc_observations_.leftCols(demos) = demo_observations_raw_;
    bc_actions_.leftCols(demos) = demo_actions_;
  }
  if (labels > 0) {
    bc_observations_.rightCols(labels) = label_observations_raw_.leftCols(labels);
    bc_actions_.rightCols(labels) = label_actions_.leftCols(labels);
  }
  model_.obs_norm.apply(bc_observations_);
  DemoTerm term;
  term.observations = &bc_observations_;
  term.actions = &bc_actions_;
  term.weight = spec_.bc_weight * std::pow(spec_.bc_decay, phase_updates_);
  const double on_policy =
      static_cast<double>(spec_.rollout_steps) * spec_.worlds / spec_.ppo.minibatches;
  term.per_minibatch =
      static_cast<int>(std::llround(spec_.demo_fraction / (1.0 - spec_.demo_fraction) * on_policy));
  return term;
}

void Trainer::mix_demos() {
  const DemoSet& set = *demos_;
  const long long on_policy = static_cast<long long>(spec_.rollout_steps) * spec_.worlds;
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
  // each shard's batch: its on-policy samples, then its slice of the demo samples
  const int S = spec_.ppo.shards;
  for (std::size_t j = 0; j < shards_.size(); ++j) {
    Shard& shard = shards_[j];
    const long long s = first_shard_ + static_cast<long long>(j);
    const int lo = static_cast<int>(s * n / S), count = static_cast<int>((s + 1) * n / S) - lo;
    const auto join = [lo, count](auto& a, const auto& b) {
      auto joined = a;
      joined.resize(a.rows(), a.cols() + count);
      joined << a, b.middleCols(lo, count);
      a = joined;
    };
    Rollout& batch = shard.batch;
    batch = shard.rollout;
    join(batch.observations, demo.observations);
    join(batch.actions, demo.actions);
    join(batch.values, demo.values);
    join(batch.rewards, demo.rewards);
    join(shard.returns, demo_returns);
    join(shard.advantages, demo_advantages);
    batch.terminated.insert(batch.terminated.end(), demo.terminated.begin() + lo,
                            demo.terminated.begin() + lo + count);
    batch.truncated.insert(batch.truncated.end(), demo.truncated.begin() + lo,
                           demo.truncated.begin() + lo + count);
    join(batch.truncation_values, demo.truncation_values);
    batch.steps = static_cast<int>(batch.observations.cols());
    batch.worlds = 1;
    batch.demo_samples = count;
  }
}

}  // namespace usv::rl

// The PPO-Clip update (Eqs. 10-11) over sharded batches (usvrl/ppo/ppo.hpp, docs/distributed.md):
// every shard draws its share of each minibatch, the shards' gradients and loss sums add in the
// fixed tree order, and every rank applies the same optimiser steps.
#include "ppo_terms.hpp"
#include "shard_sum.hpp"
#include "usvrl/nn/batched_forward.hpp"
#include "usvrl/nn/gaussian.hpp"

#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>

namespace usv::rl {
namespace {

using ppo_terms::ShardMinibatch;
using ppo_terms::ShardWorker;

// A permutation of [0, n) keyed by (seed, shard, epoch): Fisher-Yates on Philox draws; shard 0's
// is the one the single-shard learner always drew.
void shuffle(std::vector<int>& order, std::uint64_t seed, int shard, int epoch) {
  std::iota(order.begin(), order.end(), 0);
  if (order.size() < 2) return;
  Rng rng(seed, static_cast<std::uint32_t>(shard), static_cast<std::uint32_t>(epoch), 0,
          RngStream::kPolicy);
  for (std::size_t i = order.size() - 1; i > 0; --i) {
    const std::size_t j = rng.next_u32() % (i + 1);
    std::swap(order[i], order[j]);
  }
}

// PPO-PyTorch: normalised Monte-Carlo returns are the value targets and A = R_norm - V.
void normalize_returns(const RowVector& values, RowVector& returns, RowVector& advantages) {
  const float mean = returns.mean();
  const float std = std::sqrt((returns.array() - mean).square().mean());
  returns = (returns.array() - mean) / (std + 1e-7f);
  advantages = returns - values;
}

// Per-minibatch advantage normalisation (the modern profile), with the unbiased variance.
void normalize_advantages(RowVector& adv, int batch) {
  const float mean = adv.mean();
  const float std = std::sqrt((adv.array() - mean).square().sum() / std::max(1, batch - 1));
  adv = (adv.array() - mean) / (std + 1e-8f);
}

// The rows of every shard, shard after shard, from each rank's local shards in order.
RowVector gather_rows(const ShardPlacement& p, const std::vector<const RowVector*>& local) {
  std::string bytes;
  for (const RowVector* r : local) {
    bytes.append(reinterpret_cast<const char*>(r->data()), r->size() * sizeof(float));
  }
  std::string joined;
  if (p.comm == nullptr) {
    joined = std::move(bytes);
  } else {
    for (const std::string& part : p.comm->allgather_variable(bytes)) joined += part;
  }
  RowVector all(static_cast<Eigen::Index>(joined.size() / sizeof(float)));
  std::memcpy(all.data(), joined.data(), joined.size());
  return all;
}

void fill_leaf(const ShardWorker& w, Partial& p) {
  const Eigen::Index na = w.actor->gradients().size(), nc = w.critic->gradients().size();
  p.gradients.head(na) = w.actor->gradients();
  p.gradients.segment(na, nc) = w.critic->gradients();
  p.gradients.tail(w.log_std_gradient.size()) = w.log_std_gradient;
  p.sums = {w.sums.policy_loss, w.sums.kl, w.sums.clipped, w.sums.value_error, w.sums.demo_nll};
  p.max_ratio_error = w.sums.max_ratio_error;
}

// The optimiser steps of the summed gradient: the same on every rank.
void apply(const PpoSpec& spec, ActorCritic& m, const Partial& total) {
  const Eigen::Index na = m.actor.gradients().size(), nc = m.critic.gradients().size();
  m.actor.gradients() = total.gradients.head(na);
  m.actor_optimiser.step(m.actor.parameters(), m.actor.gradients());
  if (m.learn_log_std) {
    // the entropy bonus: d(-c H)/d log_std = -c per dimension
    Vector grad = total.gradients.tail(m.log_std.size());
    grad.array() -= static_cast<float>(spec.entropy_coefficient);
    m.log_std_optimiser.step(m.log_std, grad);
  }
  m.critic.gradients() = total.gradients.segment(na, nc);
  m.critic_optimiser.step(m.critic.parameters(), m.critic.gradients());
}

// The sample counts of every shard, shard after shard, where each starts among them, and this
// rank's.
struct ShardCounts {
  std::vector<int> counts, offsets, local;
};

ShardCounts gather_counts(const ShardPlacement& place, const std::vector<ShardBatch>& local) {
  const int L = static_cast<int>(local.size()), S = place.total;
  ShardCounts c{std::vector<int>(S), std::vector<int>(S + 1, 0), std::vector<int>(L)};
  for (int j = 0; j < L; ++j) c.local[j] = static_cast<int>(local[j].rollout->observations.cols());
  if (place.comm != nullptr) {
    place.comm->allgather(c.local.data(), L, c.counts.data());
  } else {
    c.counts = c.local;
  }
  for (int s = 0; s < S; ++s) c.offsets[s + 1] = c.offsets[s] + c.counts[s];
  return c;
}

// The returns and advantages of every shard, shard after shard.
void gather_targets(const PpoSpec& spec, const ShardPlacement& place,
                    const std::vector<ShardBatch>& local, RowVector& returns,
                    RowVector& advantages) {
  std::vector<const RowVector*> local_returns, local_advantages, local_values;
  for (const ShardBatch& b : local) {
    local_returns.push_back(b.returns);
    local_advantages.push_back(b.advantages);
    local_values.push_back(&b.rollout->values);
  }
  returns = gather_rows(place, local_returns);
  advantages = gather_rows(place, local_advantages);
  if (spec.normalize_returns)
    normalize_returns(gather_rows(place, local_values), returns, advantages);
}

// Every local shard's networks, value targets and old log-probabilities.
void start_workers(ActorCritic& m, const std::vector<ShardBatch>& local, const RowVector& returns,
                   const ShardCounts& c, const ShardPlacement& place,
                   std::vector<ShardWorker>& workers) {
  const int L = static_cast<int>(local.size());
  for (int j = 0; j < L; ++j) {
    ShardWorker& w = workers[j];
    if (j == 0) {
      w.actor = &m.actor;
      w.critic = &m.critic;
    } else {
      w.actor_copy = m.actor;
      w.critic_copy = m.critic;
      w.actor = &w.actor_copy;
      w.critic = &w.critic_copy;
    }
    w.returns = returns.segment(c.offsets[place.first + j], c.local[j]);
  }
  // Old log-probabilities: every sample is re-scored under the parameters the update starts
  // from. For on-policy samples this equals the recorded behaviour log-prob; it is how the paper
  // scores demonstrations (Sec. 3.2); and it runs on the first epoch's shapes, so the first
  // epoch's ratio is exactly 1.
  // (blocks of columns on every thread: bitwise forward()'s, batched_forward.hpp)
  BatchedForward inference;
  Matrix mean0;
  for (int j = 0; j < L; ++j) {
    inference.run(m.actor, local[j].rollout->observations, mean0, place.threads);
    workers[j].behaviour_lp = gaussian_log_prob(local[j].rollout->actions, mean0, m.log_std);
  }
}

// How every epoch splits the samples: each shard's minibatch size and sample order (drawn anew
// each epoch unless one minibatch takes all), and the demo samples' order.
struct MinibatchPlan {
  bool full = false;
  std::vector<int> batch;  // per shard
  int batch_total = 0;
  std::vector<std::vector<int>> order;
  int demo_n = 0, nd = 0;  // demo samples in the set, and per minibatch
  std::vector<int> demo_order;
};

MinibatchPlan plan_minibatches(const PpoSpec& spec, const ShardCounts& c, const DemoTerm* demo) {
  const int S = static_cast<int>(c.counts.size());
  MinibatchPlan p;
  p.full = spec.minibatches == 1;
  p.batch.resize(S);
  for (int s = 0; s < S; ++s) p.batch_total += p.batch[s] = c.counts[s] / spec.minibatches;
  p.order.resize(S);
  for (int s = 0; s < S; ++s) {
    p.order[s].resize(c.counts[s]);
    std::iota(p.order[s].begin(), p.order[s].end(), 0);
  }
  p.demo_n = demo ? static_cast<int>(demo->observations->cols()) : 0;
  p.nd = demo ? demo->per_minibatch : 0;
  p.demo_order.resize(p.demo_n);
  return p;
}

// Minibatch b's advantages, shard after shard, normalised together.
void minibatch_advantages(const PpoSpec& spec, const MinibatchPlan& p, const ShardCounts& c,
                          const RowVector& advantages, int b, RowVector& adv_mb) {
  for (int s = 0, at = 0; s < static_cast<int>(p.batch.size()); ++s) {
    for (int i = 0; i < p.batch[s]; ++i) {
      adv_mb[at++] = advantages[c.offsets[s] + p.order[s][b * p.batch[s] + i]];
    }
  }
  if (spec.normalize_advantages) normalize_advantages(adv_mb, p.batch_total);
}

// Local shard j's slice of minibatch b: its samples, advantages and share of the demo samples,
// on networks at the model's parameters.
void load_minibatch(const ActorCritic& m, const Rollout& r, const MinibatchPlan& p,
                    const RowVector& adv_mb, const ShardPlacement& place, int j, int epoch, int b,
                    ShardWorker& w) {
  const int S = place.total;
  const int s = place.first + j, bs = p.batch[s], nd = p.nd;
  ShardMinibatch& mb = w.mb;
  if (j > 0) {
    w.actor_copy.parameters() = m.actor.parameters();
    w.critic_copy.parameters() = m.critic.parameters();
  }
  int at = 0;
  for (int t = 0; t < s; ++t) at += p.batch[t];
  w.adv_mb = adv_mb.segment(at, bs);
  if (p.full) {
    mb.obs = &r.observations;
    mb.act = &r.actions;
    mb.old_lp = &w.behaviour_lp;
    mb.ret = &w.returns;
  } else {
    const std::vector<int> index(p.order[s].begin() + b * bs, p.order[s].begin() + (b + 1) * bs);
    w.obs_mb = r.observations(Eigen::all, index);
    w.act_mb = r.actions(Eigen::all, index);
    w.old_lp_mb = w.behaviour_lp(Eigen::all, index);
    w.ret_mb = w.returns(Eigen::all, index);
    mb.obs = &w.obs_mb;
    mb.act = &w.act_mb;
    mb.old_lp = &w.old_lp_mb;
    mb.ret = &w.ret_mb;
  }
  mb.adv = &w.adv_mb;
  mb.size = bs;
  mb.total = p.batch_total;
  mb.first = epoch == 0 && b == 0;
  mb.demo_columns.clear();
  mb.demo_total = nd;
  // shard s takes its share of the minibatch's demo samples
  for (long long k = static_cast<long long>(s) * nd / S; k < static_cast<long long>(s + 1) * nd / S;
       ++k) {
    mb.demo_columns.push_back(p.demo_order[(static_cast<long long>(b) * nd + k) % p.demo_n]);
  }
  w.sums = {};
}

// Actor and critic of every local shard are independent tasks, each on one thread (Eigen
// single-threaded): their bits do not depend on which thread runs them.
void compute_gradients(const PpoSpec& spec, const DemoTerm* demo, const ActorCritic& m, int threads,
                       std::vector<ShardWorker>& workers) {
  const int L = static_cast<int>(workers.size());
  const int team = std::max(1, std::min(threads, 2 * L));
#pragma omp parallel for num_threads(team) schedule(static)
  for (int task = 0; task < 2 * L; ++task) {
    ShardWorker& w = workers[task / 2];
    if (task % 2 == 0) {
      ppo_terms::policy_gradient(spec, demo, m.log_std, w);
    } else {
      ppo_terms::value_gradient(spec, w);
    }
  }
}

}  // namespace

PpoStats ppo_update(const PpoSpec& spec, ActorCritic& m, const std::vector<ShardBatch>& local,
                    const ShardPlacement& place, std::uint64_t seed, const DemoTerm* demo_term) {
  // Every product runs single-threaded on a shape fixed by the sample counts: Eigen's blocking
  // changes with its thread count, and so would the bits.
  Eigen::setNbThreads(1);
  const DemoTerm* demo = demo_term != nullptr && demo_term->weight > 0 &&
                                 demo_term->per_minibatch > 0 && demo_term->observations->cols() > 0
                             ? demo_term
                             : nullptr;  // a zero-weight term is skipped: bitwise plain PPO
  const int L = static_cast<int>(local.size()), S = place.total;
  // sample counts, returns and advantages of every shard, shard after shard
  const ShardCounts counts = gather_counts(place, local);
  RowVector returns, advantages;
  gather_targets(spec, place, local, returns, advantages);
  std::vector<ShardWorker> workers(L);
  start_workers(m, local, returns, counts, place, workers);
  MinibatchPlan plan = plan_minibatches(spec, counts, demo);
  const std::uint64_t demo_seed = seed ^ 0x9E3779B97F4A7C15ull;
  RowVector adv_mb(plan.batch_total);
  ShardSum shard_sum(place, L,
                     m.actor.gradients().size() + m.critic.gradients().size() + m.log_std.size());
  PpoStats stats;
  for (int epoch = 0; epoch < spec.epochs; ++epoch) {
    if (!plan.full) {
      for (int s = 0; s < S; ++s) shuffle(plan.order[s], seed, s, epoch);
    }
    if (demo) shuffle(plan.demo_order, demo_seed, 0, epoch);
    double kl_sum = 0, clip_sum = 0, policy_sum = 0, value_sum = 0, demo_sum = 0;
    for (int b = 0; b < spec.minibatches; ++b) {
      minibatch_advantages(spec, plan, counts, advantages, b, adv_mb);
      for (int j = 0; j < L; ++j) {
        load_minibatch(m, *local[j].rollout, plan, adv_mb, place, j, epoch, b, workers[j]);
      }
      compute_gradients(spec, demo, m, place.threads, workers);
      for (int j = 0; j < L; ++j) fill_leaf(workers[j], shard_sum.leaf(j));
      const Partial& total = shard_sum.sum();
      apply(spec, m, total);
      const int batch_total = plan.batch_total;
      policy_sum += total.sums[0] / batch_total;
      value_sum += total.sums[3] / batch_total;
      kl_sum += total.sums[1] / batch_total;
      clip_sum += total.sums[2] / batch_total;
      if (demo) demo_sum += total.sums[4] / plan.nd;
      if (epoch == 0 && b == 0) stats.first_epoch_max_ratio_error = total.max_ratio_error;
    }
    stats.policy_loss = policy_sum / spec.minibatches;
    stats.value_loss = value_sum / spec.minibatches;
    stats.approx_kl = kl_sum / spec.minibatches;
    stats.clip_fraction = clip_sum / spec.minibatches;
    stats.demo_loss = demo_sum / spec.minibatches;
    stats.epochs_run = epoch + 1;
    if (spec.target_kl > 0 && stats.approx_kl > spec.target_kl) break;
  }
  stats.entropy = gaussian_entropy(m.log_std);
  return stats;
}

PpoStats ppo_update(const PpoSpec& spec, ActorCritic& model, const Rollout& rollout,
                    const RowVector& returns, const RowVector& advantages, std::uint64_t seed,
                    const DemoTerm* demo, int threads) {
  const ShardPlacement one{1, 0, nullptr, threads};
  return ppo_update(spec, model, {ShardBatch{&rollout, &returns, &advantages}}, one, seed, demo);
}

}  // namespace usv::rl

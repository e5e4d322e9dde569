// The PPO-Clip update (Eqs. 10-11), with the paper's and the modern profile's details
// (../shared/reference/learner.md §1.1, §1.4).
#include "ppo_trace.hpp"
#include "usvrl/nn/gaussian.hpp"
#include "usvrl/ppo/ppo.hpp"

#include "usv/rng.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace usv::rl {

PpoSpec paper_profile() { return PpoSpec{}; }

PpoSpec modern_profile() {
  PpoSpec s;
  s.profile = "modern";
  s.epochs = 10;
  s.minibatches = 32;
  s.gae_lambda = 0.95;
  s.actor_learning_rate = 3e-4;
  s.critic_learning_rate = 3e-4;
  s.normalize_returns = false;
  s.normalize_advantages = true;
  s.max_grad_norm = 0.5;
  s.target_kl = 0.0;
  s.bootstrap_truncation = true;
  s.bootstrap_cut = true;
  s.normalize_observations = true;
  s.entropy_coefficient = 0.0;
  return s;
}

ActorCritic::ActorCritic(int obs_dim, int action_dim, const PpoSpec& spec, double initial_std,
                         std::uint64_t seed)
    : actor(MlpSpec{{obs_dim, 512, 256, action_dim}, OutputActivation::kTanh}),
      critic(MlpSpec{{obs_dim, 512, 256, 1}, OutputActivation::kLinear}),
      log_std(Vector::Constant(action_dim, static_cast<float>(std::log(initial_std)))),
      actor_optimiser(actor.parameters().size(),
                      AdamSpec{spec.actor_learning_rate, 0.9, 0.999, 1e-8, spec.max_grad_norm}),
      critic_optimiser(critic.parameters().size(),
                       AdamSpec{spec.critic_learning_rate, 0.9, 0.999, 1e-8, spec.max_grad_norm}),
      log_std_optimiser(action_dim, AdamSpec{spec.actor_learning_rate, 0.9, 0.999, 1e-8, 0.0}) {
  obs_norm.reset(obs_dim, spec.normalize_observations);
  Rng rng(seed, 0, 0, 0, RngStream::kPolicy);
  actor.initialise([&rng] { return rng.uniform(); }, 0.01f);
  critic.initialise([&rng] { return rng.uniform(); }, 1.0f);
}

namespace {

// A permutation of [0, n) keyed by (seed, epoch): Fisher-Yates on Philox draws.
void shuffle(std::vector<int>& order, std::uint64_t seed, int epoch) {
  std::iota(order.begin(), order.end(), 0);
  Rng rng(seed, 0, static_cast<std::uint32_t>(epoch), 0, RngStream::kPolicy);
  for (std::size_t i = order.size() - 1; i > 0; --i) {
    const std::size_t j = rng.next_u32() % (i + 1);
    std::swap(order[i], order[j]);
  }
}

// PPO-PyTorch: normalised Monte-Carlo returns are the value targets and A = R_norm - V.
void normalize_returns(const Rollout& rollout, RowVector& returns, RowVector& advantages) {
  const float mean = returns.mean();
  const float std = std::sqrt((returns.array() - mean).square().mean());
  returns = (returns.array() - mean) / (std + 1e-7f);
  advantages = returns - rollout.values;
}

// Per-minibatch advantage normalisation (the modern profile), with the unbiased variance.
void normalize_advantages(RowVector& adv, int batch) {
  const float mean = adv.mean();
  const float std = std::sqrt((adv.array() - mean).square().sum() / std::max(1, batch - 1));
  adv = (adv.array() - mean) / (std + 1e-8f);
}

// One minibatch as the terms see it; the demo samples (bc mode) are not part of it.
struct Minibatch {
  const Matrix& obs;
  const Matrix& act;
  const RowVector& old_lp;
  const RowVector& adv;
  const RowVector& ret;
  int size = 0;        // on-policy samples
  int index = 0;       // b within the epoch
  bool first = false;  // epoch 0, minibatch 0: the ratio must be exactly 1
  // for the trace: the batch columns of the samples (null: 0, 1, ...), from which on demos
  const std::vector<int>* columns = nullptr;
  int first_demo = 0;
  trace::Kind kind(int i) const {
    return (columns ? (*columns)[i] : i) >= first_demo ? trace::kDemo : trace::kPolicy;
  }
};

// Sums of one minibatch's terms, before the division by its size.
struct TermSums {
  double policy_loss = 0, kl = 0, clipped = 0, value_error = 0, demo_nll = 0;
  trace::EpochSums* epoch = nullptr;     // the trace's ratio sums of this epoch
  trace::Moments* advantages = nullptr;  // by kind, the first epoch only (else null)
};

// The clipped surrogate (Eq. 10): d(-min(r A, clip(r) A))/d log_prob = -r A where the
// unclipped term is the min; writes dlp[0, size).
void surrogate_term(const Minibatch& mb, const RowVector& lp, float clip, RowVector& dlp,
                    TermSums& sums, PpoStats& stats) {
  const int batch = mb.size;
  const RowVector ratio = (lp.leftCols(batch) - mb.old_lp).array().exp();
  for (int i = 0; i < batch; ++i) {
    const float r = ratio[i], a = mb.adv[i];
    const float unclipped = r * a, limited = std::clamp(r, 1 - clip, 1 + clip) * a;
    sums.policy_loss -= std::min(unclipped, limited);
    dlp[i] = unclipped <= limited ? -r * a / batch : 0.0f;
    sums.kl += (r - 1) - std::log(r);
    sums.clipped += std::fabs(r - 1) > clip;
    const trace::Kind kind = mb.kind(i);
    sums.epoch->add(kind, r, clip);
    trace::add_ratio_extremes(stats.trace, kind, r);
    if (sums.advantages) sums.advantages[kind].add(a);
    if (mb.first) {
      stats.first_epoch_max_ratio_error =
          std::max(stats.first_epoch_max_ratio_error, static_cast<double>(std::fabs(r - 1)));
    }
  }
}

// The bc term: -lambda_k * mean(max(log pi, -max_nlogp)) over the nd demo samples after the
// minibatch; no gradient where the clamp holds. Writes dlp[size, size + nd).
void bc_term(const DemoTerm& demo, const RowVector& lp, int batch, int nd, RowVector& dlp,
             TermSums& sums) {
  const float floor = static_cast<float>(-demo.max_nlogp);
  const float w = static_cast<float>(demo.weight) / nd;
  for (int j = 0; j < nd; ++j) {
    const float l = lp[batch + j];
    sums.demo_nll -= std::max(l, floor);
    dlp[batch + j] = l > floor ? -w : 0.0f;
  }
}

// The log_std step with the entropy bonus: d(-c H)/d log_std = -c per dimension. The bc term
// trains the mean only: the spread stays PPO's, so cloning does not collapse exploration.
void log_std_step(const PpoSpec& spec, ActorCritic& m, const Minibatch& mb, const Matrix& mean,
                  const RowVector& dlp) {
  Vector grad = (gaussian_log_prob_grad_log_std(mb.act, Matrix(mean.leftCols(mb.size)), m.log_std)
                     .array()
                     .rowwise() *
                 dlp.leftCols(mb.size).array())
                    .rowwise()
                    .sum();
  grad.array() -= static_cast<float>(spec.entropy_coefficient);
  m.log_std_optimiser.step(m.log_std, grad);
}

// The actor's scratch: the minibatch followed by its demo samples (bc mode), and gradients.
struct ActorScratch {
  Matrix obs, act, dmean;
};

// The actor's step: surrogate and bc term in one forward and backward pass (the demo samples
// ride along), then log_std.
void policy_step(const PpoSpec& spec, ActorCritic& m, const Minibatch& mb, const DemoTerm* demo,
                 const std::vector<int>& demo_order, ActorScratch& scratch, TermSums& sums,
                 PpoStats& stats) {
  const Matrix* actor_in = &mb.obs;
  const Matrix* actor_target = &mb.act;
  const int batch = mb.size;
  int nd = 0;
  if (demo) {
    nd = demo->per_minibatch;
    const int demo_n = static_cast<int>(demo_order.size());
    scratch.obs.resize(mb.obs.rows(), batch + nd);
    scratch.act.resize(mb.act.rows(), batch + nd);
    scratch.obs.leftCols(batch) = mb.obs;
    scratch.act.leftCols(batch) = mb.act;
    for (int j = 0; j < nd; ++j) {
      const int k = demo_order[(static_cast<long long>(mb.index) * nd + j) % demo_n];
      scratch.obs.col(batch + j) = demo->observations->col(k);
      scratch.act.col(batch + j) = demo->actions->col(k);
    }
    actor_in = &scratch.obs;
    actor_target = &scratch.act;
  }
  const Matrix mean = m.actor.forward(*actor_in);
  const RowVector lp = gaussian_log_prob(*actor_target, mean, m.log_std);
  RowVector dlp(batch + nd);
  surrogate_term(mb, lp, static_cast<float>(spec.clip), dlp, sums, stats);
  if (demo) bc_term(*demo, lp, batch, nd, dlp, sums);
  scratch.dmean =
      gaussian_log_prob_grad_mean(*actor_target, mean, m.log_std).array().rowwise() * dlp.array();
  m.actor.zero_gradients();
  m.actor.backward(scratch.dmean);
  m.actor_optimiser.step(m.actor.parameters(), m.actor.gradients());
  if (m.learn_log_std) log_std_step(spec, m, mb, mean, dlp);
}

// The value term: c_v * mean((V - R)^2); its step, and the sum of squared errors.
void value_step(const PpoSpec& spec, ActorCritic& m, const Minibatch& mb, Matrix& dvalue,
                TermSums& sums) {
  const Matrix value = m.critic.forward(mb.obs);
  const RowVector error = value.row(0) - mb.ret;
  dvalue = (2.0f * static_cast<float>(spec.value_coefficient) / mb.size) * error;
  m.critic.zero_gradients();
  m.critic.backward(dvalue);
  m.critic_optimiser.step(m.critic.parameters(), m.critic.gradients());
  sums.value_error = error.squaredNorm();
}

}  // namespace

PpoStats ppo_update(const PpoSpec& spec, ActorCritic& m, const Rollout& rollout,
                    const RowVector& returns_in, const RowVector& advantages_in, std::uint64_t seed,
                    const DemoTerm* demo_term) {
  const DemoTerm* demo = demo_term != nullptr && demo_term->weight > 0 &&
                                 demo_term->per_minibatch > 0 && demo_term->observations->cols() > 0
                             ? demo_term
                             : nullptr;  // a zero-weight term is skipped: bitwise plain PPO
  const int n = rollout.steps * rollout.worlds;
  RowVector returns = returns_in, advantages = advantages_in;
  if (spec.normalize_returns) normalize_returns(rollout, returns, advantages);
  // Old log-probabilities: every sample is re-scored under the parameters the update starts
  // from. For on-policy samples this equals the recorded behaviour log-prob; it is how the paper
  // scores demonstrations (Sec. 3.2); and it runs in the same single-threaded Eigen context as
  // the epochs, so the first epoch's ratio is exactly 1.
  // up to two threads, one per network, within the caller's budget (Eigen::setNbThreads)
  const int team = std::min(2, Eigen::nbThreads());
  RowVector behaviour_lp;
  PpoStats stats;
#pragma omp parallel sections num_threads(team)
  {
#pragma omp section
    {
      const Matrix mean0 = m.actor.forward(rollout.observations);
      behaviour_lp = gaussian_log_prob(rollout.actions, mean0, m.log_std);
      trace::write_batch_scales(returns_in, rollout.values, mean0, m.log_std, rollout.demo_samples,
                                stats.trace);
    }
  }
  const int batch = n / spec.minibatches;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  Matrix obs_mb, act_mb, dvalue;
  ActorScratch scratch;
  const int demo_n = demo ? static_cast<int>(demo->observations->cols()) : 0;
  std::vector<int> demo_order(demo_n);
  const std::uint64_t demo_seed = seed ^ 0x9E3779B97F4A7C15ull;
  RowVector old_lp_mb, adv_mb, ret_mb;
  trace::Moments advantage_moments[2];
  for (int epoch = 0; epoch < spec.epochs; ++epoch) {
    trace::EpochSums epoch_sums;
    if (spec.minibatches > 1) shuffle(order, seed, epoch);
    if (demo) shuffle(demo_order, demo_seed, epoch);
    double kl_sum = 0, clip_sum = 0, policy_sum = 0, value_sum = 0, demo_sum = 0;
    for (int b = 0; b < spec.minibatches; ++b) {
      const std::vector<int> index(order.begin() + b * batch, order.begin() + (b + 1) * batch);
      const bool full = spec.minibatches == 1;
      if (!full) {
        obs_mb = rollout.observations(Eigen::all, index);
        act_mb = rollout.actions(Eigen::all, index);
        old_lp_mb = behaviour_lp(Eigen::all, index);
        adv_mb = advantages(Eigen::all, index);
        ret_mb = returns(Eigen::all, index);
      }
      RowVector adv = full ? advantages : adv_mb;
      if (spec.normalize_advantages) normalize_advantages(adv, batch);
      const Minibatch mb{full ? rollout.observations : obs_mb,
                         full ? rollout.actions : act_mb,
                         full ? behaviour_lp : old_lp_mb,
                         adv,
                         full ? returns : ret_mb,
                         batch,
                         b,
                         epoch == 0 && b == 0,
                         full ? nullptr : &index,
                         n - rollout.demo_samples};
      TermSums sums;
      sums.epoch = &epoch_sums;
      if (epoch == 0) sums.advantages = advantage_moments;
        // Actor and critic are independent within a minibatch and cost the same: one thread each
        // (Eigen runs single-threaded inside a parallel region) scales better than splitting
        // every GEMM, whose thin shapes and elementwise passes do not parallelise well.
#pragma omp parallel sections num_threads(team)
      {
#pragma omp section
        policy_step(spec, m, mb, demo, demo_order, scratch, sums, stats);
#pragma omp section
        value_step(spec, m, mb, dvalue, sums);
      }

      policy_sum += sums.policy_loss / batch;
      value_sum += sums.value_error / batch;
      kl_sum += sums.kl / batch;
      clip_sum += sums.clipped / batch;
      if (demo) demo_sum += sums.demo_nll / demo->per_minibatch;
    }
    stats.policy_loss = policy_sum / spec.minibatches;
    stats.value_loss = value_sum / spec.minibatches;
    stats.approx_kl = kl_sum / spec.minibatches;
    stats.clip_fraction = clip_sum / spec.minibatches;
    stats.demo_loss = demo_sum / spec.minibatches;
    stats.epochs_run = epoch + 1;
    epoch_sums.write(stats.trace);
    if (epoch == 0) stats.trace.value_loss_first = stats.value_loss;
    if (spec.target_kl > 0 && stats.approx_kl > spec.target_kl) break;
  }
  stats.entropy = gaussian_entropy(m.log_std);
  PpoTrace& t = stats.trace;
  t.advantage_mean_policy = advantage_moments[trace::kPolicy].mean();
  t.advantage_std_policy = advantage_moments[trace::kPolicy].std();
  t.advantage_mean_demo = advantage_moments[trace::kDemo].mean();
  t.advantage_std_demo = advantage_moments[trace::kDemo].std();
  return stats;
}

double ppo_update_flops(const ActorCritic& m, int samples, int epochs) {
  const auto macs = [](const MlpSpec& spec) {
    double forward = 0, input_gradients = 0;
    for (std::size_t l = 1; l < spec.sizes.size(); ++l) {
      const double layer = static_cast<double>(spec.sizes[l]) * spec.sizes[l - 1];
      forward += layer;
      if (l > 1) input_gradients += layer;
    }
    return 2 * forward + input_gradients;  // forward, weight gradients, input gradients
  };
  return 2.0 * (macs(m.actor.spec()) + macs(m.critic.spec())) * samples * epochs;
}

}  // namespace usv::rl

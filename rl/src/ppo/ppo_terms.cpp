// One shard's terms of a PPO minibatch (ppo_terms.hpp), with the paper's and the modern profile's
// details (PPO-PyTorch's PPO.py; Huang et al. 2022; docs/learner.md#profiles).
#include "ppo_terms.hpp"

#include "usvrl/nn/gaussian.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::ppo_terms {
namespace {

// The clipped surrogate (Eq. 10): d(-min(r A, clip(r) A))/d log_prob = -r A where the
// unclipped term is the min, over the whole minibatch's size; writes dlp[0, size).
void surrogate_term(const ShardMinibatch& mb, const RowVector& lp, float clip, RowVector& dlp,
                    TermSums& sums) {
  const int batch = mb.size;
  const RowVector ratio = (lp.leftCols(batch) - *mb.old_lp).array().exp();
  for (int i = 0; i < batch; ++i) {
    const float r = ratio[i], a = (*mb.adv)[i];
    const float unclipped = r * a, limited = std::clamp(r, 1 - clip, 1 + clip) * a;
    sums.policy_loss -= std::min(unclipped, limited);
    dlp[i] = unclipped <= limited ? -r * a / mb.total : 0.0f;
    sums.kl += (r - 1) - std::log(r);
    sums.clipped += std::fabs(r - 1) > clip;
    if (mb.first) {
      sums.max_ratio_error = std::max(sums.max_ratio_error, static_cast<double>(std::fabs(r - 1)));
    }
  }
}

// The bc term: -lambda_k * mean(max(log pi, -max_nlogp)) over the minibatch's demo samples; no
// gradient where the clamp holds. Writes dlp[size, size + this shard's demo samples).
void bc_term(const DemoTerm& demo, const ShardMinibatch& mb, const RowVector& lp, RowVector& dlp,
             TermSums& sums) {
  const float floor = static_cast<float>(-demo.max_nlogp);
  const float w = static_cast<float>(demo.weight) / mb.demo_total;
  for (std::size_t j = 0; j < mb.demo_columns.size(); ++j) {
    const float l = lp[mb.size + static_cast<Eigen::Index>(j)];
    sums.demo_nll -= std::max(l, floor);
    dlp[mb.size + static_cast<Eigen::Index>(j)] = l > floor ? -w : 0.0f;
  }
}

}  // namespace

void policy_gradient(const PpoSpec& spec, const DemoTerm* demo, const Vector& log_std,
                     ShardWorker& worker) {
  const ShardMinibatch& mb = worker.mb;
  const Matrix* actor_in = mb.obs;
  const Matrix* actor_target = mb.act;
  const int batch = mb.size;
  const int nd = demo ? static_cast<int>(mb.demo_columns.size()) : 0;
  if (demo) {
    worker.actor_in.resize(mb.obs->rows(), batch + nd);
    worker.actor_target.resize(mb.act->rows(), batch + nd);
    worker.actor_in.leftCols(batch) = *mb.obs;
    worker.actor_target.leftCols(batch) = *mb.act;
    for (int j = 0; j < nd; ++j) {
      worker.actor_in.col(batch + j) = demo->observations->col(mb.demo_columns[j]);
      worker.actor_target.col(batch + j) = demo->actions->col(mb.demo_columns[j]);
    }
    actor_in = &worker.actor_in;
    actor_target = &worker.actor_target;
  }
  Mlp<float>& actor = *worker.actor;
  const Matrix mean = actor.forward(*actor_in);
  const RowVector lp = gaussian_log_prob(*actor_target, mean, log_std);
  RowVector dlp(batch + nd);
  surrogate_term(mb, lp, static_cast<float>(spec.clip), dlp, worker.sums);
  if (demo) bc_term(*demo, mb, lp, dlp, worker.sums);
  worker.dmean =
      gaussian_log_prob_grad_mean(*actor_target, mean, log_std).array().rowwise() * dlp.array();
  actor.zero_gradients();
  actor.backward(worker.dmean);
  // the bc term trains the mean only: the spread stays PPO's, so cloning does not collapse
  // exploration
  worker.log_std_gradient =
      (gaussian_log_prob_grad_log_std(*mb.act, Matrix(mean.leftCols(batch)), log_std)
           .array()
           .rowwise() *
       dlp.leftCols(batch).array())
          .rowwise()
          .sum();
}

void value_gradient(const PpoSpec& spec, ShardWorker& worker) {
  const ShardMinibatch& mb = worker.mb;
  Mlp<float>& critic = *worker.critic;
  const Matrix value = critic.forward(*mb.obs);
  const RowVector error = value.row(0) - *mb.ret;
  worker.dvalue = (2.0f * static_cast<float>(spec.value_coefficient) / mb.total) * error;
  critic.zero_gradients();
  critic.backward(worker.dvalue);
  worker.sums.value_error = error.squaredNorm();
}

}  // namespace usv::rl::ppo_terms

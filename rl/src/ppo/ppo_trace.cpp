// The update's trace (docs/learner.md#traces): ratios of the whole update, on-policy samples and
// demonstrations apart, from snapshots of the actor before and after it.
#include "ppo_trace.hpp"

#include "usvrl/nn/gaussian.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::trace {
namespace {

enum Kind { kPolicy = 0, kDemo = 1 };

// Count, sum and sum of squares: a mean and a population standard deviation.
struct Moments {
  double count = 0, sum = 0, square_sum = 0;
  void add(double x) {
    count += 1;
    sum += x;
    square_sum += x * x;
  }
  double mean() const { return count > 0 ? sum / count : 0; }
  double std() const {
    return count > 0 ? std::sqrt(std::max(0.0, square_sum / count - mean() * mean())) : 0;
  }
};

}  // namespace

Snapshot snapshot(ActorCritic& model, const std::vector<const Rollout*>& batches) {
  Snapshot s;
  for (const Rollout* b : batches) {
    s.mean.push_back(model.actor.forward(b->observations));
    s.log_prob.push_back(gaussian_log_prob(b->actions, s.mean.back(), model.log_std));
  }
  return s;
}

void write(const PpoSpec& spec, const Snapshot& before, const Snapshot& after,
           const Vector& log_std_before, const std::vector<const Rollout*>& batches,
           const std::vector<const RowVector*>& returns,
           const std::vector<const RowVector*>& advantages, PpoTrace& t) {
  Moments kl[2], clipped[2], ratio_log[2], r[2], v[2], a[2], action[2], magnitude[2];
  double low[2] = {1, 1}, high[2] = {1, 1};
  // the paper profile's value targets are the z-scored returns, A = R_norm - V
  Moments all_returns;
  for (const RowVector* ret : returns) {
    for (Eigen::Index i = 0; i < ret->size(); ++i) all_returns.add((*ret)[i]);
  }
  for (std::size_t j = 0; j < batches.size(); ++j) {
    const Rollout& b = *batches[j];
    const int n = static_cast<int>(b.observations.cols()), first_demo = n - b.demo_samples;
    for (int i = 0; i < n; ++i) {
      const int k = i < first_demo ? kPolicy : kDemo;
      const double ratio = std::exp(static_cast<double>(after.log_prob[j][i]) -
                                    static_cast<double>(before.log_prob[j][i]));
      kl[k].add((ratio - 1) - std::log(ratio));
      clipped[k].add(std::fabs(ratio - 1) > spec.clip);
      ratio_log[k].add(std::log(ratio));
      low[k] = std::min(low[k], ratio);
      high[k] = std::max(high[k], ratio);
      const double ret = (*returns[j])[i], value = b.values[i];
      r[k].add(ret);
      v[k].add(value);
      a[k].add(spec.normalize_returns
                   ? (ret - all_returns.mean()) / (all_returns.std() + 1e-7) - value
                   : (*advantages[j])[i]);
      if (k == kPolicy) {
        for (int d = 0; d < 2 && d < before.mean[j].rows(); ++d) {
          action[d].add(before.mean[j](d, i));
          magnitude[d].add(std::fabs(before.mean[j](d, i)));
        }
      }
    }
  }
  t.kl_policy = kl[kPolicy].mean();
  t.kl_demo = kl[kDemo].mean();
  t.clip_policy = clipped[kPolicy].mean();
  t.clip_demo = clipped[kDemo].mean();
  t.ratio_min_policy = low[kPolicy];
  t.ratio_max_policy = high[kPolicy];
  t.ratio_min_demo = low[kDemo];
  t.ratio_max_demo = high[kDemo];
  t.advantage_mean_policy = a[kPolicy].mean();
  t.advantage_std_policy = a[kPolicy].std();
  t.advantage_mean_demo = a[kDemo].mean();
  t.advantage_std_demo = a[kDemo].std();
  t.return_mean_policy = r[kPolicy].mean();
  t.return_std_policy = r[kPolicy].std();
  t.return_mean_demo = r[kDemo].mean();
  t.return_std_demo = r[kDemo].std();
  t.value_mean_policy = v[kPolicy].mean();
  t.value_mean_demo = v[kDemo].mean();
  for (int d = 0; d < 2 && d < log_std_before.size(); ++d) {
    t.action_mean[d] = action[d].mean();
    t.action_abs_mean[d] = magnitude[d].mean();
    t.action_std[d] = std::exp(log_std_before[d]);
  }
}

}  // namespace usv::rl::trace

#pragma once
// The sums behind PpoTrace (usvrl/ppo/ppo.hpp): ppo_update feeds them sample by sample, on-policy
// samples and demonstrations apart, and they never change what the update computes.

#include "usvrl/ppo/ppo.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::trace {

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

// One epoch's ratio statistics by kind.
struct EpochSums {
  double kl[2] = {}, clipped[2] = {}, count[2] = {};
  void add(Kind k, float ratio, float clip) {
    kl[k] += (ratio - 1) - std::log(ratio);
    clipped[k] += std::fabs(ratio - 1) > clip;
    count[k] += 1;
  }
  void write(PpoTrace& t) const {
    const auto mean = [&](const double* v, Kind k) { return count[k] > 0 ? v[k] / count[k] : 0; };
    t.kl_policy = mean(kl, kPolicy);
    t.kl_demo = mean(kl, kDemo);
    t.clip_policy = mean(clipped, kPolicy);
    t.clip_demo = mean(clipped, kDemo);
  }
};

inline void add_ratio_extremes(PpoTrace& t, Kind k, float ratio) {
  double& low = k == kPolicy ? t.ratio_min_policy : t.ratio_min_demo;
  double& high = k == kPolicy ? t.ratio_max_policy : t.ratio_max_demo;
  low = std::min(low, static_cast<double>(ratio));
  high = std::max(high, static_cast<double>(ratio));
}

// Returns and values of the batch, on-policy columns first, the last `demo` columns
// demonstrations; the actor's mean action over the on-policy columns of `mean`.
inline void write_batch_scales(const RowVector& returns, const RowVector& values,
                               const Matrix& mean, const Vector& log_std, int demo, PpoTrace& t) {
  const int n = static_cast<int>(returns.size()), on_policy = n - demo;
  Moments r[2], v[2];
  for (int i = 0; i < n; ++i) {
    const Kind k = i < on_policy ? kPolicy : kDemo;
    r[k].add(returns[i]);
    v[k].add(values[i]);
  }
  t.return_mean_policy = r[kPolicy].mean();
  t.return_std_policy = r[kPolicy].std();
  t.return_mean_demo = r[kDemo].mean();
  t.return_std_demo = r[kDemo].std();
  t.value_mean_policy = v[kPolicy].mean();
  t.value_mean_demo = v[kDemo].mean();
  for (int k = 0; k < std::min<int>(2, static_cast<int>(mean.rows())); ++k) {
    Moments a, magnitude;
    for (int i = 0; i < on_policy; ++i) {
      a.add(mean(k, i));
      magnitude.add(std::fabs(mean(k, i)));
    }
    t.action_mean[k] = a.mean();
    t.action_abs_mean[k] = magnitude.mean();
    t.action_std[k] = std::exp(log_std[k]);
  }
}

}  // namespace usv::rl::trace

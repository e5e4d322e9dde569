// The tanh-squashed Gaussian of SAC's actor (Haarnoja et al. 2018, appendix C): reparameterised
// samples, their log-probability with the change-of-variables correction, and its gradient.
#include "usvrl/nn/gaussian.hpp"
#include "usvrl/sac/sac.hpp"

#include <cmath>

namespace usv::rl {

void squashed_gaussian_sample(const SacSpec& spec, const Matrix& head, const Matrix& noise,
                              SquashedSample& out) {
  const Eigen::Index m = noise.rows(), n = noise.cols();
  const float lo = static_cast<float>(spec.log_std_min);
  const float half_range = 0.5f * static_cast<float>(spec.log_std_max - spec.log_std_min);
  out.log_std.resize(m, n);
  out.action.resize(m, n);
  out.log_prob.resize(n);
  const float constant = 0.5f * static_cast<float>(kLogTwoPi);
  for (Eigen::Index b = 0; b < n; ++b) {
    float log_prob = 0;
    for (Eigen::Index k = 0; k < m; ++k) {
      // CleanRL's bounded log-std: lo + (hi - lo) (tanh(raw) + 1) / 2
      const float log_std = lo + half_range * (std::tanh(head(m + k, b)) + 1.0f);
      const float eps = noise(k, b);
      const float a = std::tanh(head(k, b) + std::exp(log_std) * eps);
      out.log_std(k, b) = log_std;
      out.action(k, b) = a;
      // log N(u; mean, std) with (u - mean) / std = eps, minus log |d env / du|
      log_prob += -0.5f * eps * eps - log_std - constant -
                  std::log(kPolicyActionScale[k] * (1.0f - a * a) + kSquashEpsilon);
    }
    out.log_prob[b] = log_prob;
  }
}

void squashed_gaussian_backward(const SacSpec& spec, const Matrix& head, const Matrix& noise,
                                const SquashedSample& out, const Matrix& action_gradient,
                                float logp_weight, Matrix& head_gradient) {
  const Eigen::Index m = noise.rows(), n = noise.cols();
  const float half_range = 0.5f * static_cast<float>(spec.log_std_max - spec.log_std_min);
  head_gradient.resize(2 * m, n);
  for (Eigen::Index b = 0; b < n; ++b) {
    for (Eigen::Index k = 0; k < m; ++k) {
      const float a = out.action(k, b), eps = noise(k, b);
      const float std = std::exp(out.log_std(k, b));
      const float one_minus = 1.0f - a * a;  // d tanh(u) / du
      const float s = kPolicyActionScale[k];
      // d log pi / du: only the correction depends on u once eps is fixed
      const float dlogp_du = 2.0f * a * s * one_minus / (s * one_minus + kSquashEpsilon);
      const float dloss_du = logp_weight * dlogp_du + action_gradient(k, b) * one_minus;
      // u = mean + std * eps: du/dmean = 1, du/dlog_std = std * eps; log pi has -log_std too
      const float dloss_dlog_std = dloss_du * std * eps - logp_weight;
      const float t = std::tanh(head(m + k, b));
      head_gradient(k, b) = dloss_du;
      head_gradient(m + k, b) = dloss_dlog_std * half_range * (1.0f - t * t);
    }
  }
}

}  // namespace usv::rl

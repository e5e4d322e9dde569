// Returns and advantages: Eq. 9's Monte-Carlo advantage (lambda = 1) or GAE (Schulman et al.
// 2016), with the bootstraps at timeouts and at the buffer cut of Huang et al. 2022, core detail 5.
#include "usvrl/ppo/ppo.hpp"

#include "usv/assert.hpp"

namespace usv::rl {

void compute_returns(const PpoSpec& spec, const Rollout& r, RowVector& returns,
                     RowVector& advantages) {
  const int T = r.steps, W = r.worlds;
  USV_ASSERT(T >= 0 && W >= 0, "compute_returns: negative rollout shape");
  USV_ASSERT(r.terminated.size() == static_cast<std::size_t>(T) * W &&
                 r.truncated.size() == static_cast<std::size_t>(T) * W,
             "compute_returns: episode flags differ from steps x worlds");
  returns.resize(T * W);
  advantages.resize(T * W);
  const float gamma = static_cast<float>(spec.gamma), lambda = static_cast<float>(spec.gae_lambda);
  for (int w = 0; w < W; ++w) {
    float next_value = spec.bootstrap_cut ? r.last_values[w] : 0.0f;
    float running = 0.0f;  // lambda-return advantage accumulator
    // at the cut of the buffer the return either ends (paper) or bootstraps (fixed)
    bool next_is_boundary = !spec.bootstrap_cut;
    for (int t = T - 1; t >= 0; --t) {
      const int i = t * W + w;
      float bootstrap;
      if (r.terminated[i]) {
        bootstrap = 0.0f;
        running = 0.0f;
      } else if (r.truncated[i]) {
        bootstrap = spec.bootstrap_truncation ? r.truncation_values[i] : 0.0f;
        running = 0.0f;
      } else if (next_is_boundary) {
        bootstrap = 0.0f;
        running = 0.0f;
      } else {
        bootstrap = next_value;
      }
      // TD residual, then the lambda-weighted sum: lambda = 1 is the Monte-Carlo return minus V
      const float delta = r.rewards[i] + gamma * bootstrap - r.values[i];
      running = delta + gamma * lambda * running;
      advantages[i] = running;
      returns[i] = running + r.values[i];
      next_value = r.values[i];
      next_is_boundary = false;
    }
  }
}

}  // namespace usv::rl

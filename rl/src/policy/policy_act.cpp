// The deployable actor (docs/policy-format.md): construction from a trained model and the
// fixed-order forward pass (rl/deploy/src/policy_kernel.hpp).
#include "policy_kernel.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/assert.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::rl {
namespace {

// The policy as the shared kernel's plain view (policy_kernel.hpp: one forward pass for rl and
// libusvpolicy, so `usv eval` and a boat act alike to the bit).
kernel::Network network_of(const Policy& p) {
  kernel::Network net;
  net.num_layers = static_cast<int>(p.layers.size());
  for (int l = 0; l < net.num_layers; ++l) {
    const PolicyLayer& layer = p.layers[l];
    net.layers[l] =
        kernel::Layer{layer.weight.data(), layer.bias.data(), static_cast<int>(layer.weight.cols()),
                      static_cast<int>(layer.weight.rows())};
  }
  net.tanh_output = p.spec.output == OutputActivation::kTanh;
  net.normalize = p.normalizer.enabled;
  net.mean = p.normalizer.mean.data();
  net.inv_std = p.normalizer.inv_std.data();
  net.clip = p.normalizer.clip;
  net.obs_dim = p.obs_dim();
  net.action_dim = p.action_dim();
  return net;
}

}  // namespace

Vector Policy::mlp_parameters() const {
  Mlp<float> mlp(spec);
  for (std::size_t l = 0; l < layers.size(); ++l) {
    mlp.weight(static_cast<int>(l)) = layers[l].weight;  // row-major -> column-major
    mlp.bias(static_cast<int>(l)) = layers[l].bias;
  }
  return mlp.parameters();
}

void Policy::mean_action(const float* observations, int n, float* raw_actions, int threads) const {
  USV_ASSERT(n >= 0 && (n == 0 || (observations != nullptr && raw_actions != nullptr)),
             "Policy::mean_action: negative count or null buffer");
  USV_ASSERT(std::all_of(observations, observations + static_cast<std::size_t>(n) * obs_dim(),
                         [](float x) { return std::isfinite(x); }),
             "Policy::mean_action: non-finite observation");
  const kernel::Network net = network_of(*this);
  const int widest = net.widest();
  constexpr int kBlock = kernel::kBlock;
  const int blocks = (n + kBlock - 1) / kBlock;
  // threads only pay off with several blocks each (a parallel region per step costs ~10 us)
  const int team = std::max(1, std::min(threads, blocks / 4));
#pragma omp parallel num_threads(team) if (team > 1)
  {
    std::vector<float> a(static_cast<std::size_t>(widest) * kBlock);
    std::vector<float> b(a.size());
#pragma omp for schedule(static)
    for (int k = 0; k < blocks; ++k) {
      const int first = k * kBlock;
      kernel::forward_block(net, observations + static_cast<std::size_t>(first) * obs_dim(),
                            std::min(kBlock, n - first),
                            raw_actions + static_cast<std::size_t>(first) * action_dim(), a.data(),
                            b.data());
    }
  }
}

void Policy::act(const float* observations, int n, float* env_actions, int threads) const {
  mean_action(observations, n, env_actions, threads);
  const int m = action_dim();
  for (int s = 0; s < n; ++s) {
    for (int k = 0; k < m; ++k) {
      float& v = env_actions[static_cast<std::size_t>(s) * m + k];
      v = action_scale[k] * v + action_offset[k];
    }
  }
}

Policy policy_from_model(const ActorCritic& model, const std::string& scenario_name,
                         const std::string& layout) {
  Policy p;
  p.spec = model.actor.spec();
  for (int l = 0; l < model.actor.layers(); ++l) {
    p.layers.push_back(PolicyLayer{model.actor.weight(l), model.actor.bias(l)});
  }
  const int d = model.actor.inputs(), m = model.actor.outputs();
  p.normalizer.enabled = model.obs_norm.enabled;
  p.normalizer.clip = model.obs_norm.clip;
  if (model.obs_norm.enabled) {
    // the very expression of ObservationNormalizer::apply, so the factors are bitwise its own
    p.normalizer.mean = model.obs_norm.mean.cast<float>();
    p.normalizer.inv_std =
        (model.obs_norm.variance.cast<float>().array() + model.obs_norm.epsilon).rsqrt().matrix();
  } else {
    p.normalizer.mean = Eigen::VectorXf::Zero(d);
    p.normalizer.inv_std = Eigen::VectorXf::Ones(d);
  }
  p.log_std = model.log_std;
  // policy_to_env_action as scale and offset (env_spec.hpp: the same bits)
  p.action_scale = Eigen::VectorXf::Ones(m);
  p.action_offset = Eigen::VectorXf::Zero(m);
  if (m == kActionDim) {
    for (int k = 0; k < m; ++k) {
      p.action_scale[k] = kPolicyActionScale[k];
      p.action_offset[k] = kPolicyActionOffset[k];
    }
  }
  p.scenario = scenario_name;
  p.observation_layout =
      !layout.empty()
          ? layout
          : "d,theta,u,r,lidar[" + std::to_string(d - 4) +
                "]: goal distance, goal bearing, surge speed, yaw rate, then the lidar sector "
                "ranges (docs/environment.md#observation)";
  return p;
}

}  // namespace usv::rl

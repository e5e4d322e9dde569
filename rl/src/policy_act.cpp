// The deployable actor (docs/policy-format.md): construction from a trained model and the
// fixed-order forward pass.
#include "usvrl/policy_file.hpp"

#include "usv/assert.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace usv::rl {
namespace {

// Samples per block. The layer loop runs over a block in lockstep (the engine's lane idea): the
// innermost loop is over samples, so it vectorises without reassociating any sample's sum.
constexpr int kBlock = 16;
// Outputs computed together: four independent accumulator rows hide the add latency.
constexpr int kRows = 4;

// y[o][s] = b[o] + sum_i W[o][i] x[i][s], the sum in increasing i for every sample: the same
// operations, in the same order, as the reference C loop of docs/policy-format.md (compiled,
// like everything here, with -ffp-contract=off).
void affine(const PolicyLayer& layer, const float* x, float* y) {
  const int out = static_cast<int>(layer.weight.rows());
  const int in = static_cast<int>(layer.weight.cols());
  const float* w = layer.weight.data();
  int o = 0;
  for (; o + kRows <= out; o += kRows) {
    float acc[kRows][kBlock];
    for (int r = 0; r < kRows; ++r) std::fill_n(acc[r], kBlock, layer.bias[o + r]);
    for (int i = 0; i < in; ++i) {
      const float* xi = x + i * kBlock;
      for (int r = 0; r < kRows; ++r) {
        const float wr = w[static_cast<std::size_t>(o + r) * in + i];
        for (int s = 0; s < kBlock; ++s) acc[r][s] += wr * xi[s];
      }
    }
    for (int r = 0; r < kRows; ++r) std::copy_n(acc[r], kBlock, y + (o + r) * kBlock);
  }
  for (; o < out; ++o) {
    float acc[kBlock];
    std::fill_n(acc, kBlock, layer.bias[o]);
    for (int i = 0; i < in; ++i) {
      const float wo = w[static_cast<std::size_t>(o) * in + i];
      for (int s = 0; s < kBlock; ++s) acc[s] += wo * x[i * kBlock + s];
    }
    std::copy_n(acc, kBlock, y + o * kBlock);
  }
}

// One block of up to kBlock samples (the rest zero-padded; each sample is independent).
void forward_block(const Policy& p, const float* observations, int count, float* raw,
                   std::vector<float>& a, std::vector<float>& b) {
  const int d = p.obs_dim();
  std::fill(a.begin(), a.end(), 0.0f);
  for (int s = 0; s < count; ++s) {
    const float* o = observations + static_cast<std::size_t>(s) * d;
    for (int i = 0; i < d; ++i) {
      float v = o[i];
      if (p.normalizer.enabled) {
        // ObservationNormalizer::apply: clip((o - mean) * inv_std, -clip, clip)
        v = (v - p.normalizer.mean[i]) * p.normalizer.inv_std[i];
        v = v < -p.normalizer.clip ? -p.normalizer.clip : v;
        v = v > p.normalizer.clip ? p.normalizer.clip : v;
      }
      a[i * kBlock + s] = v;
    }
  }
  const int layers = static_cast<int>(p.layers.size());
  for (int l = 0; l < layers; ++l) {
    affine(p.layers[l], a.data(), b.data());
    const int n = static_cast<int>(p.layers[l].bias.size()) * kBlock;
    if (l + 1 < layers) {
      for (int k = 0; k < n; ++k) b[k] = b[k] > 0.0f ? b[k] : 0.0f;  // ReLU
    } else if (p.spec.output == OutputActivation::kTanh) {
      for (int k = 0; k < n; ++k) b[k] = std::tanh(b[k]);
    }
    std::swap(a, b);
  }
  const int m = p.action_dim();
  for (int s = 0; s < count; ++s) {
    for (int k = 0; k < m; ++k) raw[static_cast<std::size_t>(s) * m + k] = a[k * kBlock + s];
  }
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
  int widest = obs_dim();
  for (const int size : spec.sizes) widest = std::max(widest, size);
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
      forward_block(*this, observations + static_cast<std::size_t>(first) * obs_dim(),
                    std::min(kBlock, n - first),
                    raw_actions + static_cast<std::size_t>(first) * action_dim(), a, b);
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

std::string observation_layout(const ScenarioSpec& scenario) {
  const std::string rings = std::to_string(scenario.lidar.ring_elevations.size());
  const std::string sectors = std::to_string(scenario.lidar.sectors);
  const std::string scaled = scenario.observation.normalize ? "scaled" : "unscaled";
  return "d,theta,u,r,lidar[" + rings + "x" + sectors +
         "]: goal distance, goal bearing (>0 to port), surge speed, yaw rate, then the shortest "
         "range per sector, index 4 + ring * " +
         sectors + " + sector, sector 0 at the starboard edge; " + scaled +
         " per docs/environment.md#observation";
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
  // to_env_action: push = (a0 + 1) / 2 = 0.5 a0 + 0.5 exactly (halving is exact), turn = a1
  p.action_scale = Eigen::VectorXf::Ones(m);
  p.action_offset = Eigen::VectorXf::Zero(m);
  if (m == 2) {
    p.action_scale[0] = 0.5f;
    p.action_offset[0] = 0.5f;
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

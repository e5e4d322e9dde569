#pragma once
// The actor's forward pass (docs/policy-format.md#what-the-policy-computes), written once for
// rl's Policy::act and for libusvpolicy, so the two give the same bits for the same observation.
// Header-only and allocation-free: the caller owns the scratch.

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace usv::kernel {

// Samples per block. The layer loop runs over a block in lockstep (the engine's lane idea): the
// innermost loop is over samples, so it vectorises without reassociating any sample's sum.
inline constexpr int kBlock = 16;
// Outputs computed together: four independent accumulator rows hide the add latency.
inline constexpr int kRows = 4;
// The policy file's bound on affine layers.
inline constexpr int kMaxLayers = 64;

/// One affine layer: weight row-major (out x in), row o holds output o's inputs.
struct Layer {
  const float* weight = nullptr;
  const float* bias = nullptr;
  int in = 0, out = 0;
  /// The transpose (in x out), row i holding input i's weights to every output: forward_one
  /// needs it (vectorised over outputs); forward_block does not.
  const float* weight_t = nullptr;
};

/// The actor as plain pointers into storage someone else owns.
struct Network {
  Layer layers[kMaxLayers];
  int num_layers = 0;
  bool tanh_output = true;  // else linear
  bool normalize = false;   // o' = clip((o - mean) * inv_std, -clip, clip)
  const float* mean = nullptr;
  const float* inv_std = nullptr;
  float clip = 10.0f;
  int obs_dim = 0, action_dim = 0;

  /// The widest activation, input included: each scratch buffer holds widest() * kBlock floats.
  int widest() const {
    int w = obs_dim;
    for (int l = 0; l < num_layers; ++l) w = std::max(w, layers[l].out);
    return w;
  }
};

// y[o][s] = b[o] + sum_i W[o][i] x[i][s], the sum in increasing i for every sample: the same
// operations, in the same order, as the reference C loop of docs/policy-format.md (compiled,
// like everything here, with -ffp-contract=off).
inline void affine(const Layer& layer, const float* x, float* y) {
  const int out = layer.out, in = layer.in;
  const float* w = layer.weight;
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

/// The actor's output a (before the action mapping) for `count` <= kBlock observations
/// [count x obs_dim] into `raw` [count x action_dim]. `a` and `b`: scratch of widest() * kBlock
/// floats each. Each sample is independent of the others (the rest of the block is zero).
inline void forward_block(const Network& p, const float* observations, int count, float* raw,
                          float* a, float* b) {
  const int d = p.obs_dim;
  std::fill_n(a, static_cast<std::size_t>(d) * kBlock, 0.0f);
  for (int s = 0; s < count; ++s) {
    const float* o = observations + static_cast<std::size_t>(s) * d;
    for (int i = 0; i < d; ++i) {
      float v = o[i];
      if (p.normalize) {
        // ObservationNormalizer::apply: clip((o - mean) * inv_std, -clip, clip)
        v = (v - p.mean[i]) * p.inv_std[i];
        v = v < -p.clip ? -p.clip : v;
        v = v > p.clip ? p.clip : v;
      }
      a[i * kBlock + s] = v;
    }
  }
  for (int l = 0; l < p.num_layers; ++l) {
    affine(p.layers[l], a, b);
    const int n = p.layers[l].out * kBlock;
    if (l + 1 < p.num_layers) {
      for (int k = 0; k < n; ++k) b[k] = b[k] > 0.0f ? b[k] : 0.0f;  // ReLU
    } else if (p.tanh_output) {
      for (int k = 0; k < n; ++k) b[k] = std::tanh(b[k]);
    }
    std::swap(a, b);
  }
  const int m = p.action_dim;
  for (int s = 0; s < count; ++s) {
    for (int k = 0; k < m; ++k) raw[static_cast<std::size_t>(s) * m + k] = a[k * kBlock + s];
  }
}

// One observation: the same sums as affine() (from the bias, in increasing i, each output on
// its own), vectorised over the outputs instead of over samples, so it gives forward_block's
// bits at 1/16 of its work for a single observation.
inline void affine_one(const Layer& layer, const float* x, float* y) {
  std::copy_n(layer.bias, layer.out, y);
  for (int i = 0; i < layer.in; ++i) {
    const float xi = x[i];
    const float* w = layer.weight_t + static_cast<std::size_t>(i) * layer.out;
    for (int o = 0; o < layer.out; ++o) y[o] += w[o] * xi;
  }
}

/// forward_block for one observation, bitwise equal to it; needs every layer's weight_t.
/// `a` and `b`: scratch of widest() floats each.
inline void forward_one(const Network& p, const float* observation, float* raw, float* a,
                        float* b) {
  for (int i = 0; i < p.obs_dim; ++i) {
    float v = observation[i];
    if (p.normalize) {
      v = (v - p.mean[i]) * p.inv_std[i];
      v = v < -p.clip ? -p.clip : v;
      v = v > p.clip ? p.clip : v;
    }
    a[i] = v;
  }
  for (int l = 0; l < p.num_layers; ++l) {
    affine_one(p.layers[l], a, b);
    const int n = p.layers[l].out;
    if (l + 1 < p.num_layers) {
      for (int k = 0; k < n; ++k) b[k] = b[k] > 0.0f ? b[k] : 0.0f;
    } else if (p.tanh_output) {
      for (int k = 0; k < n; ++k) b[k] = std::tanh(b[k]);
    }
    std::swap(a, b);
  }
  std::copy_n(a, p.action_dim, raw);
}

}  // namespace usv::kernel

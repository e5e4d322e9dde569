#pragma once
// The actor's forward pass (docs/policy-format.md#what-the-policy-computes), written once for
// rl's Policy::act and for libusvpolicy, so the two give the same bits for the same observation.
// Header-only and allocation-free: the caller owns the scratch.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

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
  /// The weights as forward_one reads them (pack_one's layout: in x out floats); forward_block
  /// does not need them.
  const float* packed = nullptr;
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

// Outputs one pass of affine_one keeps in registers over all inputs (8 AVX-512 vectors).
inline constexpr int kOneTile = 128;
// Rows of a tile fetched ahead of the one being summed.
inline constexpr int kPrefetchRows = 8;

// The output tiles of forward_one, in order: 128 wide, then 16 wide, then the last outputs
// together. `visit(first, width)` for each.
template <class Visit>
inline void for_each_tile(int out, Visit&& visit) {
  int o = 0;
  for (; o + kOneTile <= out; o += kOneTile) visit(o, kOneTile);
  for (; o + 16 <= out; o += 16) visit(o, 16);
  if (o < out) visit(o, out - o);
}

/// Writes `layer`'s weights [in x out floats] into `packed` tile by tile: the tile of outputs
/// [first, first + width) as `in` rows of `width` floats from packed + first * in, so each
/// tile of affine_one streams one contiguous block.
inline void pack_one(const Layer& layer, float* packed) {
  for_each_tile(layer.out, [&](int first, int width) {
    float* tile = packed + static_cast<std::size_t>(first) * layer.in;
    for (int i = 0; i < layer.in; ++i) {
      for (int o = 0; o < width; ++o) {
        tile[static_cast<std::size_t>(i) * width + o] =
            layer.weight[static_cast<std::size_t>(first + o) * layer.in + i];
      }
    }
  });
}

// y[o] over the tile [first, first + Width): its partial sums stay in registers over every
// input, so each weight is loaded once, in order, and y is written once; rows a few ahead are
// fetched into L1 while these are summed (the weights live in L2 between actions).
template <int Width>
inline void affine_tile(const Layer& layer, const float* x, int first, float* y) {
  float acc[Width];
  std::copy_n(layer.bias + first, Width, acc);
  const float* w = layer.packed + static_cast<std::size_t>(first) * layer.in;
  for (int i = 0; i < layer.in; ++i) {
    const float xi = x[i];
    const float* wi = w + static_cast<std::size_t>(i) * Width;
    // an address past the last row is fetched harmlessly; computed as an integer, since a
    // pointer past the array's end is undefined
    const std::uintptr_t next =
        reinterpret_cast<std::uintptr_t>(wi) + sizeof(float) * kPrefetchRows * Width;
    for (int o = 0; o < Width; o += 16) {  // one 64-byte line per 16 floats
      __builtin_prefetch(reinterpret_cast<const void*>(next + sizeof(float) * o));
    }
    for (int o = 0; o < Width; ++o) acc[o] += wi[o] * xi;
  }
  std::copy_n(acc, Width, y + first);
}

// One observation: the same sums as affine() (from the bias, in increasing i, each output on
// its own), vectorised over the outputs instead of over samples, so it gives forward_block's
// bits at 1/16 of its work for a single observation.
inline void affine_one(const Layer& layer, const float* x, float* y) {
  for_each_tile(layer.out, [&](int first, int width) {
    switch (width) {  // every width for_each_tile makes, each a fixed-size kernel
      // clang-format off
#define USV_TILE(n) case n: return affine_tile<n>(layer, x, first, y);
      USV_TILE(kOneTile)
      USV_TILE(1) USV_TILE(2) USV_TILE(3) USV_TILE(4) USV_TILE(5) USV_TILE(6) USV_TILE(7)
      USV_TILE(8) USV_TILE(9) USV_TILE(10) USV_TILE(11) USV_TILE(12) USV_TILE(13) USV_TILE(14)
      USV_TILE(15) USV_TILE(16)
#undef USV_TILE
      // clang-format on
    }
  });
}

/// forward_block for one observation, bitwise equal to it; needs every layer's `packed`.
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

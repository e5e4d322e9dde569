// Tests rl/deploy/src/policy_kernel.hpp: forward_one on its packed weights gives forward_block's
// bits for every tile shape the packing makes (128-wide tiles, 16-wide ones, the last outputs
// together), and pack_one places every weight where affine_one reads it.
#include "policy_kernel.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

namespace usv::kernel {
namespace {

// A network of the given widths {obs_dim, hidden..., action_dim} with random weights, owning
// its storage.
struct RandomNetwork {
  std::vector<std::vector<float>> weights, biases, packed;
  std::vector<float> mean, inv_std;
  Network net;

  RandomNetwork(const std::vector<int>& widths, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    const int layers = static_cast<int>(widths.size()) - 1;
    weights.resize(layers), biases.resize(layers), packed.resize(layers);
    net.num_layers = layers;
    net.obs_dim = widths.front(), net.action_dim = widths.back();
    for (int l = 0; l < layers; ++l) {
      const int in = widths[l], out = widths[l + 1];
      weights[l].resize(static_cast<std::size_t>(in) * out);
      biases[l].resize(out);
      for (float& w : weights[l]) w = normal(rng) / std::sqrt(float(in));
      for (float& b : biases[l]) b = 0.1f * normal(rng);
      Layer& layer = net.layers[l];
      layer.weight = weights[l].data(), layer.bias = biases[l].data();
      layer.in = in, layer.out = out;
      packed[l].resize(weights[l].size());
      pack_one(layer, packed[l].data());
      layer.packed = packed[l].data();
    }
    mean.assign(net.obs_dim, 0.2f), inv_std.assign(net.obs_dim, 1.5f);
    net.normalize = true, net.mean = mean.data(), net.inv_std = inv_std.data();
  }
};

TEST(PolicyKernel, ForwardOneIsForwardBlockBitwiseForEveryTileShape) {
  std::vector<std::vector<int>> shapes = {
      {94, 512, 256, 2}, {5, 16, 1}, {3, 128, 129, 15}, {7, 17, 130, 33}, {1, 1}};
  for (int tail = 3; tail <= 14; ++tail) shapes.push_back({6, 144 + tail, tail});
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const RandomNetwork r(shapes[k], 11u + static_cast<unsigned>(k));
    const Network& net = r.net;
    std::mt19937 rng(3);
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::vector<float> obs(static_cast<std::size_t>(kBlock) * net.obs_dim);
    for (float& o : obs) o = normal(rng);
    std::vector<float> block_out(static_cast<std::size_t>(kBlock) * net.action_dim);
    std::vector<float> a(static_cast<std::size_t>(net.widest()) * kBlock), b(a.size());
    forward_block(net, obs.data(), kBlock, block_out.data(), a.data(), b.data());
    float spread = 0;
    for (int s = 0; s < kBlock; ++s) {
      std::vector<float> one(net.action_dim);
      forward_one(net, obs.data() + static_cast<std::size_t>(s) * net.obs_dim, one.data(), a.data(),
                  b.data());
      EXPECT_EQ(
          std::memcmp(one.data(), block_out.data() + static_cast<std::size_t>(s) * net.action_dim,
                      one.size() * sizeof(float)),
          0)
          << "shape " << k << ", observation " << s;
      for (const float v : one) spread = std::max(spread, std::fabs(v));
    }
    EXPECT_GT(spread, 0.05f) << "shape " << k;  // the outputs are not all zero
  }
}

}  // namespace
}  // namespace usv::kernel

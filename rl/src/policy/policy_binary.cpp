// The binary policy file "USVPOL1\0" (docs/policy-format.md): header, normaliser, action
// mapping, texts, row-major layers, FNV-1a checksum; every float stays 4-byte aligned.
#include "io/binary_io.hpp"
#include "policy/policy_codec.hpp"
#include "policy_image.hpp"

#include "usv/error.hpp"

#include <cstring>
#include <stdexcept>

namespace usv::rl::policy_codec {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "policy files are little-endian and written by memcpy");

using binary::fnv1a;
using binary::put;
using binary::put_array;
using binary::put_padded_string;

void put_contract(std::string& out, const ObservationContract& c) {
  put(out, static_cast<std::uint32_t>(c.present ? 1 : 0));
  if (!c.present) return;
  put(out, static_cast<std::uint32_t>(c.ring_elevations.size()));
  put(out, static_cast<std::uint32_t>(c.sectors));
  put(out, static_cast<std::uint32_t>(c.beams));
  for (const double v : {c.fan, c.beam_spacing, c.max_range, c.mount_height, c.action_period}) {
    put(out, v);
  }
  put_array(out, c.ring_elevations.data(), c.ring_elevations.size());
  put_array(out, c.ring_reach.data(), c.ring_reach.size());
  for (const float v : {c.scale.goal_distance, c.scale.goal_bearing, c.scale.surge,
                        c.scale.yaw_rate, c.scale.range}) {
    put(out, v);
  }
  if (c.target_count == 0) return;  // version 2
  put(out, static_cast<std::uint32_t>(c.target_count));
  put(out, c.target_range);
  put(out, c.target_tcpa_horizon);
  for (const float v : {c.target_scale.range, c.target_scale.velocity, c.target_scale.time}) {
    put(out, v);
  }
}

// The contract as the reader holds it, in the stored doubles (deploy::Contract's floats are what
// observing rounds them to).
ObservationContract contract_of(const deploy::Contract& c) {
  ObservationContract out;
  if (!c.present) return out;
  out.present = true;
  out.ring_elevations = c.elevation;
  out.sectors = c.sectors;
  out.beams = c.beams;
  out.fan = c.fan;
  out.beam_spacing = c.beam_spacing;
  out.max_range = c.range;
  out.mount_height = c.mount;
  out.action_period = c.action_period;
  out.ring_reach = c.reach;
  out.scale = ObservationScale{c.scale[0], c.scale[1], c.scale[2], c.scale[3], c.scale[4]};
  out.target_count = c.targets;
  out.target_range = c.target_range;
  out.target_tcpa_horizon = c.tcpa_horizon;
  out.target_scale = TargetScale{c.target_scale[0], c.target_scale[1], c.target_scale[2]};
  return out;
}

Eigen::VectorXf vector_of(const float* v, int n) { return Eigen::Map<const Eigen::VectorXf>(v, n); }

}  // namespace

std::string to_binary(const Policy& p) {
  std::string out(kMagic, sizeof kMagic);
  put(out, version_of(p));
  put(out, static_cast<std::uint32_t>(p.obs_dim()));
  put(out, static_cast<std::uint32_t>(p.action_dim()));
  put(out, static_cast<std::uint32_t>(p.layers.size()));
  for (const int size : p.spec.sizes) put(out, static_cast<std::uint32_t>(size));
  for (std::size_t l = 0; l < p.layers.size(); ++l) put(out, activation_of(p, l));
  put(out, static_cast<std::uint32_t>(p.normalizer.enabled ? 1 : 0));
  put(out, p.normalizer.clip);
  put_array(out, p.normalizer.mean.data(), static_cast<std::size_t>(p.normalizer.mean.size()));
  put_array(out, p.normalizer.inv_std.data(),
            static_cast<std::size_t>(p.normalizer.inv_std.size()));
  put_array(out, p.log_std.data(), static_cast<std::size_t>(p.log_std.size()));
  put_array(out, p.action_scale.data(), static_cast<std::size_t>(p.action_scale.size()));
  put_array(out, p.action_offset.data(), static_cast<std::size_t>(p.action_offset.size()));
  put_padded_string(out, p.scenario);
  put_padded_string(out, p.observation_layout);
  for (const PolicyLayer& layer : p.layers) {
    put_array(out, layer.weight.data(),
              static_cast<std::size_t>(layer.weight.size()));  // row-major storage
    put_array(out, layer.bias.data(), static_cast<std::size_t>(layer.bias.size()));
  }
  put_contract(out, p.contract);
  put(out, fnv1a(out, out.size()));
  return out;
}

// The one reader (rl/deploy/src/policy_image.cpp) reads and checks the file; this copies what
// it holds into a Policy.
Policy from_binary(const std::string& bytes, const std::string& source) {
  deploy::Image image;
  try {
    image = deploy::load_image(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(),
                               source);
  } catch (const InputError&) {
    throw;
  } catch (const std::runtime_error& error) {
    throw InputError(error.what());
  }
  const kernel::Network& net = image.net;
  Policy p;
  p.spec.sizes.push_back(net.obs_dim);
  for (int l = 0; l < net.num_layers; ++l) p.spec.sizes.push_back(net.layers[l].out);
  p.spec.output = net.tanh_output ? OutputActivation::kTanh : OutputActivation::kLinear;
  p.normalizer.enabled = net.normalize;
  p.normalizer.clip = net.clip;
  p.normalizer.mean = vector_of(net.mean, net.obs_dim);
  p.normalizer.inv_std = vector_of(net.inv_std, net.obs_dim);
  p.log_std = vector_of(image.log_std, net.action_dim);
  p.action_scale = vector_of(image.action_scale, net.action_dim);
  p.action_offset = vector_of(image.action_offset, net.action_dim);
  p.scenario = image.scenario;
  p.observation_layout = image.layout;
  for (int l = 0; l < net.num_layers; ++l) {
    const kernel::Layer& layer = net.layers[l];
    PolicyLayer copy;
    copy.weight =
        Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            layer.weight, layer.out, layer.in);
    copy.bias = vector_of(layer.bias, layer.out);
    p.layers.push_back(std::move(copy));
  }
  p.contract = contract_of(image.contract);
  return p;
}

}  // namespace usv::rl::policy_codec

// The binary policy file "USVPOL1\0" (docs/policy-format.md): header, normaliser, action
// mapping, texts, row-major layers, FNV-1a checksum; every float stays 4-byte aligned.
#include "io/binary_io.hpp"
#include "policy/policy_codec.hpp"

#include "usv/error.hpp"

#include <cstring>

namespace usv::rl::policy_codec {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "policy files are little-endian and written by memcpy");

using binary::fnv1a;
using binary::put;
using binary::put_array;
using binary::put_padded_string;
using binary::Reader;

// Checked before the vector is allocated, so a corrupted count cannot ask for gigabytes.
Eigen::VectorXf floats(Reader& r, std::size_t count, const std::string& field) {
  r.check(count, 4, field);
  Eigen::VectorXf v(static_cast<Eigen::Index>(count));
  r.get_array(v.data(), count, field);
  return v;
}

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
}

ObservationContract get_contract(Reader& r, const std::string& source) {
  ObservationContract c;
  const auto present = r.get<std::uint32_t>("contract.present");
  if (present > 1) {
    throw InputError(source + ": contract.present: " + std::to_string(present) +
                     " (must be 0 or 1)");
  }
  if (present == 0) return c;
  c.present = true;
  const auto rings = r.get<std::uint32_t>("contract.num_rings");
  if (rings < 1 || rings > kMaxLayers) {
    throw InputError(source + ": contract.num_rings: " + std::to_string(rings) + " out of [1, 64]");
  }
  c.sectors = static_cast<int>(r.get<std::uint32_t>("contract.sectors"));
  c.beams = static_cast<int>(r.get<std::uint32_t>("contract.beams"));
  c.fan = r.get<double>("contract.fan");
  c.beam_spacing = r.get<double>("contract.beam_spacing");
  c.max_range = r.get<double>("contract.max_range");
  c.mount_height = r.get<double>("contract.mount_height");
  c.action_period = r.get<double>("contract.action_period");
  r.get_array(c.ring_elevations, rings, "contract.ring_elevations");
  r.get_array(c.ring_reach, rings, "contract.ring_reach");
  c.scale.goal_distance = r.get<float>("contract.scale");
  c.scale.goal_bearing = r.get<float>("contract.scale");
  c.scale.surge = r.get<float>("contract.scale");
  c.scale.yaw_rate = r.get<float>("contract.scale");
  c.scale.range = r.get<float>("contract.scale");
  return c;
}

}  // namespace

std::string to_binary(const Policy& p) {
  std::string out(kMagic, sizeof kMagic);
  put(out, kVersion);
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

Policy from_binary(const std::string& bytes, const std::string& source) {
  Reader r(bytes, bytes.size(), source);
  r.get<std::uint64_t>("magic");  // checked by the caller
  const auto version = r.get<std::uint32_t>("version");
  if (version != 1 && version != kVersion) throw InputError(unsupported_version(source, version));
  const auto obs_dim = r.get<std::uint32_t>("obs_dim");
  const auto action_dim = r.get<std::uint32_t>("action_dim");
  const auto layers = r.get<std::uint32_t>("num_layers");
  if (obs_dim < 1 || obs_dim > kMaxSize) {
    throw InputError(source + ": obs_dim: " + std::to_string(obs_dim) + " out of [1, 100000]");
  }
  if (action_dim < 1 || action_dim > kMaxSize) {
    throw InputError(source + ": action_dim: " + std::to_string(action_dim) +
                     " out of [1, 100000]");
  }
  if (layers < 1 || layers > kMaxLayers) {
    throw InputError(source + ": num_layers: " + std::to_string(layers) + " out of [1, 64]");
  }
  Policy p;
  for (std::uint32_t l = 0; l <= layers; ++l) {
    const auto size = r.get<std::uint32_t>("sizes[" + std::to_string(l) + "]");
    if (size < 1 || size > kMaxSize) {
      throw InputError(source + ": sizes[" + std::to_string(l) + "]: " + std::to_string(size) +
                       " out of [1, 100000]");
    }
    p.spec.sizes.push_back(static_cast<int>(size));
  }
  if (p.spec.sizes.front() != static_cast<int>(obs_dim) ||
      p.spec.sizes.back() != static_cast<int>(action_dim)) {
    throw InputError(source + ": sizes: the first must be obs_dim and the last action_dim");
  }
  for (std::uint32_t l = 0; l < layers; ++l) {
    const std::string field = "activations[" + std::to_string(l) + "]";
    const auto code = r.get<std::uint32_t>(field);
    const bool last = l + 1 == layers;
    if (!last && code != kRelu) {
      throw InputError(source + ": " + field + ": " + std::to_string(code) + " (" +
                       activation_name(code) + "): hidden layers must be ReLU (1)");
    }
    if (last && code != kTanh && code != kLinear) {
      throw InputError(source + ": " + field + ": " + std::to_string(code) + " (" +
                       activation_name(code) + "): the output must be tanh (2) or linear (0)");
    }
    if (last) p.spec.output = code == kTanh ? OutputActivation::kTanh : OutputActivation::kLinear;
  }
  const auto enabled = r.get<std::uint32_t>("normalizer.enabled");
  if (enabled > 1) {
    throw InputError(source + ": normalizer.enabled: " + std::to_string(enabled) +
                     " (must be 0 or 1)");
  }
  p.normalizer.enabled = enabled == 1;
  p.normalizer.clip = r.get<float>("normalizer.clip");
  p.normalizer.mean = floats(r, obs_dim, "normalizer.mean");
  p.normalizer.inv_std = floats(r, obs_dim, "normalizer.inv_std");
  p.log_std = floats(r, action_dim, "log_std");
  p.action_scale = floats(r, action_dim, "action_scale");
  p.action_offset = floats(r, action_dim, "action_offset");
  p.scenario = r.get_padded_string("scenario", kMaxText);
  p.observation_layout = r.get_padded_string("observation_layout", kMaxText);
  for (std::uint32_t l = 0; l < layers; ++l) {
    const std::string field = "layers[" + std::to_string(l) + "]";
    const int out = p.spec.sizes[l + 1], in = p.spec.sizes[l];
    PolicyLayer layer;
    const Eigen::VectorXf w = floats(r, static_cast<std::size_t>(out) * in, field + ".weight");
    layer.weight =
        Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            w.data(), out, in);
    layer.bias = floats(r, static_cast<std::size_t>(out), field + ".bias");
    p.layers.push_back(std::move(layer));
  }
  if (version >= 2) p.contract = get_contract(r, source);
  const std::size_t body = r.offset();
  r.get<std::uint64_t>("checksum");
  if (r.remaining() != 0) {
    throw InputError(source + ": " + std::to_string(r.remaining()) +
                     " trailing bytes after the checksum (file is " + std::to_string(bytes.size()) +
                     " bytes, the header describes " + std::to_string(body + 8) + ")");
  }
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, 8);
  if (stored != fnv1a(bytes, body)) {
    throw InputError(source + ": checksum: mismatch (the file is corrupted)");
  }
  return p;
}

}  // namespace usv::rl::policy_codec

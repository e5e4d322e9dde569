// Policy files (docs/policy-format.md): validation, atomic saving in the form the path asks
// for and whole-or-nothing loading of either form (policy_codec.hpp).
#include "usvrl/policy/policy_file.hpp"

#include "io/binary_io.hpp"
#include "policy/policy_codec.hpp"
#include "policy_image.hpp"

#include "usv/env_spec.hpp"
#include "usv/error.hpp"
#include "usv/files.hpp"

#include <cmath>
#include <cstring>
#include <vector>

namespace usv::rl {
namespace {

using namespace policy_codec;

void require_finite(const float* v, Eigen::Index n, const std::string& where) {
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) {
      throw InputError(where + ": non-finite value at index " + std::to_string(i));
    }
  }
}

void require_size(Eigen::Index actual, int expected, const std::string& where) {
  if (actual != expected) {
    throw InputError(where + ": " + std::to_string(actual) + " values, expected " +
                     std::to_string(expected));
  }
}

void validate_contract(const ObservationContract& c, int obs_dim, const std::string& source) {
  const std::string where = source + ": contract.";
  const int rings = static_cast<int>(c.ring_elevations.size());
  if (rings < 1 || rings > static_cast<int>(kMaxLayers)) {
    throw InputError(where + "num_rings: " + std::to_string(rings) + " out of [1, 64]");
  }
  if (c.sectors < 1 || c.beams < c.sectors || c.beams > static_cast<int>(kMaxSize)) {
    throw InputError(where + "sectors/beams: " + std::to_string(c.sectors) + " sectors of " +
                     std::to_string(c.beams) + " beams (needs 1 <= sectors <= beams <= 100000)");
  }
  // a traffic policy's target channel follows the lidar (docs/traffic.md#target-channel); the
  // channel's own settings are the scenario's, not the file's
  const int channel = obs_dim - (kObsLidar + rings * c.sectors);
  if (channel < 0 || channel % kTargetFeatures != 0) {
    throw InputError(where + "sectors: " + std::to_string(rings) + " x " +
                     std::to_string(c.sectors) + " lidar features and whole targets of " +
                     std::to_string(kTargetFeatures) + " entries do not make obs_dim " +
                     std::to_string(obs_dim));
  }
  for (const auto& [v, name] :
       {std::pair{c.fan, "fan"}, std::pair{c.beam_spacing, "beam_spacing"},
        std::pair{c.max_range, "max_range"}, std::pair{c.mount_height, "mount_height"},
        std::pair{c.action_period, "action_period"}}) {
    if (!std::isfinite(v) || !(v > 0)) throw InputError(where + name + ": must be positive");
  }
  // the reader's lidar rules (policy_image.cpp)
  if (c.fan < deploy::kMinFan || c.fan > deploy::kMaxFan) {
    throw InputError(where + "fan: must be within [6, 360] degrees");
  }
  if (std::round(c.fan / c.beam_spacing) != c.beams) {
    throw InputError(where + "beam_spacing: round(fan / beam_spacing) must be beams (" +
                     std::to_string(c.beams) + ")");
  }
  for (const double e : c.ring_elevations) {
    if (!std::isfinite(e) || std::fabs(e) >= 1.5) {  // the reader's bound
      throw InputError(where + "ring_elevations: must be finite and within (-1.5, 1.5) rad");
    }
  }
  require_size(static_cast<Eigen::Index>(c.ring_reach.size()), rings, where + "ring_reach");
  for (const float r : c.ring_reach) {
    if (!std::isfinite(r) || !(r > 0)) throw InputError(where + "ring_reach: must be positive");
  }
  for (const float v : {c.scale.goal_distance, c.scale.goal_bearing, c.scale.surge,
                        c.scale.yaw_rate, c.scale.range}) {
    if (!std::isfinite(v) || !(v > 0)) throw InputError(where + "scale: must be positive");
  }
  if (c.target_count == 0) return;
  if (c.target_count * kTargetFeatures != channel) {
    throw InputError(where + "targets.count: " + std::to_string(c.target_count) +
                     " targets, but obs_dim leaves " + std::to_string(channel) +
                     " entries after the lidar");
  }
  for (const double v : {c.target_range, c.target_tcpa_horizon}) {
    if (!std::isfinite(v) || !(v > 0)) throw InputError(where + "targets: must be positive");
  }
  for (const float v : {c.target_scale.range, c.target_scale.velocity, c.target_scale.time}) {
    if (!std::isfinite(v) || !(v > 0)) throw InputError(where + "targets.scale: must be positive");
  }
}

// The reader's last rule (policy_image.cpp): the action of a zero observation is finite.
void require_finite_zero_action(const Policy& p, const std::string& source) {
  const std::vector<float> zero(static_cast<std::size_t>(p.obs_dim()), 0.0f);
  float action[kActionDim];
  p.act(zero.data(), 1, action);
  for (const float a : action) {
    if (!std::isfinite(a)) {
      throw InputError(source +
                       ": layers: the action of a zero observation is not finite (the forward "
                       "pass overflows)");
    }
  }
}

}  // namespace

void validate_policy(const Policy& p, const std::string& source) {
  const auto& sizes = p.spec.sizes;
  if (sizes.size() < 2 || sizes.size() > kMaxLayers + 1) {
    throw InputError(source + ": sizes: needs 2 to 65 layer sizes");
  }
  for (std::size_t l = 0; l < sizes.size(); ++l) {
    if (sizes[l] < 1 || sizes[l] > static_cast<int>(kMaxSize)) {
      throw InputError(source + ": sizes[" + std::to_string(l) + "]: out of [1, 100000]");
    }
  }
  if (p.action_dim() != kActionDim) {
    throw InputError(source + ": action_dim: " + std::to_string(p.action_dim()) +
                     " (the environment takes " + std::to_string(kActionDim) + ": push, turn)");
  }
  if (p.layers.size() + 1 != sizes.size()) {
    throw InputError(source + ": layers: " + std::to_string(p.layers.size()) + " layers for " +
                     std::to_string(sizes.size()) + " sizes");
  }
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    const std::string where = source + ": layers[" + std::to_string(l) + "]";
    const PolicyLayer& layer = p.layers[l];
    if (layer.weight.rows() != sizes[l + 1] || layer.weight.cols() != sizes[l]) {
      throw InputError(where + ".weight: shape " + std::to_string(layer.weight.rows()) + " x " +
                       std::to_string(layer.weight.cols()) + ", expected " +
                       std::to_string(sizes[l + 1]) + " x " + std::to_string(sizes[l]));
    }
    require_size(layer.bias.size(), sizes[l + 1], where + ".bias");
    require_finite(layer.weight.data(), layer.weight.size(), where + ".weight");
    require_finite(layer.bias.data(), layer.bias.size(), where + ".bias");
  }
  const PolicyNormalizer& n = p.normalizer;
  require_size(n.mean.size(), p.obs_dim(), source + ": normalizer.mean");
  require_size(n.inv_std.size(), p.obs_dim(), source + ": normalizer.inv_std");
  require_finite(n.mean.data(), n.mean.size(), source + ": normalizer.mean");
  require_finite(n.inv_std.data(), n.inv_std.size(), source + ": normalizer.inv_std");
  for (Eigen::Index i = 0; i < n.inv_std.size(); ++i) {
    if (!(n.inv_std[i] > 0)) {
      throw InputError(source + ": normalizer.inv_std: value at index " + std::to_string(i) +
                       " must be positive");
    }
  }
  if (!std::isfinite(n.clip) || !(n.clip > 0)) {
    throw InputError(source + ": normalizer.clip: must be finite and positive");
  }
  for (const auto& [vector, name] :
       {std::pair{&p.log_std, "log_std"}, std::pair{&p.action_scale, "action_scale"},
        std::pair{&p.action_offset, "action_offset"}}) {
    require_size(vector->size(), p.action_dim(), source + ": " + name);
    require_finite(vector->data(), vector->size(), source + ": " + name);
  }
  // the reader's action mapping rule (policy_image.cpp): [-1, 1] onto the env's range
  for (int k = 0; k < p.action_dim(); ++k) {
    const double scale = std::fabs(p.action_scale[k]), offset = p.action_offset[k];
    if (!(offset - scale >= kActionLow[k] && offset + scale <= kActionHigh[k])) {
      throw InputError(source + ": action_scale: action " + std::to_string(k) +
                       ": scale and offset map [-1, 1] beyond the environment's range "
                       "(push [0, 1], turn [-1, 1])");
    }
  }
  if (p.scenario.size() > kMaxText || p.observation_layout.size() > kMaxText) {
    throw InputError(source + ": scenario/observation_layout: longer than 65536 bytes");
  }
  if (p.contract.present) validate_contract(p.contract, p.obs_dim(), source);
  require_finite_zero_action(p, source);
}

void save_policy(const Policy& policy, const std::string& path) {
  validate_policy(policy, path);
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  write_file_atomic(path, json ? to_json(policy) : to_binary(policy));
}

namespace {

void require_obs_dim(const Policy& p, int expected, const std::string& path) {
  if (p.obs_dim() == expected) return;
  throw InputError(path + ": obs_dim: " + std::to_string(p.obs_dim()) +
                   " does not match the scenario's observation size " + std::to_string(expected));
}

}  // namespace

Policy load_policy(const std::string& path, int expected_obs_dim) {
  const std::string bytes = binary::read_file_bytes(path);
  const std::size_t start = bytes.find_first_not_of(" \t\r\n");
  Policy p;
  if (bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, sizeof kMagic) == 0) {
    p = from_binary(bytes, path);
  } else if (start != std::string::npos && bytes[start] == '{') {
    p = from_json(bytes, path);
  } else {
    throw InputError(path + ": magic: not a policy file (expected \"USVPOL1\\0\" or JSON)");
  }
  validate_policy(p, path);
  if (expected_obs_dim > 0) require_obs_dim(p, expected_obs_dim, path);
  return p;
}

Policy load_policy_for(const std::string& path, ScenarioSpec& scenario) {
  Policy p = load_policy(path);
  adopt_policy_lidar(p, scenario);
  require_obs_dim(p, describe(scenario).obs_dim, path);
  return p;
}

}  // namespace usv::rl

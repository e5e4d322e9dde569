// Policy files (docs/policy-format.md): validation, atomic saving in the form the path asks
// for and whole-or-nothing loading of either form (policy_codec.hpp).
#include "usvrl/policy/policy_file.hpp"

#include "io/binary_io.hpp"
#include "policy/policy_codec.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <cmath>
#include <cstring>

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
  if (p.scenario.size() > kMaxText || p.observation_layout.size() > kMaxText) {
    throw InputError(source + ": scenario/observation_layout: longer than 65536 bytes");
  }
}

void save_policy(const Policy& policy, const std::string& path) {
  validate_policy(policy, path);
  const bool json = path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
  write_file_atomic(path, json ? to_json(policy) : to_binary(policy));
}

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
  if (expected_obs_dim > 0 && p.obs_dim() != expected_obs_dim) {
    throw InputError(path + ": obs_dim: " + std::to_string(p.obs_dim()) +
                     " does not match the scenario's observation size " +
                     std::to_string(expected_obs_dim));
  }
  return p;
}

}  // namespace usv::rl

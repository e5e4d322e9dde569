// The JSON twin of a policy file (docs/policy-format.md): the same fields by name, layers as
// rows of weights; floats print with round-trip precision.
#include "io/json_io.hpp"
#include "policy/policy_codec.hpp"

#include "usv/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <vector>

namespace usv::rl::policy_codec {
namespace {

nlohmann::json floats_json(const Eigen::VectorXf& v) {
  return std::vector<float>(v.data(), v.data() + v.size());
}

// Reads fields by name, remembering the one being read for the messages.
class FieldReader {
 public:
  explicit FieldReader(const std::string& source) : source_(source) {}
  const nlohmann::json& field(const nlohmann::json& object, const std::string& key,
                              const std::string& prefix) {
    path_ = prefix + key;
    if (!object.is_object() || !object.contains(key)) {
      throw InputError(source_ + ": " + path_ + ": missing");
    }
    return object.at(key);
  }
  // an integer field, never truncated, wrapped or converted from a double (json_io.hpp)
  template <class T>
  T integer(const nlohmann::json& object, const std::string& key, const std::string& prefix,
            T low = std::numeric_limits<T>::min(), T high = std::numeric_limits<T>::max()) {
    const nlohmann::json& value = field(object, key, prefix);
    return json_integer<T>(value, source_, path_, low, high);
  }
  Eigen::VectorXf floats(const nlohmann::json& object, const std::string& key,
                         const std::string& prefix) {
    const auto v = field(object, key, prefix).get<std::vector<float>>();
    return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(v.data(), v.size()));
  }
  // "SOURCE: FIELD: why", naming the field read last
  InputError error(const std::string& why) const {
    return InputError(source_ + ": " + path_ + ": " + why);
  }
  const std::string& source() const { return source_; }

 private:
  const std::string& source_;
  std::string path_;
};

void read_contract(FieldReader& in, const nlohmann::json& root, ObservationContract& c) {
  const nlohmann::json& jc = in.field(root, "observation_contract", "");
  const std::string prefix = "observation_contract.";
  c.present = true;
  c.ring_elevations = in.field(jc, "ring_elevations", prefix).get<std::vector<double>>();
  c.sectors = in.integer<int>(jc, "sectors", prefix);
  c.beams = in.integer<int>(jc, "beams", prefix);
  c.fan = in.field(jc, "fan", prefix).get<double>();
  c.beam_spacing = in.field(jc, "beam_spacing", prefix).get<double>();
  c.max_range = in.field(jc, "max_range", prefix).get<double>();
  c.mount_height = in.field(jc, "mount_height", prefix).get<double>();
  c.action_period = in.field(jc, "action_period", prefix).get<double>();
  c.ring_reach = in.field(jc, "ring_reach", prefix).get<std::vector<float>>();
  const auto scale = in.field(jc, "scale", prefix).get<std::vector<float>>();
  if (scale.size() != 5) throw in.error("needs 5 values");
  c.scale = ObservationScale{scale[0], scale[1], scale[2], scale[3], scale[4]};
  if (!jc.contains("targets")) return;
  const nlohmann::json& jt = in.field(jc, "targets", prefix);
  const std::string at = prefix + "targets.";
  c.target_count = in.integer<int>(jt, "count", at);
  c.target_range = in.field(jt, "range", at).get<double>();
  c.target_tcpa_horizon = in.field(jt, "tcpa_horizon", at).get<double>();
  const auto ts = in.field(jt, "scale", at).get<std::vector<float>>();
  if (ts.size() != 3) throw in.error("needs 3 values");
  c.target_scale = TargetScale{ts[0], ts[1], ts[2]};
}

// Layer l of `layers`, chained to the sizes so far (p.spec.sizes), the output's activation on
// the last one.
void read_layer(FieldReader& in, const nlohmann::json& layers, std::size_t l, Policy& p) {
  const std::string& source = in.source();
  const std::string prefix = "layers[" + std::to_string(l) + "].";
  const nlohmann::json& jl = layers[l];
  const int in_size = in.integer<int>(jl, "in", prefix);
  const int out = in.integer<int>(jl, "out", prefix);
  if (in_size != p.spec.sizes.back() || out < 1 || out > static_cast<int>(kMaxSize)) {
    throw InputError(source + ": " + prefix + "in/out: " + std::to_string(in_size) + " -> " +
                     std::to_string(out) + " does not chain with the previous layer");
  }
  p.spec.sizes.push_back(out);
  const std::string activation = in.field(jl, "activation", prefix).get<std::string>();
  const bool last = l + 1 == layers.size();
  if ((!last && activation != "relu") || (last && activation != "tanh" && activation != "linear")) {
    throw InputError(
        source + ": " + prefix + "activation: '" + activation +
        (last ? "': the output must be tanh or linear" : "': hidden layers must be relu"));
  }
  if (last)
    p.spec.output = activation == "tanh" ? OutputActivation::kTanh : OutputActivation::kLinear;
  const nlohmann::json& rows = in.field(jl, "weight", prefix);
  if (!rows.is_array() || static_cast<int>(rows.size()) != out) {
    throw InputError(source + ": " + prefix + "weight: must have " + std::to_string(out) + " rows");
  }
  PolicyLayer layer;
  layer.weight.resize(out, in_size);
  for (int o = 0; o < out; ++o) {
    const auto row = rows[o].get<std::vector<float>>();
    if (static_cast<int>(row.size()) != in_size) {
      throw InputError(source + ": " + prefix + "weight[" + std::to_string(o) + "]: must have " +
                       std::to_string(in_size) + " values");
    }
    for (int i = 0; i < in_size; ++i) layer.weight(o, i) = row[i];
  }
  layer.bias = in.floats(jl, "bias", prefix);
  p.layers.push_back(std::move(layer));
}

Policy read_policy(FieldReader& in, const nlohmann::json& root) {
  const std::string& source = in.source();
  if (in.field(root, "format", "").get<std::string>() != "usv-policy") {
    throw InputError(source + ": format: expected \"usv-policy\"");
  }
  const auto version = in.integer<std::uint32_t>(root, "version", "");
  if (version < 1 || version > kVersion) throw InputError(unsupported_version(source, version));
  Policy p;
  if (root.contains("observation_contract")) read_contract(in, root, p.contract);
  p.scenario = in.field(root, "scenario", "").get<std::string>();
  p.observation_layout = in.field(root, "observation_layout", "").get<std::string>();
  const nlohmann::json& norm = in.field(root, "normalizer", "");
  p.normalizer.enabled = in.field(norm, "enabled", "normalizer.").get<bool>();
  p.normalizer.clip = in.field(norm, "clip", "normalizer.").get<float>();
  p.normalizer.mean = in.floats(norm, "mean", "normalizer.");
  p.normalizer.inv_std = in.floats(norm, "inv_std", "normalizer.");
  p.log_std = in.floats(root, "log_std", "");
  p.action_scale = in.floats(root, "action_scale", "");
  p.action_offset = in.floats(root, "action_offset", "");
  const nlohmann::json& layers = in.field(root, "layers", "");
  if (!layers.is_array() || layers.empty() || layers.size() > kMaxLayers) {
    throw InputError(source + ": layers: must be an array of 1 to 64 layers");
  }
  // within the binary reader's bounds (policy_image.cpp), so that a bad one is named as itself
  // rather than as layer 0's mismatch
  p.spec.sizes.push_back(in.integer<int>(root, "obs_dim", "", 1, static_cast<int>(kMaxSize)));
  for (std::size_t l = 0; l < layers.size(); ++l) read_layer(in, layers, l, p);
  if (in.integer<int>(root, "action_dim", "") != p.spec.sizes.back()) {
    throw InputError(source + ": action_dim: does not match the last layer's out");
  }
  return p;
}

}  // namespace

std::string to_json(const Policy& p) {
  nlohmann::json layers = nlohmann::json::array();
  for (std::size_t l = 0; l < p.layers.size(); ++l) {
    const PolicyLayer& layer = p.layers[l];
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index o = 0; o < layer.weight.rows(); ++o) {
      rows.push_back(std::vector<float>(layer.weight.row(o).data(),
                                        layer.weight.row(o).data() + layer.weight.cols()));
    }
    layers.push_back({{"in", layer.weight.cols()},
                      {"out", layer.weight.rows()},
                      {"activation", activation_name(activation_of(p, l))},
                      {"weight", rows},
                      {"bias", floats_json(layer.bias)}});
  }
  nlohmann::json root = {{"format", "usv-policy"},
                         {"version", version_of(p)},
                         {"obs_dim", p.obs_dim()},
                         {"action_dim", p.action_dim()},
                         {"scenario", p.scenario},
                         {"observation_layout", p.observation_layout},
                         {"normalizer",
                          {{"enabled", p.normalizer.enabled},
                           {"clip", p.normalizer.clip},
                           {"mean", floats_json(p.normalizer.mean)},
                           {"inv_std", floats_json(p.normalizer.inv_std)}}},
                         {"log_std", floats_json(p.log_std)},
                         {"action_scale", floats_json(p.action_scale)},
                         {"action_offset", floats_json(p.action_offset)},
                         {"layers", layers}};
  const ObservationContract& c = p.contract;
  if (c.present) {
    root["observation_contract"] = {{"ring_elevations", c.ring_elevations},
                                    {"sectors", c.sectors},
                                    {"beams", c.beams},
                                    {"fan", c.fan},
                                    {"beam_spacing", c.beam_spacing},
                                    {"max_range", c.max_range},
                                    {"mount_height", c.mount_height},
                                    {"action_period", c.action_period},
                                    {"ring_reach", c.ring_reach},
                                    {"scale",
                                     {c.scale.goal_distance, c.scale.goal_bearing, c.scale.surge,
                                      c.scale.yaw_rate, c.scale.range}}};
    if (c.target_count > 0) {
      root["observation_contract"]["targets"] = {
          {"count", c.target_count},
          {"range", c.target_range},
          {"tcpa_horizon", c.target_tcpa_horizon},
          {"scale", {c.target_scale.range, c.target_scale.velocity, c.target_scale.time}}};
    }
  }
  // doubles print with round-trip precision, and every float is exactly a double: bitwise
  return root.dump();
}

Policy from_json(const std::string& text, const std::string& source) {
  const nlohmann::json root = parse_json_file_text(text, source);
  FieldReader in(source);
  try {
    return read_policy(in, root);
  } catch (const nlohmann::json::exception& error) {
    throw in.error(std::string("wrong type: ") + error.what());
  }
}

}  // namespace usv::rl::policy_codec

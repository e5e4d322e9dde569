// The JSON twin of a policy file (docs/policy-format.md): the same fields by name, layers as
// rows of weights; floats print with round-trip precision.
#include "io/json_io.hpp"
#include "policy/policy_codec.hpp"

#include "usv/error.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace usv::rl::policy_codec {
namespace {

nlohmann::json floats_json(const Eigen::VectorXf& v) {
  return std::vector<float>(v.data(), v.data() + v.size());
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
  std::string path;  // the field being read, for messages
  const auto field = [&](const nlohmann::json& object, const std::string& key,
                         const std::string& prefix) -> const nlohmann::json& {
    path = prefix + key;
    if (!object.is_object() || !object.contains(key)) {
      throw InputError(source + ": " + path + ": missing");
    }
    return object.at(key);
  };
  const auto floats = [&](const nlohmann::json& object, const std::string& key,
                          const std::string& prefix) {
    const auto v = field(object, key, prefix).get<std::vector<float>>();
    return Eigen::VectorXf(Eigen::Map<const Eigen::VectorXf>(v.data(), v.size()));
  };
  try {
    if (field(root, "format", "").get<std::string>() != "usv-policy") {
      throw InputError(source + ": format: expected \"usv-policy\"");
    }
    const auto version = field(root, "version", "").get<std::uint32_t>();
    if (version < 1 || version > kVersion) throw InputError(unsupported_version(source, version));
    Policy p;
    if (root.contains("observation_contract")) {
      const nlohmann::json& jc = field(root, "observation_contract", "");
      const std::string prefix = "observation_contract.";
      ObservationContract& c = p.contract;
      c.present = true;
      c.ring_elevations = field(jc, "ring_elevations", prefix).get<std::vector<double>>();
      c.sectors = field(jc, "sectors", prefix).get<int>();
      c.beams = field(jc, "beams", prefix).get<int>();
      c.fan = field(jc, "fan", prefix).get<double>();
      c.beam_spacing = field(jc, "beam_spacing", prefix).get<double>();
      c.max_range = field(jc, "max_range", prefix).get<double>();
      c.mount_height = field(jc, "mount_height", prefix).get<double>();
      c.action_period = field(jc, "action_period", prefix).get<double>();
      c.ring_reach = field(jc, "ring_reach", prefix).get<std::vector<float>>();
      const auto scale = field(jc, "scale", prefix).get<std::vector<float>>();
      if (scale.size() != 5) throw InputError(source + ": " + path + ": needs 5 values");
      c.scale = ObservationScale{scale[0], scale[1], scale[2], scale[3], scale[4]};
      if (jc.contains("targets")) {
        const nlohmann::json& jt = field(jc, "targets", prefix);
        const std::string at = prefix + "targets.";
        c.target_count = field(jt, "count", at).get<int>();
        c.target_range = field(jt, "range", at).get<double>();
        c.target_tcpa_horizon = field(jt, "tcpa_horizon", at).get<double>();
        const auto ts = field(jt, "scale", at).get<std::vector<float>>();
        if (ts.size() != 3) throw InputError(source + ": " + path + ": needs 3 values");
        c.target_scale = TargetScale{ts[0], ts[1], ts[2]};
      }
    }
    p.scenario = field(root, "scenario", "").get<std::string>();
    p.observation_layout = field(root, "observation_layout", "").get<std::string>();
    const nlohmann::json& norm = field(root, "normalizer", "");
    p.normalizer.enabled = field(norm, "enabled", "normalizer.").get<bool>();
    p.normalizer.clip = field(norm, "clip", "normalizer.").get<float>();
    p.normalizer.mean = floats(norm, "mean", "normalizer.");
    p.normalizer.inv_std = floats(norm, "inv_std", "normalizer.");
    p.log_std = floats(root, "log_std", "");
    p.action_scale = floats(root, "action_scale", "");
    p.action_offset = floats(root, "action_offset", "");
    const nlohmann::json& layers = field(root, "layers", "");
    if (!layers.is_array() || layers.empty() || layers.size() > kMaxLayers) {
      throw InputError(source + ": layers: must be an array of 1 to 64 layers");
    }
    p.spec.sizes.push_back(field(root, "obs_dim", "").get<int>());
    for (std::size_t l = 0; l < layers.size(); ++l) {
      const std::string prefix = "layers[" + std::to_string(l) + "].";
      const nlohmann::json& jl = layers[l];
      const int in = field(jl, "in", prefix).get<int>(), out = field(jl, "out", prefix).get<int>();
      if (in != p.spec.sizes.back() || out < 1 || out > static_cast<int>(kMaxSize)) {
        throw InputError(source + ": " + prefix + "in/out: " + std::to_string(in) + " -> " +
                         std::to_string(out) + " does not chain with the previous layer");
      }
      p.spec.sizes.push_back(out);
      const std::string activation = field(jl, "activation", prefix).get<std::string>();
      const bool last = l + 1 == layers.size();
      if ((!last && activation != "relu") ||
          (last && activation != "tanh" && activation != "linear")) {
        throw InputError(
            source + ": " + prefix + "activation: '" + activation +
            (last ? "': the output must be tanh or linear" : "': hidden layers must be relu"));
      }
      if (last) {
        p.spec.output = activation == "tanh" ? OutputActivation::kTanh : OutputActivation::kLinear;
      }
      const nlohmann::json& rows = field(jl, "weight", prefix);
      if (!rows.is_array() || static_cast<int>(rows.size()) != out) {
        throw InputError(source + ": " + prefix + "weight: must have " + std::to_string(out) +
                         " rows");
      }
      PolicyLayer layer;
      layer.weight.resize(out, in);
      for (int o = 0; o < out; ++o) {
        const auto row = rows[o].get<std::vector<float>>();
        if (static_cast<int>(row.size()) != in) {
          throw InputError(source + ": " + prefix + "weight[" + std::to_string(o) +
                           "]: must have " + std::to_string(in) + " values");
        }
        for (int i = 0; i < in; ++i) layer.weight(o, i) = row[i];
      }
      layer.bias = floats(jl, "bias", prefix);
      p.layers.push_back(std::move(layer));
    }
    if (field(root, "action_dim", "").get<int>() != p.spec.sizes.back()) {
      throw InputError(source + ": action_dim: does not match the last layer's out");
    }
    return p;
  } catch (const nlohmann::json::exception& error) {
    throw InputError(source + ": " + path + ": wrong type: " + error.what());
  }
}

}  // namespace usv::rl::policy_codec

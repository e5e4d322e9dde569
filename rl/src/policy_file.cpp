// Policy files (docs/policy-format.md): the binary "USVPOL1\0" form and its JSON twin,
// validation, atomic saving and whole-or-nothing loading.
#include "usvrl/policy_file.hpp"

#include "binary_io.hpp"
#include "json_io.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

namespace usv::rl {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "policy files are little-endian and written by memcpy");

constexpr char kMagic[8] = {'U', 'S', 'V', 'P', 'O', 'L', '1', '\0'};
// Version 2 appends the observation contract after the last bias; version 1 files still load.
constexpr std::uint32_t kVersion = 2;
// Activation codes of the file (docs/policy-format.md).
constexpr std::uint32_t kLinear = 0, kRelu = 1, kTanh = 2;
// Bounds that keep a corrupted header from asking for absurd allocations.
constexpr std::uint32_t kMaxSize = 100000, kMaxLayers = 64, kMaxText = 65536;

using binary::fnv1a;
using binary::put;

std::string activation_name(std::uint32_t code) {
  return code == kRelu ? "relu" : code == kTanh ? "tanh" : code == kLinear ? "linear" : "unknown";
}

std::uint32_t activation_of(const Policy& p, std::size_t layer) {
  if (layer + 1 < p.layers.size()) return kRelu;
  return p.spec.output == OutputActivation::kTanh ? kTanh : kLinear;
}

void put_floats(std::string& out, const float* values, Eigen::Index count) {
  out.append(reinterpret_cast<const char*>(values), static_cast<std::size_t>(count) * 4);
}

// u32 length, the bytes, zero padding to a multiple of 4 so every float stays 4-byte aligned
void put_text(std::string& out, const std::string& text) {
  put(out, static_cast<std::uint32_t>(text.size()));
  out += text;
  out.append((4 - text.size() % 4) % 4, '\0');
}

// Sequential reader that names the file and the field on any shortfall.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& source) : bytes_(bytes), source_(source) {}
  template <class T>
  T get(const std::string& field) {
    T value;
    need(sizeof(T), field);
    std::memcpy(&value, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  Eigen::VectorXf floats(std::size_t count, const std::string& field) {
    if (count > remaining() / 4) need(count * 4, field);
    Eigen::VectorXf v(static_cast<Eigen::Index>(count));
    std::memcpy(v.data(), bytes_.data() + at_, count * 4);
    at_ += count * 4;
    return v;
  }
  std::string text(const std::string& field) {
    const auto length = get<std::uint32_t>(field + " length");
    if (length > kMaxText) {
      throw InputError(source_ + ": " + field + ": length " + std::to_string(length) + " exceeds " +
                       std::to_string(kMaxText));
    }
    const std::size_t padded = length + (4 - length % 4) % 4;
    need(padded, field);
    std::string s = bytes_.substr(at_, length);
    at_ += padded;
    return s;
  }
  std::size_t remaining() const { return bytes_.size() - at_; }
  std::size_t offset() const { return at_; }

 private:
  void need(std::size_t size, const std::string& field) const {
    if (size > remaining()) {
      throw InputError(source_ + ": " + field + ": file truncated (needs " + std::to_string(size) +
                       " bytes at offset " + std::to_string(at_) + ", " +
                       std::to_string(remaining()) + " left)");
    }
  }
  const std::string& bytes_;
  const std::string& source_;
  std::size_t at_ = 0;
};

void put_contract(std::string& out, const ObservationContract& c) {
  put(out, static_cast<std::uint32_t>(c.present ? 1 : 0));
  if (!c.present) return;
  put(out, static_cast<std::uint32_t>(c.ring_elevations.size()));
  put(out, static_cast<std::uint32_t>(c.sectors));
  put(out, static_cast<std::uint32_t>(c.beams));
  for (const double v : {c.fan, c.beam_spacing, c.max_range, c.mount_height, c.action_period}) {
    put(out, v);
  }
  for (const double e : c.ring_elevations) put(out, e);
  put_floats(out, c.ring_reach.data(), static_cast<Eigen::Index>(c.ring_reach.size()));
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
  for (std::uint32_t k = 0; k < rings; ++k) {
    c.ring_elevations.push_back(r.get<double>("contract.ring_elevations"));
  }
  const Eigen::VectorXf reach = r.floats(rings, "contract.ring_reach");
  c.ring_reach.assign(reach.data(), reach.data() + reach.size());
  c.scale.goal_distance = r.get<float>("contract.scale");
  c.scale.goal_bearing = r.get<float>("contract.scale");
  c.scale.surge = r.get<float>("contract.scale");
  c.scale.yaw_rate = r.get<float>("contract.scale");
  c.scale.range = r.get<float>("contract.scale");
  return c;
}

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
  put_floats(out, p.normalizer.mean.data(), p.normalizer.mean.size());
  put_floats(out, p.normalizer.inv_std.data(), p.normalizer.inv_std.size());
  put_floats(out, p.log_std.data(), p.log_std.size());
  put_floats(out, p.action_scale.data(), p.action_scale.size());
  put_floats(out, p.action_offset.data(), p.action_offset.size());
  put_text(out, p.scenario);
  put_text(out, p.observation_layout);
  for (const PolicyLayer& layer : p.layers) {
    put_floats(out, layer.weight.data(), layer.weight.size());  // row-major storage
    put_floats(out, layer.bias.data(), layer.bias.size());
  }
  put_contract(out, p.contract);
  put(out, fnv1a(out, out.size()));
  return out;
}

Policy from_binary(const std::string& bytes, const std::string& source) {
  Reader r(bytes, source);
  r.get<std::uint64_t>("magic");  // checked by the caller
  const auto version = r.get<std::uint32_t>("version");
  if (version != 1 && version != kVersion) {
    throw InputError(source + ": version: " + std::to_string(version) +
                     " unsupported (this build reads versions 1 and " + std::to_string(kVersion) +
                     ")");
  }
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
  p.normalizer.mean = r.floats(obs_dim, "normalizer.mean");
  p.normalizer.inv_std = r.floats(obs_dim, "normalizer.inv_std");
  p.log_std = r.floats(action_dim, "log_std");
  p.action_scale = r.floats(action_dim, "action_scale");
  p.action_offset = r.floats(action_dim, "action_offset");
  p.scenario = r.text("scenario");
  p.observation_layout = r.text("observation_layout");
  for (std::uint32_t l = 0; l < layers; ++l) {
    const std::string field = "layers[" + std::to_string(l) + "]";
    const int out = p.spec.sizes[l + 1], in = p.spec.sizes[l];
    PolicyLayer layer;
    const Eigen::VectorXf w = r.floats(static_cast<std::size_t>(out) * in, field + ".weight");
    layer.weight =
        Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
            w.data(), out, in);
    layer.bias = r.floats(static_cast<std::size_t>(out), field + ".bias");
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

nlohmann::json floats_json(const Eigen::VectorXf& v) {
  return std::vector<float>(v.data(), v.data() + v.size());
}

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
                         {"version", kVersion},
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
    if (version != 1 && version != kVersion) {
      throw InputError(source + ": version: " + std::to_string(version) +
                       " unsupported (this build reads versions 1 and " + std::to_string(kVersion) +
                       ")");
    }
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
  if (kObsLidar + rings * c.sectors != obs_dim) {
    throw InputError(where + "sectors: " + std::to_string(rings) + " x " +
                     std::to_string(c.sectors) + " lidar features do not make obs_dim " +
                     std::to_string(obs_dim));
  }
  for (const auto& [v, name] :
       {std::pair{c.fan, "fan"}, std::pair{c.beam_spacing, "beam_spacing"},
        std::pair{c.max_range, "max_range"}, std::pair{c.mount_height, "mount_height"},
        std::pair{c.action_period, "action_period"}}) {
    if (!std::isfinite(v) || !(v > 0)) throw InputError(where + name + ": must be positive");
  }
  for (const double e : c.ring_elevations) {
    if (!std::isfinite(e) || std::fabs(e) >= 0.5 * kPi) {
      throw InputError(where + "ring_elevations: must be finite and within (-pi/2, pi/2)");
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
  if (p.action_dim() != 2) {
    throw InputError(source + ": action_dim: " + std::to_string(p.action_dim()) +
                     " (the environment takes 2: push, turn)");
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
  if (p.contract.present) validate_contract(p.contract, p.obs_dim(), source);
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

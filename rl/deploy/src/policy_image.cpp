// Reading a binary policy file (docs/policy-format.md): every field bounds-checked and named,
// every float finite, the checksum right, nothing after it, a zero observation's action finite.
// It needs neither Eigen nor the engine library, so libusvpolicy reads files as rl::load_policy
// does, by the same code.
#include "policy_image.hpp"

#include "usv/env_spec.hpp"
#include "usv/fnv.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace usv::deploy {
namespace {

constexpr char kMagic[8] = {'U', 'S', 'V', 'P', 'O', 'L', '1', '\0'};
constexpr std::uint32_t kMaxSize = 100000, kMaxText = 65536;
constexpr std::uint32_t kLinear = 0, kRelu = 1, kTanh = 2;

class Reader {
 public:
  Reader(const unsigned char* bytes, std::size_t size, const std::string& name)
      : bytes_(bytes), size_(size), name_(name) {}
  [[noreturn]] void fail(const std::string& field, const std::string& why) const {
    throw std::runtime_error(name_ + ": " + field + ": " + why);
  }
  template <class T>
  T get(const std::string& field) {
    need(sizeof(T), field);
    T v;
    std::memcpy(&v, bytes_ + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::uint32_t bounded(const std::string& field, std::uint32_t low, std::uint32_t high) {
    const auto v = get<std::uint32_t>(field);
    if (v < low || v > high) {
      fail(field, std::to_string(v) + " out of [" + std::to_string(low) + ", " +
                      std::to_string(high) + "]");
    }
    return v;
  }
  // `count` finite floats; returns their offset in the file (a multiple of 4)
  std::size_t floats(std::size_t count, const std::string& field) {
    if (count > (size_ - at_) / 4) need(count * 4, field);
    const std::size_t start = at_;
    for (std::size_t i = 0; i < count; ++i) {
      float v;
      std::memcpy(&v, bytes_ + at_ + 4 * i, 4);
      if (!std::isfinite(v)) fail(field, "non-finite value at index " + std::to_string(i));
    }
    at_ += count * 4;
    return start;
  }
  std::string text(const std::string& field) {
    const std::uint32_t length = get<std::uint32_t>(field + " length");
    if (length > kMaxText) fail(field, "length " + std::to_string(length) + " exceeds 65536");
    const std::size_t padded = length + (4 - length % 4) % 4;
    need(padded, field);
    std::string s(reinterpret_cast<const char*>(bytes_ + at_), length);
    at_ += padded;
    return s;
  }
  std::size_t offset() const { return at_; }
  std::size_t remaining() const { return size_ - at_; }

 private:
  void need(std::size_t n, const std::string& field) const {
    if (n > size_ - at_) {
      fail(field, "file truncated (needs " + std::to_string(n) + " bytes at offset " +
                      std::to_string(at_) + ", " + std::to_string(size_ - at_) + " left)");
    }
  }
  const unsigned char* bytes_;
  std::size_t size_, at_ = 0;
  const std::string& name_;
};

// Version 3's target channel: as many targets as obs_dim leaves room for after the lidar.
void read_targets(Reader& r, int channel, Contract& c) {
  c.targets = static_cast<int>(r.bounded("contract.targets.count", 1, kMaxSize));
  if (c.targets * kTargetFeatures != channel) {
    r.fail("contract.targets.count", std::to_string(c.targets) + " targets, but obs_dim leaves " +
                                         std::to_string(channel) + " entries after the lidar");
  }
  c.target_range = r.get<double>("contract.targets.range");
  c.tcpa_horizon = r.get<double>("contract.targets.tcpa_horizon");
  for (const double v : {c.target_range, c.tcpa_horizon}) {
    if (!std::isfinite(v) || !(v > 0)) r.fail("contract.targets", "range and horizon not > 0");
  }
  for (float& s : c.target_scale) {
    s = r.get<float>("contract.targets.scale");
    if (!std::isfinite(s) || !(s > 0)) r.fail("contract.targets.scale", "not > 0");
  }
}

void read_contract(Reader& r, int obs_dim, std::uint32_t version, Contract& c) {
  const auto present = r.bounded("contract.present", 0, 1);
  if (present == 0) return;
  c.present = true;
  c.rings = static_cast<int>(r.bounded("contract.num_rings", 1, 64));
  c.sectors = static_cast<int>(r.bounded("contract.sectors", 1, kMaxSize));
  c.beams = static_cast<int>(r.bounded("contract.beams", 1, kMaxSize));
  if (c.beams < c.sectors) r.fail("contract.beams", "fewer beams than sectors");
  // a traffic policy's target channel follows the lidar (docs/traffic.md#target-channel)
  const int channel = obs_dim - (4 + c.rings * c.sectors);
  if (channel < 0 || channel % kTargetFeatures != 0) {
    r.fail("contract.sectors", std::to_string(c.rings) + " x " + std::to_string(c.sectors) +
                                   " lidar features and whole targets of " +
                                   std::to_string(kTargetFeatures) +
                                   " entries do not make obs_dim " + std::to_string(obs_dim));
  }
  double v[5];
  const char* names[5] = {"fan", "beam_spacing", "max_range", "mount_height", "action_period"};
  for (int i = 0; i < 5; ++i) {
    v[i] = r.get<double>(std::string("contract.") + names[i]);
    if (!std::isfinite(v[i]) || !(v[i] > 0)) r.fail(std::string("contract.") + names[i], "not > 0");
  }
  c.fan = v[0], c.beam_spacing = v[1], c.range = v[2], c.mount = v[3];
  // a lidar a scenario can have: otherwise a point's beam index overflows an int
  if (c.fan < kMinFan || c.fan > kMaxFan) r.fail("contract.fan", "must be within [6, 360] degrees");
  if (std::round(c.fan / c.beam_spacing) != c.beams) {
    r.fail("contract.beam_spacing",
           "round(fan / beam_spacing) must be beams (" + std::to_string(c.beams) + ")");
  }
  c.beams_per_sector = c.beams / c.sectors;
  // the engine's own float roundings (sensors/lidar.cpp compile_lidar)
  c.fan_edge = static_cast<float>(-0.5 * v[0]);
  c.spacing = static_cast<float>(v[1]);
  c.max_range = static_cast<float>(v[2]);
  c.mount_height = static_cast<float>(v[3]);
  c.action_period = v[4];
  for (int k = 0; k < c.rings; ++k) {
    const double e = r.get<double>("contract.ring_elevations");
    if (!std::isfinite(e) || std::fabs(e) >= 1.5) {
      r.fail("contract.ring_elevations", "must be finite and within (-1.5, 1.5) rad");
    }
    c.elevation.push_back(e);
    c.slope_low.push_back(static_cast<float>(std::tan(e - kRingTolerance)));
    c.slope_high.push_back(static_cast<float>(std::tan(e + kRingTolerance)));
  }
  for (int k = 0; k < c.rings; ++k) {
    const float reach = r.get<float>("contract.ring_reach");
    if (!std::isfinite(reach) || !(reach > 0)) r.fail("contract.ring_reach", "not > 0");
    c.reach.push_back(reach);
  }
  for (float& s : c.scale) {
    s = r.get<float>("contract.scale");
    if (!std::isfinite(s) || !(s > 0)) r.fail("contract.scale", "not > 0");
  }
  if (version >= 3) read_targets(r, channel, c);
}

// The magic and the version, the first 12 bytes.
std::uint32_t read_version(Reader& r, const unsigned char* data, std::size_t size) {
  if (size > 0 && data[0] == '{') {
    r.fail("magic", "a JSON policy; libusvpolicy reads the binary form (save it as .usvpol)");
  }
  if (size < sizeof kMagic || std::memcmp(data, kMagic, sizeof kMagic) != 0) {
    r.fail("magic", "not a policy file (expected \"USVPOL1\\0\")");
  }
  r.get<std::uint64_t>("magic");
  const auto version = r.get<std::uint32_t>("version");
  if (version < 1 || version > 3) {
    r.fail("version", std::to_string(version) + " unsupported (this build reads versions 1 to 3)");
  }
  return version;
}

// The layer sizes, obs_dim first and action_dim last, then every layer's activation.
std::vector<int> read_sizes(Reader& r, kernel::Network& net) {
  const int obs_dim = static_cast<int>(r.bounded("obs_dim", 1, kMaxSize));
  const int action_dim = static_cast<int>(r.bounded("action_dim", 2, 2));
  const int layers = static_cast<int>(r.bounded("num_layers", 1, kernel::kMaxLayers));
  std::vector<int> sizes;
  for (int l = 0; l <= layers; ++l) {
    sizes.push_back(static_cast<int>(r.bounded("sizes[" + std::to_string(l) + "]", 1, kMaxSize)));
  }
  if (sizes.front() != obs_dim || sizes.back() != action_dim) {
    r.fail("sizes", "the first must be obs_dim and the last action_dim");
  }
  for (int l = 0; l < layers; ++l) {
    const std::string field = "activations[" + std::to_string(l) + "]";
    const auto code = r.get<std::uint32_t>(field);
    if (l + 1 < layers && code != kRelu) r.fail(field, "hidden layers must be ReLU (1)");
    if (l + 1 == layers && code != kTanh && code != kLinear) {
      r.fail(field, "the output must be tanh (2) or linear (0)");
    }
    net.tanh_output = code == kTanh;
  }
  return sizes;
}

// The normaliser, the action's log_std, scale and offset, and the two texts.
void read_io(Reader& r, const float* floats, int obs_dim, int action_dim, Image& image) {
  kernel::Network& net = image.net;
  net.normalize = r.bounded("normalizer.enabled", 0, 1) == 1;
  net.clip = r.get<float>("normalizer.clip");
  if (!std::isfinite(net.clip) || !(net.clip > 0)) r.fail("normalizer.clip", "must be > 0");
  net.mean = floats + r.floats(obs_dim, "normalizer.mean") / 4;
  net.inv_std = floats + r.floats(obs_dim, "normalizer.inv_std") / 4;
  for (int i = 0; i < obs_dim; ++i) {
    if (!(net.inv_std[i] > 0)) r.fail("normalizer.inv_std", "value " + std::to_string(i) + " <= 0");
  }
  image.log_std = floats + r.floats(action_dim, "log_std") / 4;
  image.action_scale = floats + r.floats(action_dim, "action_scale") / 4;
  image.action_offset = floats + r.floats(action_dim, "action_offset") / 4;
  // the map of a in [-1, 1] onto the env's range (usv/env_spec.hpp), so that a finite output is
  // a finite action the env takes: any other let the boat's action overflow to infinity
  for (int k = 0; k < action_dim; ++k) {
    const double scale = std::fabs(image.action_scale[k]), offset = image.action_offset[k];
    if (!(offset - scale >= kActionLow[k] && offset + scale <= kActionHigh[k])) {
      r.fail("action_scale", "action " + std::to_string(k) +
                                 ": scale and offset map [-1, 1] beyond the environment's range "
                                 "(push [0, 1], turn [-1, 1])");
    }
  }
  image.scenario = r.text("scenario");
  image.layout = r.text("observation_layout");
}

void read_layers(Reader& r, const float* floats, const std::vector<int>& sizes, Image& image) {
  kernel::Network& net = image.net;
  for (int l = 0; l < net.num_layers; ++l) {
    const std::string field = "layers[" + std::to_string(l) + "]";
    kernel::Layer& layer = net.layers[l];
    layer.in = sizes[l];
    layer.out = sizes[l + 1];
    const std::size_t weights = static_cast<std::size_t>(layer.out) * layer.in;
    layer.weight = floats + r.floats(weights, field + ".weight") / 4;
    layer.bias = floats + r.floats(layer.out, field + ".bias") / 4;
    image.parameters += static_cast<std::int64_t>(weights) + layer.out;
  }
}

// Every layer's weights as kernel::forward_one reads them.
void pack_weights(Image& image) {
  image.packed.resize(static_cast<std::size_t>(image.parameters));
  float* t = image.packed.data();
  for (int l = 0; l < image.net.num_layers; ++l) {
    kernel::Layer& layer = image.net.layers[l];
    kernel::pack_one(layer, t);
    layer.packed = t;
    t += static_cast<std::size_t>(layer.in) * layer.out;
  }
}

// Finite weights can still overflow (3e38 x 10 is infinite, infinity minus infinity NaN), which
// no field's own check sees: the action of a zero observation must be finite. After
// pack_weights, whose layout forward_one reads.
void require_finite_zero_action(const Reader& r, const Image& image) {
  const kernel::Network& net = image.net;
  const std::vector<float> zero(static_cast<std::size_t>(net.obs_dim), 0.0f);
  std::vector<float> a(static_cast<std::size_t>(net.widest())), b(a.size());
  float raw[2];
  kernel::forward_one(net, zero.data(), raw, a.data(), b.data());
  for (int k = 0; k < net.action_dim; ++k) {
    if (!std::isfinite(image.action_scale[k] * raw[k] + image.action_offset[k])) {
      r.fail("layers",
             "the action of a zero observation is not finite (the forward pass overflows)");
    }
  }
}

}  // namespace

Image load_image(const unsigned char* bytes, std::size_t size, const std::string& name) {
  Image image;
  // a copy in 4-byte words: every float of the format is 4-byte aligned from the file start
  image.words.assign((size + 3) / 4, 0.0f);
  if (size > 0) std::memcpy(image.words.data(), bytes, size);
  const auto* data = reinterpret_cast<const unsigned char*>(image.words.data());
  const float* floats = image.words.data();
  Reader r(data, size, name);
  const std::uint32_t version = read_version(r, data, size);
  const std::vector<int> sizes = read_sizes(r, image.net);
  const int obs_dim = sizes.front(), action_dim = sizes.back();
  read_io(r, floats, obs_dim, action_dim, image);
  kernel::Network& net = image.net;
  net.num_layers = static_cast<int>(sizes.size()) - 1;
  net.obs_dim = obs_dim;
  net.action_dim = action_dim;
  read_layers(r, floats, sizes, image);
  if (version >= 2) read_contract(r, obs_dim, version, image.contract);
  if (version >= 3 && !image.contract.present) {
    r.fail("contract.present", "a version-3 file carries the observation contract");
  }
  pack_weights(image);
  const std::size_t body = r.offset();
  const auto stored = r.get<std::uint64_t>("checksum");
  if (r.remaining() != 0) {
    r.fail("checksum", std::to_string(r.remaining()) + " trailing bytes after the checksum");
  }
  if (stored != fnv1a(data, body)) r.fail("checksum", "mismatch (the file is corrupted)");
  require_finite_zero_action(r, image);
  return image;
}

}  // namespace usv::deploy

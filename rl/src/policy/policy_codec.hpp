#pragma once
// The two codecs of a policy file (docs/policy-format.md): the binary "USVPOL1\0" form
// (policy_binary.cpp) and its JSON twin (policy_json.cpp). policy_file.cpp validates and picks
// one by the path or the magic.

#include "usvrl/policy/policy_file.hpp"

#include <cstdint>
#include <string>

namespace usv::rl::policy_codec {

inline constexpr char kMagic[8] = {'U', 'S', 'V', 'P', 'O', 'L', '1', '\0'};
// Version 2 appends the observation contract after the last bias, version 3 the contract's
// target channel after it; a file is written in the oldest version that holds it, so a policy
// without a channel is the version-2 file it always was. Versions 1 and 2 still load.
inline constexpr std::uint32_t kVersion = 3;

inline std::uint32_t version_of(const Policy& p) {
  return p.contract.present && p.contract.target_count > 0 ? 3 : 2;
}
// Activation codes of the file (docs/policy-format.md).
inline constexpr std::uint32_t kLinear = 0, kRelu = 1, kTanh = 2;
// Bounds that keep a corrupted header from asking for absurd allocations (kMaxSize also bounds a
// demo set's obs_dim: demos.cpp kMaxObsDim).
inline constexpr std::uint32_t kMaxSize = 100000, kMaxLayers = 64, kMaxText = 65536;

inline std::string unsupported_version(const std::string& source, std::uint32_t version) {
  return source + ": version: " + std::to_string(version) +
         " unsupported (this build reads versions 1 to " + std::to_string(kVersion) + ")";
}

inline std::string activation_name(std::uint32_t code) {
  return code == kRelu ? "relu" : code == kTanh ? "tanh" : code == kLinear ? "linear" : "unknown";
}

inline std::uint32_t activation_of(const Policy& p, std::size_t layer) {
  if (layer + 1 < p.layers.size()) return kRelu;
  return p.spec.output == OutputActivation::kTanh ? kTanh : kLinear;
}

/// The binary form's bytes, checksum included.
std::string to_binary(const Policy& p);
/// Parses the binary form (magic already matched); InputError names `source` and the field.
Policy from_binary(const std::string& bytes, const std::string& source);

/// The JSON form: every float exactly, so a round trip is bitwise.
std::string to_json(const Policy& p);
/// Parses the JSON form; InputError names `source` and the field.
Policy from_json(const std::string& text, const std::string& source);

}  // namespace usv::rl::policy_codec

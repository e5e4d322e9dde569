#pragma once
// The one reader of the binary policy file (docs/policy-format.md), libusvpolicy's and
// rl::load_policy's: the file's words kept as they are, the actor as kernel pointers into them,
// and the observation contract. Everything is allocated and validated by load_image; acting and
// observing only read it, and rl copies it into its own Policy.

#include "policy_kernel.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace usv::deploy {

/// The observation contract (format version 2) with what observing derives from it.
struct Contract {
  bool present = false;
  int rings = 0, sectors = 0, beams = 0;
  double fan = 0, beam_spacing = 0, range = 0, mount = 0;  // [rad], [rad], [m], [m] as stored
  int beams_per_sector = 0;                  // beams / sectors, as the engine pools them
  float fan_edge = 0;                        // [rad] -fan / 2, the starboard edge of beam 0
  float spacing = 0;                         // [rad] beam spacing
  float max_range = 0, mount_height = 0;     // [m]
  double action_period = 0;                  // [s]
  std::vector<double> elevation;             // [rad] per ring
  std::vector<float> reach;                  // [m] per ring
  std::vector<float> slope_low, slope_high;  // tan(elevation -+ tolerance) per ring
  float scale[5] = {1, 1, 1, 1, 1};          // goal distance, bearing, surge, yaw rate, range
  // version 3: the target channel (0 targets: none, or a version-2 file that leaves it out)
  int targets = 0;
  double target_range = 0, tcpa_horizon = 0;  // [m], [s]
  float target_scale[3] = {1, 1, 1};          // position and DCPA, velocity, TCPA
};

struct Image {
  // the file, copied into floats (the format keeps every float 4-byte aligned from its start),
  // so the weights are read as the float objects they are; other fields go through memcpy
  std::vector<float> words;
  std::vector<float> packed;  // every layer's weights as kernel::forward_one reads them
  kernel::Network net;
  const float* log_std = nullptr;  // [action_dim]
  const float* action_scale = nullptr;
  const float* action_offset = nullptr;
  std::int64_t parameters = 0;
  std::string scenario, layout;
  Contract contract;
};

/// Entries of one target of a traffic policy's channel, after the lidar (docs/traffic.md).
inline constexpr int kTargetFeatures = 7;

/// Elevation tolerance of ring selection: half the VLP-16's 2-degree ring spacing, less margin.
inline constexpr double kRingTolerance = 0.5 * 3.14159265358979323846 / 180;

/// [rad] contract.fan's bounds: a scenario's fan_deg in [6, 360] (engine/src/scenario/
/// scenario_file.cpp, a coupling), with room for its rounding to radians. With beams =
/// round(fan / beam_spacing) <= 100000 they keep a point's beam index small (point_cloud.cpp).
inline constexpr double kMinFan = 6 * 3.14159265358979323846 / 180 - 1e-9;
inline constexpr double kMaxFan = 2 * 3.14159265358979323846 + 1e-9;

/// Parses and validates `size` bytes; throws std::runtime_error "<name>: <field>: <why>".
Image load_image(const unsigned char* bytes, std::size_t size, const std::string& name);

}  // namespace usv::deploy

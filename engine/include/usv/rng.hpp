#pragma once
/// @file rng.hpp
/// Counter-based random numbers: Philox-4x32-10 (Salmon et al., "Parallel random numbers: as
/// easy as 1, 2, 3", SC 2011). Every draw is a pure function of (seed, world, episode, step,
/// stream), so results do not depend on thread count, batch partitioning or call order.

#include <cmath>
#include <cstdint>

namespace usv {

/// Independent streams of one (world, episode, step) key.
enum class RngStream : std::uint32_t {
  kWaves = 1,
  kInitialState = 2,
  kGoal = 3,
  kObstacles = 4,
  kSensorNoise = 5,
  kWind = 6,
  kPolicy = 7,
  kTraffic = 8,
  kTargetNoise = 9,
  kPilotSensors = 10,     // a policy traffic vessel's lidar noise and target channel
  kTiming = 11,           // the observation delays of an episode
  kPoseNoise = 12,        // the GNSS, compass, speed and gyro readings
  kLidarFaults = 13,      // lost returns
  kSurfaceReturns = 14,   // the lidar's returns from the water
  kVesselVariation = 15,  // the vessel of an episode
};

/// Four 32-bit words of Philox-4x32-10 output.
struct RngBlock {
  std::uint32_t word[4];
};

/// Philox-4x32-10 of counter (world, episode, step, stream * 2^16 + draw) under key = seed.
constexpr RngBlock philox4x32(std::uint64_t seed, std::uint32_t world, std::uint32_t episode,
                              std::uint32_t step, std::uint32_t stream_and_draw) {
  std::uint32_t c0 = world, c1 = episode, c2 = step, c3 = stream_and_draw;
  std::uint32_t k0 = static_cast<std::uint32_t>(seed);
  std::uint32_t k1 = static_cast<std::uint32_t>(seed >> 32);
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = std::uint64_t{0xD2511F53u} * c0;
    const std::uint64_t p1 = std::uint64_t{0xCD9E8D57u} * c2;
    const std::uint32_t n0 = static_cast<std::uint32_t>(p1 >> 32) ^ c1 ^ k0;
    const std::uint32_t n1 = static_cast<std::uint32_t>(p1);
    const std::uint32_t n2 = static_cast<std::uint32_t>(p0 >> 32) ^ c3 ^ k1;
    const std::uint32_t n3 = static_cast<std::uint32_t>(p0);
    c0 = n0, c1 = n1, c2 = n2, c3 = n3;
    k0 += 0x9E3779B9u;
    k1 += 0xBB67AE85u;
  }
  return RngBlock{{c0, c1, c2, c3}};
}

/// A sequence of draws for one key; cheap to construct, holds no shared state.
class Rng {
 public:
  constexpr Rng(std::uint64_t seed, std::uint32_t world, std::uint32_t episode, std::uint32_t step,
                RngStream stream)
      : seed_(seed),
        world_(world),
        episode_(episode),
        step_(step),
        stream_(static_cast<std::uint32_t>(stream) << 16) {}

  /// Next 32 random bits.
  std::uint32_t next_u32() {
    if (used_ == 4) {
      block_ = philox4x32(seed_, world_, episode_, step_, stream_ + draw_++);
      used_ = 0;
    }
    return block_.word[used_++];
  }

  /// Uniform in [0, 1), 24 random bits (exactly representable as float).
  double uniform() { return (next_u32() >> 8) * (1.0 / 16777216.0); }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal by Box-Muller; uses two uniforms per call (no cached pair, so the value of
  /// draw n never depends on whether draw n-1 was normal or uniform).
  double normal() {
    const double u1 = 1.0 - uniform();  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

 private:
  std::uint64_t seed_;
  std::uint32_t world_, episode_, step_, stream_;
  std::uint32_t draw_ = 0;
  std::uint32_t used_ = 4;
  RngBlock block_{};
};

}  // namespace usv

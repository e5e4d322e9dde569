#pragma once
// What a real lidar gets wrong beside range noise (docs/environment.md#sensors): returns lost on
// dark or wet targets, ranges quantised, and spurious returns from the water surface where the
// downward rings meet it at low grazing angles, more of them in higher waves.

#include "sensors/lidar.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace usv::detail {

/// Copies the returns of the scan's windows into scan.noisy, for faults on a scan without noise.
inline void copy_returns(const LidarModel& lidar, LidarScan& scan) {
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    const int first = scan.window_first[w], count = scan.window_last[w] - first + 1;
    for (int k = 0; k < lidar.num_rings; ++k) {
      std::copy_n(scan.ranges.data() + k * lidar.beams + first, count,
                  scan.noisy.data() + k * lidar.beams + first);
    }
  }
}

/// Events of probability p, one per trial, with log(1 - p) kept for the draws below.
struct EventRate {
  double p = 0;
  double log_miss = 0;  // log(1 - p), -inf for p = 1
};
inline EventRate event_rate(double p) {
  return {p, p < 1 ? std::log1p(-p) : -std::numeric_limits<double>::infinity()};
}

/// How many trials pass before the next event: drawn once per event instead of once per trial
/// (geometric, from a uniform in [0, 1)), so that rare faults cost little. p >= 1: every trial
/// is one.
template <class Uniform>
long long trials_before_event(const EventRate& rate, Uniform&& uniform) {
  if (rate.p >= 1) return 0;
  const double skip = std::floor(std::log1p(-uniform()) / rate.log_miss);
  return skip < 1e15 ? static_cast<long long>(skip) : (1LL << 50);
}

/// The sector rate of water returns for a ring of `beams_per_sector` beams: each beam returns
/// from the surface with p = min(1, per_m Hs), a sector with 1 - (1 - p)^beams.
inline EventRate surface_sector_rate(const LidarModel& lidar, double per_m, double hs) {
  const double p = std::min(1.0, per_m * hs);
  return event_rate(1 - std::pow(1 - p, lidar.beams_per_sector));
}

/// Each return of scan.noisy lost with probability `dropout` (the beam then sees nothing), the
/// rest rounded to whole multiples of `resolution` [m] (0: not at all); `uniform` draws [0, 1).
template <class Uniform>
void drop_and_quantise(const LidarModel& lidar, const EventRate& dropout, Real resolution,
                       LidarScan& scan, Uniform&& uniform) {
  long long kept = dropout.p > 0 ? trials_before_event(dropout, uniform) : -1;
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int b = scan.window_first[w]; b <= scan.window_last[w]; ++b) {
        Real& r = scan.noisy[k * lidar.beams + b];
        if (r >= lidar.max_range) continue;
        if (kept == 0) {
          r = lidar.max_range;
          kept = trials_before_event(dropout, uniform);
          continue;
        }
        if (kept > 0) --kept;
        if (resolution > 0) r = std::min(lidar.max_range, std::round(r / resolution) * resolution);
      }
    }
  }
}

/// Water returns of the downward rings, into pooled `features` (rings x sectors) [m], each sector
/// with probability `sector` (surface_sector_rate): where the beam meets the surface raised by a
/// wave elevation eta ~ N(0, (Hs / 4)^2) (Hs = 4 sigma of the elevation), (h - eta) / tan|e|.
/// Calm water (Hs 0) returns nothing. `uniform` draws [0, 1), `normal` standard normals.
template <class Uniform, class Normal>
void add_surface_returns(const LidarModel& lidar, const EventRate& sector, Real hs, Real* features,
                         Uniform&& uniform, Normal&& normal) {
  if (hs <= 0 || sector.p <= 0) return;
  long long skip = trials_before_event(sector, uniform);
  for (int k = 0; k < lidar.num_rings; ++k) {
    const Real slope = lidar.ring_slope[k];
    if (slope >= 0) continue;
    for (int s = 0; s < lidar.sectors; ++s) {
      if (skip-- > 0) continue;
      skip = trials_before_event(sector, uniform);
      const Real eta = Real(0.25) * hs * static_cast<Real>(normal());
      const Real r = std::clamp((lidar.mount_height - eta) / -slope, Real(0), lidar.max_range);
      Real& feature = features[k * lidar.sectors + s];
      feature = std::min(feature, r);
    }
  }
}

}  // namespace usv::detail

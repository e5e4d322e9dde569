// Tests engine/src/sensors/lidar_faults.hpp: the drawn faults happen as often as their
// probabilities say, however the draws are spaced, and where the geometry puts them.
#include "sensors/lidar_faults.hpp"

#include "usv/rng.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace usv::detail {
namespace {

TEST(LidarFaults, EventsComeAtTheirProbability) {
  Rng rng(3, 0, 0, 0, RngStream::kLidarFaults);
  const auto uniform = [&rng] { return rng.uniform(); };
  for (const double p : {0.02, 0.3, 0.9}) {
    // over n trials, events are p n apart on average: n / (1 + mean gap) of them
    long long events = 0, trials = 0;
    while (trials < 200000) {
      trials += trials_before_event(event_rate(p), uniform) + 1;
      ++events;
    }
    EXPECT_NEAR(static_cast<double>(events) / trials, p, 0.01 + 0.02 * p) << p;
  }
  EXPECT_EQ(trials_before_event(event_rate(1.0), uniform), 0);
}

TEST(LidarFaults, ReturnsAreLostAtTheDropoutRateAndQuantised) {
  const LidarModel lidar = compile_lidar(LidarSpec{});
  LidarScan scan = make_scan(lidar);
  scan.window_first = {10};
  scan.window_last = {89};  // 80 beams of every ring return at 4.123 m
  Rng rng(4, 0, 0, 0, RngStream::kLidarFaults);
  int lost = 0, kept = 0;
  for (int trial = 0; trial < 200; ++trial) {
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int b = 10; b <= 89; ++b) scan.noisy[k * lidar.beams + b] = Real(4.123);
    }
    drop_and_quantise(lidar, event_rate(0.25), Real(0.05), scan, [&rng] { return rng.uniform(); });
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int b = 10; b <= 89; ++b) {
        const Real r = scan.noisy[k * lidar.beams + b];
        if (r == lidar.max_range) {
          ++lost;
        } else {
          ++kept;
          ASSERT_NEAR(r, 4.10, 1e-5);
        }
      }
    }
    // outside the windows nothing is touched
    ASSERT_EQ(scan.noisy[0], lidar.max_range);
  }
  EXPECT_NEAR(static_cast<double>(lost) / (lost + kept), 0.25, 0.01);
}

TEST(LidarFaults, WaterReturnsLieWhereTheDownwardBeamsMeetTheWaves) {
  const LidarModel lidar = compile_lidar(LidarSpec{});
  Rng rng(5, 0, 0, 0, RngStream::kSurfaceReturns);
  const Real hs = 0.5, per_m = 0.04;  // p = 0.02 per beam, 6 beams a sector
  const double sector_p = 1 - std::pow(1 - 0.02, lidar.beams_per_sector);
  std::vector<Real> features(lidar.num_rings * lidar.sectors);
  std::vector<int> hits(lidar.num_rings, 0);
  std::vector<double> mean(lidar.num_rings, 0);
  const int trials = 4000;
  for (int t = 0; t < trials; ++t) {
    std::fill(features.begin(), features.end(), lidar.max_range);
    add_surface_returns(
        lidar, surface_sector_rate(lidar, per_m, hs), hs, features.data(),
        [&rng] { return rng.uniform(); }, [&rng] { return rng.normal(); });
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int s = 0; s < lidar.sectors; ++s) {
        const Real f = features[k * lidar.sectors + s];
        if (f < lidar.max_range) ++hits[k], mean[k] += f;
      }
    }
  }
  EXPECT_EQ(hits[0], 0);  // the ring looking up never meets the water
  for (int k = 1; k < lidar.num_rings; ++k) {
    EXPECT_NEAR(static_cast<double>(hits[k]) / (trials * lidar.sectors), sector_p, 0.01) << k;
    // about where the beam meets the mean surface, h / tan|e| (1.31 m and 2.85 m)
    EXPECT_NEAR(mean[k] / hits[k], lidar.mount_height / -lidar.ring_slope[k],
                0.05 * lidar.mount_height / -lidar.ring_slope[k])
        << k;
  }
}

}  // namespace
}  // namespace usv::detail

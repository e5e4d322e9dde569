// libusvpolicy timings (policy_latency.hpp). Each single call is timed on its own with the
// steady clock (~20 ns per reading here, included in the figures), after a warm-up.
#include "support/policy_latency.hpp"

#include "support/timed_repeats.hpp"
#include "usv_policy.h"

#include "usv/error.hpp"
#include "usv/real.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace usv::bench {
namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const std::size_t i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// A VLP-16 revolution: 16 rings at -15..15 degrees, 1,800 azimuths, returns from a random
// scene (most rings see water or nothing: returns only where the range is within 25 m).
std::vector<float> vlp16_revolution(std::vector<std::uint16_t>& rings, std::vector<float>& table) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> xyz;
  table.clear();
  for (int ring = 0; ring < 16; ++ring) table.push_back(float((-15 + 2 * ring) * kPi / 180));
  for (int a = 0; a < 1800; ++a) {
    const float azimuth = float(a * 0.2 * kPi / 180 - kPi);
    for (int ring = 0; ring < 16; ++ring) {
      const float range = 0.5f + 25.0f * u(rng);
      xyz.push_back(range * std::cos(azimuth));
      xyz.push_back(range * std::sin(azimuth));
      xyz.push_back(range * std::tan(table[ring]));
      rings.push_back(static_cast<std::uint16_t>(ring));
    }
  }
  return xyz;
}

}  // namespace

PolicyLatency measure_policy(const std::string& path, int calls, int batch, double seconds) {
  char error[512];
  std::unique_ptr<usv_policy, void (*)(usv_policy*)> p(
      usv_policy_load(path.c_str(), error, sizeof error), usv_policy_free);
  if (!p) throw InputError(error);
  PolicyLatency r;
  r.parameters = usv_policy_parameter_count(p.get());
  r.obs_dim = usv_policy_obs_dim(p.get());
  const int d = r.obs_dim;
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> obs(static_cast<std::size_t>(batch) * d);
  for (float& v : obs) v = u(rng);
  std::vector<float> actions(2 * static_cast<std::size_t>(batch));

  // single observations, cycling through the batch so the inputs vary
  std::vector<double> us;
  us.reserve(calls);
  for (int i = 0; i < calls / 10 + 10; ++i) {
    usv_policy_act(p.get(), &obs[static_cast<std::size_t>(i % batch) * d], actions.data());
  }
  for (int i = 0; i < calls; ++i) {
    const auto t0 = Clock::now();
    usv_policy_act(p.get(), &obs[static_cast<std::size_t>(i % batch) * d], actions.data());
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  r.act_calls = calls;
  r.act_p50_us = percentile(us, 0.5);
  r.act_p99_us = percentile(us, 0.99);

  r.batch = batch;
  const Repeats batches = timed_repeats(
      [&](long long k) {
        for (long long i = 0; i < k; ++i) {
          usv_policy_act_batch(p.get(), obs.data(), batch, actions.data());
        }
      },
      seconds, 0, 3);
  r.batch_actions_per_s =
      static_cast<double>(batches.steps) * batch / percentile(batches.seconds, 0.5);

  if (usv_policy_has_observation_contract(p.get())) {
    std::vector<std::uint16_t> rings;
    std::vector<float> table;
    std::vector<float> xyz = vlp16_revolution(rings, table);
    // interleave as a PointCloud2 of x, y, z, ring (16 bytes per point)
    struct Point {
      float x, y, z;
      std::uint16_t ring, pad;
    };
    std::vector<Point> points(rings.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      points[i] = Point{xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2], rings[i], 0};
    }
    const usv_policy_point_cloud cloud{
        points.data(), points.size(), sizeof(Point), 0, offsetof(Point, ring), table.data(), 16};
    const usv_policy_navigation nav{0, 0, 0.2, 1.0, 0.05, 12, 4};
    std::vector<float> observation(d);
    std::vector<double> cloud_us;
    const int repeats = std::max(20, calls / 20);
    for (int i = 0; i < repeats + 5; ++i) {
      const auto t0 = Clock::now();
      if (usv_policy_observe(p.get(), &cloud, &nav, observation.data()) != 0) {
        throw InputError(path + ": " + usv_policy_last_error(p.get()));
      }
      if (i >= 5) {
        cloud_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
      }
    }
    r.cloud_points = static_cast<int>(points.size());
    r.pointcloud_obs_us = percentile(cloud_us, 0.5);
    r.pointcloud_obs_p99_us = percentile(cloud_us, 0.99);
  }
  return r;
}

}  // namespace usv::bench

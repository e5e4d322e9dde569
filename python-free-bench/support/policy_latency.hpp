#pragma once
// Deployment latency of libusvpolicy (docs/benchmarks.md#deployment): one observation to one
// action, a batch's throughput, and a full VLP-16 revolution to an observation, on one thread.

#include <string>

namespace usv::bench {

struct PolicyLatency {
  long long parameters = 0;
  int obs_dim = 0;
  int act_calls = 0;               // single-observation calls timed one by one
  double act_p50_us = 0;           // [us] median of usv_policy_act
  double act_p99_us = 0;           // [us] 99th percentile
  int batch = 0;                   // observations per usv_policy_act_batch call
  double batch_actions_per_s = 0;  // median over repeats
  int cloud_points = 0;            // points of the synthetic revolution
  double pointcloud_obs_us = 0;    // [us] median of usv_policy_observe on it
  double pointcloud_obs_p99_us = 0;
};

/// Measures the policy file at `path` (needs the observation contract for the point cloud):
/// `calls` timed single actions, batches of `batch` for at least `seconds`, and `calls` / 20
/// timed observations of a 16 x 1,800-point revolution (0.2 degree azimuth steps).
PolicyLatency measure_policy(const std::string& path, int calls, int batch, double seconds);

}  // namespace usv::bench

// usv_policy_observe: a real lidar's point cloud and the boat's navigation state to the policy's
// observation, as BatchEnv::Impl::observe builds it from the engine's beams (engine/src/env,
// engine/src/sensors/lidar.cpp; docs/deployment.md#observation-contract).
//
// The engine casts beams at the centres of equal slices of the fan and pools the shortest
// horizontal range per sector; a point that lies in a beam's slice is that beam's return, so
// the shortest horizontal range of the points per sector is the same minimum. The engine's
// height rule (a beam meets the water at its ring's reach and passes over low obstacles) is
// what a real sensor does physically; here it drops what would be water: points below the
// surface and points at or beyond the ring's reach.
#include "handle.hpp"
#include "usv_policy.h"

#include "usv/fast_math.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace {

constexpr int kMaxRingNumbers = 256;

// For each sensor ring number, the observed ring it feeds (-1: none); false if a table is bad.
bool ring_map(const usv::deploy::Contract& c, const usv_policy_point_cloud& cloud,
              signed char* map) {
  if (cloud.ring_elevations == nullptr || cloud.num_ring_elevations > kMaxRingNumbers) {
    return false;
  }
  for (std::uint32_t n = 0; n < cloud.num_ring_elevations; ++n) {
    map[n] = -1;
    for (int k = 0; k < c.rings; ++k) {
      if (std::fabs(cloud.ring_elevations[n] - c.elevation[k]) <= usv::deploy::kRingTolerance) {
        map[n] = static_cast<signed char>(k);
      }
    }
  }
  return true;
}

}  // namespace

extern "C" int usv_policy_observe(usv_policy* p, const usv_policy_point_cloud* cloud,
                                  const usv_policy_navigation* nav, float* observation) {
  if (p == nullptr) return -1;
  const usv::deploy::Contract& c = p->image.contract;
  if (!c.present) {
    return p->fail(
        "usv_policy_observe: the policy file has no observation contract (a version-1 "
        "file: save it again with this build's usv)");
  }
  if (cloud == nullptr || nav == nullptr || observation == nullptr ||
      (cloud->data == nullptr && cloud->count > 0)) {
    return p->fail("usv_policy_observe: NULL argument");
  }
  const bool by_number = cloud->ring_offset >= 0;
  if (cloud->x_offset + 12 > cloud->point_step ||
      (by_number && static_cast<std::size_t>(cloud->ring_offset) + 2 > cloud->point_step)) {
    return p->fail(
        "usv_policy_observe: x, y, z (12 bytes) or the ring (2 bytes) do not fit in "
        "point_step");
  }
  signed char map[kMaxRingNumbers];
  if (by_number && !ring_map(c, *cloud, map)) {
    return p->fail("usv_policy_observe: ring_offset given without ring_elevations (at most 256)");
  }
  using usv::Real;
  float* features = p->features.data();
  std::fill(p->features.begin(), p->features.end(), c.max_range);
  const int pooled_beams = c.sectors * c.beams_per_sector;
  const auto* base = static_cast<const unsigned char*>(cloud->data);
  for (std::size_t i = 0; i < cloud->count; ++i) {
    const unsigned char* point = base + i * cloud->point_step;
    float xyz[3];
    std::memcpy(xyz, point + cloud->x_offset, sizeof xyz);
    const float x = xyz[0], y = xyz[1], z = xyz[2];
    const float rho = std::sqrt(x * x + y * y);
    // also drops NaN points, and points at an infinite or NaN height
    if (!(rho > 0) || !std::isfinite(z) || c.mount_height + z < 0) continue;
    int k = -1;
    if (by_number) {
      std::uint16_t ring;
      std::memcpy(&ring, point + cloud->ring_offset, sizeof ring);
      if (ring >= cloud->num_ring_elevations) continue;
      k = map[ring];
    } else {
      const float slope = z / rho;
      for (int r = 0; r < c.rings; ++r) {
        if (slope >= c.slope_low[r] && slope <= c.slope_high[r]) k = r;
      }
    }
    if (k < 0 || !(rho < c.reach[k]) || !(rho < c.max_range)) continue;
    const float azimuth = usv::math::atan2(y, x);
    const int beam = static_cast<int>(std::floor((azimuth - c.fan_edge) / c.spacing));
    if (beam < 0 || beam >= pooled_beams) continue;
    float& f = features[k * c.sectors + beam / c.beams_per_sector];
    f = std::min(f, rho);
  }
  // BatchEnv::Impl::observe's navigation entries, with the same float operations; the world
  // frame differences are taken in double first, so far-from-origin coordinates (UTM) keep
  // their precision
  const Real dx = static_cast<Real>(nav->goal_x - nav->x);
  const Real dy = static_cast<Real>(nav->goal_y - nav->y);
  const Real psi = static_cast<Real>(nav->heading);
  const float* scale = c.scale;
  observation[0] = std::sqrt(dx * dx + dy * dy) * scale[0];
  observation[1] = usv::math::wrap_angle<Real>(usv::math::atan2(dy, dx) - psi) * scale[1];
  observation[2] = static_cast<Real>(nav->surge) * scale[2];
  observation[3] = static_cast<Real>(nav->yaw_rate) * scale[3];
  const int n = c.rings * c.sectors;
  for (int f = 0; f < n; ++f) observation[4 + f] = features[f] * scale[4];
  // a traffic policy's channel: no targets until usv_policy_observe_targets lists them
  std::fill(observation + 4 + n, observation + p->image.net.obs_dim, 0.0f);
  p->error[0] = '\0';
  return 0;
}

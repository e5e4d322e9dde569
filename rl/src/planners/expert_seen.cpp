// The view-limited expert's map of returns (expert_seen.hpp).
#include "planners/expert_seen.hpp"

#include <algorithm>
#include <cmath>

namespace usv::rl::expert {
namespace {

// A cell well under the boat's clearance (the field inflates by 1 m): two returns this close are
// the same surface to the planner, so a buoy of 0.3 m is a handful of points, a fence a few
// hundred.
constexpr double kSeenCell = 0.2;      // [m]
constexpr double kPointRadius = 0.05;  // [m] a return's footprint: the surface point and a margin
// Returns within this gap of a vessel's hull are the vessel's: it is tracked by its position and
// velocity (the target channel), and a trail of its returns would wall off water it has left.
constexpr double kVesselMargin = 0.5;  // [m]

std::int64_t cell_key(double x, double y) {
  const auto i = static_cast<std::int64_t>(std::floor(x / kSeenCell));
  const auto j = static_cast<std::int64_t>(std::floor(y / kSeenCell));
  return (i << 32) ^ (j & 0xffffffff);
}

bool on_vessel(const std::vector<Vessel>& vessels, double x, double y) {
  for (const Vessel& vessel : vessels) {
    const Footprint& v = vessel.hull;
    const double reach = v.bound + kVesselMargin;
    if ((x - v.x) * (x - v.x) + (y - v.y) * (y - v.y) > reach * reach) continue;
    if (footprint_gap(v, v.x, v.y, x, y) < kVesselMargin) return true;
  }
  return false;
}

}  // namespace

void SeenMap::clear() {
  cells_.clear();
  points_.clear();
}

bool SeenMap::add_scan(const ScanGeometry& lidar, const float* ranges, double x, double y,
                       double psi, const std::vector<Vessel>& vessels) {
  const int beams = static_cast<int>(lidar.beam_angles.size());
  const double no_return = lidar.max_range * (1 - 1e-6);
  bool added = false;
  for (int ring = 0; ring < lidar.rings; ++ring) {
    for (int b = 0; b < beams; ++b) {
      const double range = ranges[ring * beams + b];
      if (!(range < no_return)) continue;
      const double angle = psi + lidar.beam_angles[b];
      const double px = x + range * std::cos(angle), py = y + range * std::sin(angle);
      const std::int64_t key = cell_key(px, py);
      const auto at = std::lower_bound(cells_.begin(), cells_.end(), key);
      if (at != cells_.end() && *at == key) continue;
      if (on_vessel(vessels, px, py)) continue;
      cells_.insert(at, key);
      Footprint f;
      f.kind = ObstacleKind::kBuoy;
      f.x = px, f.y = py;
      f.radius = f.bound = kPointRadius;
      points_.push_back(f);
      added = true;
    }
  }
  return added;
}

}  // namespace usv::rl::expert

#pragma once
// What a view-limited expert knows of a world's layout
// (docs/demos.md#where-demonstrations-come-from): the lidar returns of the episode so far,
// accumulated in the world frame, one point per cell of a fine grid, each planned around as a small
// footprint; water never seen is taken to be free (optimistic), so the plan is one a student that
// remembers what it saw could also make.

#include "planners/expert_planner.hpp"
#include "planners/expert_traffic.hpp"

#include <cstdint>
#include <vector>

namespace usv::rl::expert {

/// The boat's lidar as the seen map reads it: beam angles from the bow [rad] and the range of
/// "no return" [m] (also where a beam meets the water).
struct ScanGeometry {
  std::vector<float> beam_angles;  // (beams) [rad], counter-clockwise from the bow
  int rings = 0;
  double max_range = 0;  // [m]
};

class SeenMap {
 public:
  /// Forgets everything: a new episode.
  void clear();
  /// Adds the returns of one scan (`ranges` [rings x beams] [m], horizontal, from a lidar at
  /// (x, y) with heading psi) except those on a moving vessel of `vessels` (tracked apart);
  /// true when a cell not seen before got a return.
  bool add_scan(const ScanGeometry& lidar, const float* ranges, double x, double y, double psi,
                const std::vector<Vessel>& vessels);
  /// One footprint per cell that returned: the first return's point, as a small buoy.
  const std::vector<Footprint>& footprints() const { return points_; }

 private:
  std::vector<std::int64_t> cells_;  // sorted keys of the cells that returned
  std::vector<Footprint> points_;
};

}  // namespace usv::rl::expert

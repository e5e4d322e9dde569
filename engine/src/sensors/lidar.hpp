#pragma once
// 2D ray casting of each lidar ring against the obstacles' cross-sections with height gating,
// and the sector pooling of Sec. 3.4 (docs/scenario-format.md#lidar-required).

#include "geometry/ray.hpp"
#include "geometry/shapes.hpp"

#include "usv/scenario.hpp"
#include "usv/state.hpp"

#include <vector>

namespace usv::detail {

/// Compiled lidar: beam directions in the lidar frame (x forward), ring slopes and the range at
/// which each ring's beams reach the water.
struct LidarModel {
  int num_rings = 0;
  int beams = 0;    // per ring
  int sectors = 0;  // per ring
  int beams_per_sector = 0;
  Real max_range = 0;            // [m]
  Real mount_height = 0;         // [m]
  Real noise_sigma = 0;          // [m]
  Real first_angle = 0;          // [rad] of beam 0, measured CCW from the bow
  Real spacing = 0;              // [rad]
  std::vector<Real> ring_slope;  // tan(elevation)
  std::vector<Real> ring_limit;  // [m] min(max_range, range where the beam meets the water)
  AlignedVector<Real> beam_cos, beam_sin;
};

LidarModel compile_lidar(const LidarSpec& spec);

/// A scan in progress: beam ranges [rings x beams] that hold max_range everywhere except inside
/// the windows of the obstacles cast this time, which is all that pooling and clearing touch.
struct LidarScan {
  AlignedVector<Real> ranges;  // (rings x beams) [m]
  AlignedVector<Real> noisy;   // (rings x beams) [m] ranges with noise on the returns
  std::vector<int> window_first, window_last;  // beam windows touched (same for every ring)
  AlignedVector<Real> enter, exit;             // (beams) [m] scratch of one obstacle
  AlignedVector<Real> distance;                // (kMaxWorldObstacles) [m] scratch of a cast
};

/// Allocates a scan with every beam at max_range, with room for the windows of a world's
/// obstacle slots and `scene_windows` more (a static scene's elements in reach).
LidarScan make_scan(const LidarModel& lidar, int scene_windows = 0);

/// Noise-free horizontal range of every beam of every ring from a lidar at (x, y) with heading
/// psi; max_range where a beam returns nothing (no obstacle, or it reached the water first).
/// Each obstacle is tested only against the beams inside its bounding circle's angular window,
/// so the cost grows with what is near, not with the beam count. The scan must be clear.
void cast_lidar(const LidarModel& lidar, const ObstacleView& obstacles, Real x, Real y, Real psi,
                LidarScan& scan);

/// The beams [first, last] that a footprint's bounding circle of radius `bound` [m], centred at
/// (ox, oy) in the lidar frame `distance` [m] away, can cross; false when it lies beyond the
/// range or outside the fan.
bool beam_window(const LidarModel& lidar, Real ox, Real oy, Real distance, Real bound, int& first,
                 int& last);

/// Entry and exit ranges [count] of the beams [first, first + count) through a circle of squared
/// radius `radius_sq` centred at (ox, oy) in the lidar frame; max_range for a miss.
void circle_crossings(const LidarModel& lidar, Real ox, Real oy, Real radius_sq, int first,
                      int count, Real* enter, Real* exit);

/// Lowers the rings' ranges of the beams [first, first + count) to where each beam meets a
/// footprint of `height` [m] (gate_height on scan.enter / scan.exit [count], the window's
/// crossings), and records the window.
void gate_window(const LidarModel& lidar, Real distance, Real bound, Real height, int first,
                 int count, LidarScan& scan);

/// Sorts the scan's windows and merges overlapping ones, so every beam is visited at most once.
void merge_windows(LidarScan& scan);

/// Minimum over the beams of each sector [rings x sectors] of `ranges` (the scan's ranges or
/// noisy), visiting only the scan's windows.
void pool_sectors(const LidarModel& lidar, const LidarScan& scan, const Real* ranges,
                  Real* features);

/// Perturbs every return inside the windows by N(0, sigma^2) [m], clipped to [0, max_range], into
/// scan.noisy; `normal` draws standard normals.
template <class Normal>
void add_noise(const LidarModel& lidar, Real sigma, LidarScan& scan, Normal&& normal) {
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int b = scan.window_first[w]; b <= scan.window_last[w]; ++b) {
        const int i = k * lidar.beams + b;
        const Real r = scan.ranges[i];
        Real noisy = r;
        if (r < lidar.max_range) {
          noisy = r + sigma * static_cast<Real>(normal());
          noisy = noisy < 0 ? Real(0) : (noisy > lidar.max_range ? lidar.max_range : noisy);
        }
        scan.noisy[i] = noisy;
      }
    }
  }
}

/// Restores the windows of `scan` to max_range, ready for the next cast.
void clear_scan(const LidarModel& lidar, LidarScan& scan);

/// The height rule: a ring beam that crosses a footprint over [enter, exit] hits the side at
/// `enter` if its height there is within [0, height], or the top where its height equals the top;
/// returns the hit range or `limit` (no return) otherwise.
inline Real gate_height(Real enter, Real exit, Real height, Real mount_height, Real slope,
                        Real limit) {
  const Real z_enter = mount_height + enter * slope;
  Real hit = limit;
  if (enter < limit && z_enter <= height) hit = enter;
  if (z_enter > height && slope < 0) {
    const Real top = (height - mount_height) / slope;
    if (top <= exit && top < limit) hit = top;
  }
  return hit;
}

}  // namespace usv::detail

// The lidar against a static scene: the elements in reach, from the grid, each cast through its
// beam window like a world's own obstacles (sensors/lidar.cpp); convex pieces by Cyrus-Beck
// clipping of every beam against their edges' half-planes (Cyrus & Beck, "Generalized two- and
// three-dimensional clipping", Computers & Graphics 3, 1978), which gives the entry and exit
// ranges that the height rule needs.
#include "scene/scene_lidar.hpp"

#include "geometry/ray.hpp"

#include "usv/fast_math.hpp"

#include <cmath>

namespace usv::detail {
namespace {

// Entry and exit of every window beam through piece e; (max_range, max_range) for a miss.
void convex_crossings(const LidarModel& lidar, const StaticScene& scene, const SceneElement& e,
                      Real x, Real y, Real cos_psi, Real sin_psi, int first, int count, Real* enter,
                      Real* exit) {
  constexpr Real kFar = Real(1e30);
  for (int j = 0; j < count; ++j) enter[j] = 0, exit[j] = kFar;
  for (int k = e.first_edge; k < e.first_edge + e.num_edges; ++k) {
    // the edge's normal in the lidar frame and the lidar's signed distance inside its line
    const Real nx = scene.edge_nx[k] * cos_psi + scene.edge_ny[k] * sin_psi;
    const Real ny = -scene.edge_nx[k] * sin_psi + scene.edge_ny[k] * cos_psi;
    const Real inside = scene.edge_c[k] - (scene.edge_nx[k] * x + scene.edge_ny[k] * y);
#pragma omp simd
    for (int j = 0; j < count; ++j) {
      const Real along = nx * lidar.beam_cos[first + j] + ny * lidar.beam_sin[first + j];
      const Real t = inside / along;
      // along > 0: the beam leaves this half-plane at t; along < 0: it enters at t; parallel:
      // it is inside throughout, or never (inside < 0)
      exit[j] = along > 0 && t < exit[j] ? t : exit[j];
      enter[j] = along < 0 && t > enter[j] ? t : enter[j];
      exit[j] = along == 0 && inside < 0 ? Real(-1) : exit[j];
    }
  }
#pragma omp simd
  for (int j = 0; j < count; ++j) {
    const bool crosses = enter[j] <= exit[j] && exit[j] >= 0;
    enter[j] = crosses ? enter[j] : lidar.max_range;
    exit[j] = crosses ? exit[j] : lidar.max_range;
  }
}

// Entry and exit of every window beam through box e centred at (ox, oy) in the lidar frame: the
// slab test of geometry/ray.cpp without branches, so the loop over beams vectorises (a beam
// parallel to a side gives infinite slab bounds, which the min and max absorb).
void box_crossings(const LidarModel& lidar, const SceneElement& e, Real ox, Real oy, Real psi,
                   int first, int count, Real* enter, Real* exit) {
  Real cos_yaw, sin_yaw;
  math::sincos<Real>(e.yaw - psi, sin_yaw, cos_yaw);
  const Real px = -(ox * cos_yaw + oy * sin_yaw), py = -(-ox * sin_yaw + oy * cos_yaw);
  const Real hx = e.footprint.half_length, hy = e.footprint.half_width;
#pragma omp simd
  for (int j = 0; j < count; ++j) {
    const Real c = lidar.beam_cos[first + j], s = lidar.beam_sin[first + j];
    const Real dx = c * cos_yaw + s * sin_yaw, dy = -c * sin_yaw + s * cos_yaw;
    const Real ix = Real(1) / dx, iy = Real(1) / dy;
    const Real ax = (-hx - px) * ix, bx = (hx - px) * ix;
    const Real ay = (-hy - py) * iy, by = (hy - py) * iy;
    const Real lo_x = ax < bx ? ax : bx, hi_x = ax < bx ? bx : ax;
    const Real lo_y = ay < by ? ay : by, hi_y = ay < by ? by : ay;
    Real in = lo_x > lo_y ? lo_x : lo_y;
    const Real out = hi_x < hi_y ? hi_x : hi_y;
    in = in > 0 ? in : Real(0);
    const bool crosses = in <= out;
    enter[j] = crosses ? in : lidar.max_range;
    exit[j] = crosses ? out : lidar.max_range;
  }
}

// Whether any ring can return from a footprint of `height` [m] whose nearest point is `near`
// [m] away: a downward ring until it meets the water, a level or rising one only where it
// still passes below the top (gate_height's two rules), with gate_window's millimetre of
// margin. A chart holds many low reefs and buoys that only the downward rings see, and only
// within a few metres.
bool any_ring_reaches(const LidarModel& lidar, Real near, Real height) {
  for (int k = 0; k < lidar.num_rings; ++k) {
    if (near >= lidar.ring_limit[k]) continue;
    const Real slope = lidar.ring_slope[k];
    if (slope < 0 || lidar.mount_height + near * slope <= height + Real(1e-3)) return true;
  }
  return false;
}

}  // namespace

void cast_scene(const LidarModel& lidar, const StaticScene& scene, Real x, Real y, Real psi,
                SceneQuery& query, LidarScan& scan, bool use_index) {
  const Real r = lidar.max_range;
  if (!use_index || std::fabs(lidar.first_angle) >= Real(kPi / 2)) {
    gather_elements(scene, x, y, r, query, use_index);
  } else {
    // a fan within 180 degrees looks into the half-disc ahead: gather its bounding box
    Real s, c;
    math::sincos<Real>(psi, s, c);
    const Real x0 = c <= 0 ? -r : -r * std::fabs(s), x1 = c >= 0 ? r : r * std::fabs(s);
    const Real y0 = s <= 0 ? -r : -r * std::fabs(c), y1 = s >= 0 ? r : r * std::fabs(c);
    gather_rectangle(scene, x + x0, y + y0, x + x1, y + y1, query);
  }
  cast_elements(lidar, scene, x, y, psi, query.candidates.data(),
                static_cast<int>(query.candidates.size()), scan);
}

void cast_elements(const LidarModel& lidar, const StaticScene& scene, Real x, Real y, Real psi,
                   const SceneListing* candidates, int count, LidarScan& scan) {
  if (count == 0) return;
  Real sin_psi, cos_psi;
  math::sincos<Real>(psi, sin_psi, cos_psi);
  Real* enter = scan.enter.data();
  Real* exit = scan.exit.data();
  // when every beam points forward of the beam, nothing abaft the lidar's athwartship line
  // can return (the 180-degree fan's outermost beams are half a spacing inside it)
  const bool behind_is_outside = std::fabs(lidar.first_angle) < Real(kPi / 2);
  for (const SceneListing* it = candidates; it != candidates + count; ++it) {
    const SceneListing& l = *it;
    const Real wx = l.x - x, wy = l.y - y;
    const Real ox = wx * cos_psi + wy * sin_psi;
    const Real oy = -wx * sin_psi + wy * cos_psi;
    const Real bound = l.bound;
    if (ox + bound < 0 && behind_is_outside) continue;  // wholly abaft the beam
    const Real distance = std::sqrt(ox * ox + oy * oy);
    if (!any_ring_reaches(lidar, distance - bound > 0 ? distance - bound : Real(0), l.height)) {
      continue;
    }
    int first, last;
    if (!beam_window(lidar, ox, oy, distance, bound, first, last)) continue;
    const int beams = last - first + 1;
    switch (l.shape) {
      case SceneShape::kConvex:
        convex_crossings(lidar, scene, scene.elements[l.element], x, y, cos_psi, sin_psi, first,
                         beams, enter, exit);
        break;
      case SceneShape::kBox:
        box_crossings(lidar, scene.elements[l.element], ox, oy, psi, first, beams, enter, exit);
        break;
      case SceneShape::kCylinder:  // a cylinder's bounding circle is itself
        circle_crossings(lidar, ox, oy, bound * bound, first, beams, enter, exit);
        break;
    }
    gate_window(lidar, distance, bound, l.height, first, beams, scan);
  }
  merge_windows(scan);
}

}  // namespace usv::detail

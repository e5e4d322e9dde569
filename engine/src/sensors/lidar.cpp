#include "sensors/lidar.hpp"

#include "usv/fast_math.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {

LidarModel compile_lidar(const LidarSpec& spec) {
  LidarModel l;
  l.num_rings = static_cast<int>(spec.ring_elevations.size());
  l.beams = static_cast<int>(std::lround(spec.fan / spec.beam_spacing));
  l.sectors = spec.sectors;
  l.beams_per_sector = l.beams / l.sectors;
  l.max_range = static_cast<Real>(spec.max_range);
  l.mount_height = static_cast<Real>(spec.mount_height);
  l.noise_sigma = static_cast<Real>(std::sqrt(spec.noise_variance));
  l.spacing = static_cast<Real>(spec.beam_spacing);
  // beams at the centres of equal slices of the fan, from starboard (-fan/2) to port
  l.first_angle = static_cast<Real>(-0.5 * spec.fan + 0.5 * spec.beam_spacing);
  for (const double elevation : spec.ring_elevations) {
    const double slope = std::tan(elevation);
    double limit = spec.max_range;
    if (slope < 0) limit = std::min(limit, spec.mount_height / -slope);
    l.ring_slope.push_back(static_cast<Real>(slope));
    l.ring_limit.push_back(static_cast<Real>(limit));
  }
  for (int b = 0; b < l.beams; ++b) {
    const double angle = -0.5 * spec.fan + (b + 0.5) * spec.beam_spacing;
    l.beam_cos.push_back(static_cast<Real>(std::cos(angle)));
    l.beam_sin.push_back(static_cast<Real>(std::sin(angle)));
  }
  return l;
}

LidarScan make_scan(const LidarModel& lidar, int scene_windows) {
  LidarScan scan;
  scan.ranges.assign(static_cast<std::size_t>(lidar.num_rings) * lidar.beams, lidar.max_range);
  scan.noisy = scan.ranges;
  scan.enter.assign(lidar.beams, 0);
  scan.exit.assign(lidar.beams, 0);
  scan.distance.assign(kMaxWorldObstacles, 0);
  scan.window_first.reserve(kMaxWorldObstacles + scene_windows);
  scan.window_last.reserve(kMaxWorldObstacles + scene_windows);
  return scan;
}

void merge_windows(LidarScan& scan) {
  const std::size_t n = scan.window_first.size();
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort: a handful of windows
    for (std::size_t j = i; j > 0 && scan.window_first[j] < scan.window_first[j - 1]; --j) {
      std::swap(scan.window_first[j], scan.window_first[j - 1]);
      std::swap(scan.window_last[j], scan.window_last[j - 1]);
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (kept > 0 && scan.window_first[i] <= scan.window_last[kept - 1] + 1) {
      scan.window_last[kept - 1] = std::max(scan.window_last[kept - 1], scan.window_last[i]);
    } else {
      scan.window_first[kept] = scan.window_first[i];
      scan.window_last[kept] = scan.window_last[i];
      ++kept;
    }
  }
  scan.window_first.resize(kept);
  scan.window_last.resize(kept);
}

void circle_crossings(const LidarModel& lidar, Real ox, Real oy, Real radius_sq, int first,
                      int count, Real* enter, Real* exit) {
#pragma omp simd
  for (int j = 0; j < count; ++j) {
    Real in, out;
    const bool crosses = ray_circle(ox, oy, radius_sq, lidar.beam_cos[first + j],
                                    lidar.beam_sin[first + j], in, out);
    enter[j] = crosses ? in : lidar.max_range;
    exit[j] = crosses ? out : lidar.max_range;
  }
}

bool beam_window(const LidarModel& lidar, Real ox, Real oy, Real distance, Real bound, int& first,
                 int& last) {
  if (distance - bound >= lidar.max_range) return false;
  first = 0, last = lidar.beams - 1;
  if (distance <= bound) return true;
  const Real half_fan = -lidar.first_angle + Real(0.5) * lidar.spacing;
  const Real bearing = math::atan2(oy, ox);
  const Real ratio = bound / distance;
  const Real half = math::atan2(ratio, std::sqrt(Real(1) - ratio * ratio)) + Real(1e-4);
  if (std::fabs(bearing) - half > half_fan) return false;
  first = std::max(
      0, static_cast<int>(std::floor((bearing - half - lidar.first_angle) / lidar.spacing)));
  last =
      std::min(lidar.beams - 1,
               static_cast<int>(std::ceil((bearing + half - lidar.first_angle) / lidar.spacing)));
  return first <= last;
}

namespace {
constexpr Real kClear = Real(1e-3);  // [m]
}  // namespace

void gate_window(const LidarModel& lidar, Real distance, Real bound, Real height, int first,
                 int count, LidarScan& scan) {
  scan.window_first.push_back(first);
  scan.window_last.push_back(first + count - 1);
  const Real* enter = scan.enter.data();
  const Real* exit = scan.exit.data();
  const Real near = distance - bound;
  for (int k = 0; k < lidar.num_rings; ++k) {
    // downward rings meet the water within a few metres: farther obstacles are out of reach;
    // a level or rising ring passes over what is lower than it is at the nearest point (a
    // millimetre clear, far beyond the rounding of the crossing ranges)
    if (near >= lidar.ring_limit[k]) continue;
    const Real slope = lidar.ring_slope[k], limit = lidar.ring_limit[k];
    if (slope >= 0 && lidar.mount_height + (near > 0 ? near : Real(0)) * slope > height + kClear) {
      continue;
    }
    Real* range = scan.ranges.data() + k * lidar.beams + first;
#pragma omp simd
    for (int j = 0; j < count; ++j) {
      const Real hit = gate_height(enter[j], exit[j], height, lidar.mount_height, slope, limit);
      range[j] = hit < limit && hit < range[j] ? hit : range[j];  // limit means no return
    }
  }
}

void cast_lidar(const LidarModel& lidar, const ObstacleView& obstacles, Real x, Real y, Real psi,
                LidarScan& scan) {
  scan.window_first.clear();
  scan.window_last.clear();
  Real sin_psi, cos_psi;
  math::sincos<Real>(psi, sin_psi, cos_psi);
  // every obstacle's distance first, in one loop the compiler vectorises: most are out of
  // range, and a layout of a few dozen costs little more than a handful
  Real* distances = scan.distance.data();
#pragma omp simd
  for (int i = 0; i < obstacles.count; ++i) {
    const Real wx = obstacles.x[i] - x, wy = obstacles.y[i] - y;
    const Real ox = wx * cos_psi + wy * sin_psi;
    const Real oy = -wx * sin_psi + wy * cos_psi;
    distances[i] = std::sqrt(ox * ox + oy * oy);
  }
  for (int i = 0; i < obstacles.count; ++i) {
    const ObstacleShape& shape = obstacles.shapes[i];
    const Real distance = distances[i];
    if (distance - shape.bound_radius >= lidar.max_range) continue;
    // obstacle centre in the lidar frame
    const Real wx = obstacles.x[i] - x, wy = obstacles.y[i] - y;
    const Real ox = wx * cos_psi + wy * sin_psi;
    const Real oy = -wx * sin_psi + wy * cos_psi;
    int first, last;
    if (!beam_window(lidar, ox, oy, distance, shape.bound_radius, first, last)) continue;
    // footprint crossings of the window's beams, then the height rule ring by ring: two flat
    // loops over the beams that the compiler vectorises
    const int count = last - first + 1;
    Real* enter = scan.enter.data();
    Real* exit = scan.exit.data();
    if (is_box(shape.kind)) {
      Real cos_yaw, sin_yaw;
      math::sincos<Real>(obstacles.yaw[i] - psi, sin_yaw, cos_yaw);
      for (int j = 0; j < count; ++j) {
        if (!ray_footprint(shape, ox, oy, cos_yaw, sin_yaw, lidar.beam_cos[first + j],
                           lidar.beam_sin[first + j], enter[j], exit[j])) {
          enter[j] = exit[j] = lidar.max_range;
        }
      }
    } else {
      circle_crossings(lidar, ox, oy, shape.radius * shape.radius, first, count, enter, exit);
    }
    gate_window(lidar, distance, shape.bound_radius, shape.height, first, count, scan);
  }
  merge_windows(scan);
}

void pool_sectors(const LidarModel& lidar, const LidarScan& scan, const Real* ranges,
                  Real* features) {
  const int per = lidar.beams_per_sector;
  std::fill_n(features, lidar.num_rings * lidar.sectors, lidar.max_range);
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    const int first_sector = scan.window_first[w] / per, last_sector = scan.window_last[w] / per;
    for (int k = 0; k < lidar.num_rings; ++k) {
      for (int s = first_sector; s <= last_sector; ++s) {
        const Real* beam = ranges + k * lidar.beams + s * per;
        Real m = features[k * lidar.sectors + s];
        for (int b = 0; b < per; ++b) m = std::min(m, beam[b]);
        features[k * lidar.sectors + s] = m;
      }
    }
  }
}

void clear_scan(const LidarModel& lidar, LidarScan& scan) {
  for (std::size_t w = 0; w < scan.window_first.size(); ++w) {
    const int first = scan.window_first[w], count = scan.window_last[w] - first + 1;
    for (int k = 0; k < lidar.num_rings; ++k) {
      std::fill_n(scan.ranges.data() + k * lidar.beams + first, count, lidar.max_range);
      std::fill_n(scan.noisy.data() + k * lidar.beams + first, count, lidar.max_range);
    }
  }
  scan.window_first.clear();
  scan.window_last.clear();
}

}  // namespace usv::detail

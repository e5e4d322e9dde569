#pragma once
// Ray-footprint intersection in the plane: the lidar's beams against cylinders and boxes.

#include "geometry/shapes.hpp"

#include <cmath>

namespace usv::detail {

/// Entry and exit ranges of a ray from the origin along (c, s) through a circle of squared
/// radius `radius_sq` centred at (ox, oy); false if it misses. Branch-free, so a loop over beams
/// vectorises; enter is clipped to 0 for an origin inside the circle.
inline bool ray_circle(Real ox, Real oy, Real radius_sq, Real c, Real s, Real& enter, Real& exit) {
  const Real along = ox * c + oy * s, across = ox * s - oy * c;
  const Real disc = radius_sq - across * across;
  const Real half_chord = std::sqrt(disc > 0 ? disc : Real(0));
  const Real in = along - half_chord;
  enter = in > 0 ? in : Real(0);
  exit = along + half_chord;
  return disc >= 0 && exit >= 0;
}

/// Horizontal entry and exit ranges of a ray from the origin along (c, s) through an obstacle
/// centred at (ox, oy) (lidar frame), with box yaw (cos_yaw, sin_yaw) in that frame; false if it
/// misses.
bool ray_footprint(const ObstacleShape& shape, Real ox, Real oy, Real cos_yaw, Real sin_yaw, Real c,
                   Real s, Real& enter, Real& exit);

}  // namespace usv::detail

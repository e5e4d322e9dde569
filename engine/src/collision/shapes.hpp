#pragma once
// FCL shapes are the one description of the scene's geometry: the hull box, cylinders for buoys
// and drums, boxes for reefs. The lidar's cross-sections and the Box2D oracle are derived from
// them; hull contact is decided by FCL with libccd as narrowphase.

#include "geometry/shapes.hpp"

#include "usv/scenario.hpp"

#include <fcl/narrowphase/collision.h>

#include <memory>
#include <vector>

namespace usv::detail {

/// Depth to which obstacles extend below the still water in the 3D shapes [m]; deeper than any
/// hull, so contact is decided by the horizontal footprints.
inline constexpr double kObstacleDepth = 1.0;

struct CollisionShapes {
  std::shared_ptr<fcl::CollisionGeometryd> hull;   // box L x B x height
  double hull_center_z = 0;                        // [m] hull box centre, z up from the water
  Real hull_bound_radius = 0;                      // [m] horizontal half-diagonal
  Real hull_half_length = 0, hull_half_width = 0;  // [m]
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> obstacles;
  std::vector<double> obstacle_center_z;
};

/// A pose at (x, y, z) rotated by yaw about z.
inline fcl::Transform3d fcl_pose(double x, double y, double z, double yaw) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.translation() = fcl::Vector3d(x, y, z);
  t.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return t;
}

/// Builds the FCL shapes of a scenario; `draft` is the hull's draft [m].
CollisionShapes make_collision_shapes(const ScenarioSpec& scenario, double draft);

/// The lidar's view of obstacle i, read back from its FCL shape.
ObstacleShape lidar_shape(const CollisionShapes& shapes, const ObstacleSpec& obstacle, int i);

/// Whether the hull at (x, y, psi) touches obstacle i at (ox, oy, yaw). FCL decides; bounding
/// circles and an exact, conservative footprint test first rule out the pairs that are apart.
/// `result` is caller-owned scratch, so a step allocates nothing once its capacity is reached.
bool hull_contact(const CollisionShapes& shapes, const ObstacleShape& obstacle, int i, Real x,
                  Real y, Real psi, Real ox, Real oy, Real yaw, fcl::CollisionResultd& result);
/// The same against an obstacle given by its own FCL geometry, centred `center_z` [m] above
/// the water (a generated obstacle's, resized in the caller's scratch).
bool hull_contact(const CollisionShapes& shapes, const ObstacleShape& obstacle,
                  const fcl::CollisionGeometryd& geometry, double center_z, Real x, Real y,
                  Real psi, Real ox, Real oy, Real yaw, fcl::CollisionResultd& result);

}  // namespace usv::detail

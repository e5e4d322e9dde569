#pragma once
// The straightforward reference lidar: every beam is a b2World::RayCast through Box2D's dynamic
// tree over the same shapes, each reported fixture then height-gated like the fast caster. Used
// by the tests as an oracle and by `usv bench env` as the design to beat.

#include "scene/static_scene.hpp"
#include "sensors/lidar.hpp"

#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace usv::detail {

class Box2dLidar {
 public:
  /// Bodies for the world's obstacle slots (`shapes`) and, with a scene, static bodies for its
  /// elements: circles, boxes, and the convex pieces as fans of triangles (Box2D's polygons
  /// hold at most 8 vertices; the height rule gives the same range on a fan as on the piece).
  Box2dLidar(const LidarModel& lidar, const std::vector<ObstacleShape>& shapes,
             const StaticScene* scene = nullptr);
  ~Box2dLidar();
  Box2dLidar(const Box2dLidar&) = delete;
  Box2dLidar& operator=(const Box2dLidar&) = delete;

  /// Moves the bodies to the obstacles' current poses.
  void set_poses(const ObstacleView& obstacles);
  /// Same contract as cast_lidar; every beam is cast, so the scan's window is the whole fan.
  void cast(Real x, Real y, Real psi, LidarScan& scan) const;

 private:
  const LidarModel& lidar_;
  std::vector<ObstacleShape> shapes_;
  std::vector<Real> heights_;  // (bodies) [m] the slots' obstacles, then the scene's elements
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;        // the slots'
  std::vector<b2Body*> scene_bodies_;  // the scene's, never moved
  struct Hit {
    void* fixture;  // b2Fixture
    float fraction;
  };
  mutable std::vector<Hit> hits_;  // reused between casts
};

}  // namespace usv::detail

#pragma once
// The straightforward reference lidar: every beam is a b2World::RayCast through Box2D's dynamic
// tree over the same shapes, each reported fixture then height-gated like the fast caster. Used
// by the tests as an oracle and by `usv bench env` as the design to beat.

#include "sensors/lidar.hpp"

#include <memory>
#include <vector>

class b2World;
class b2Body;

namespace usv::detail {

class Box2dLidar {
 public:
  Box2dLidar(const LidarModel& lidar, const std::vector<ObstacleShape>& shapes);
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
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;
  struct Hit {
    void* fixture;  // b2Fixture
    float fraction;
  };
  mutable std::vector<Hit> hits_;  // reused between casts
};

}  // namespace usv::detail

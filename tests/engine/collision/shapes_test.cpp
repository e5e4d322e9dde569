// Tests engine/src/collision/shapes.cpp: the lidar view read back from the FCL shapes, and hull
// contact (footprint pre-test + FCL) equal to a plain FCL query on random near-contact poses.
#include "collision/shapes.hpp"

#include "support/scenes.hpp"

#include <fcl/geometry/shape/box.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace usv::detail {
namespace {

TEST(CollisionShapes, LidarViewComesFromTheFclShapes) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(3, 3, 0.4, 0.7), test::reef(8, 8, 2.0, 1.0, 0.3, 0.1)};
  const CollisionShapes c = make_collision_shapes(s, 0.04);
  const ObstacleShape buoy = lidar_shape(c, s.obstacles[0], 0);
  const ObstacleShape reef = lidar_shape(c, s.obstacles[1], 1);
  EXPECT_FLOAT_EQ(buoy.radius, 0.4f);
  EXPECT_FLOAT_EQ(buoy.height, 0.7f);
  EXPECT_FLOAT_EQ(reef.half_length, 1.0f);
  EXPECT_FLOAT_EQ(reef.half_width, 0.5f);
  EXPECT_NEAR(reef.height, 0.1f, 1e-6);
  EXPECT_NEAR(reef.bound_radius, std::hypot(1.0, 0.5), 1e-6);
  EXPECT_EQ(dynamic_cast<const fcl::Boxd&>(*c.hull).side[0], s.vessel.hull.length);
}

TEST(CollisionShapes, HullContactEqualsPlainFcl) {
  ScenarioSpec s = test::open_water();
  s.obstacles = {test::buoy(0, 0, 0.3, 0.6), test::reef(0, 0, 2.0, 0.8, 0.0, 0.08)};
  const CollisionShapes c = make_collision_shapes(s, 0.04);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0, 1);
  fcl::CollisionResultd scratch;
  int contacts = 0, tested = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int i = trial % 2;
    const ObstacleShape shape = lidar_shape(c, s.obstacles[i], i);
    const double x = 3 * unit(random) - 1.5, y = 3 * unit(random) - 1.5;
    const double psi = 2 * kPi * unit(random), yaw = 2 * kPi * unit(random);
    const bool ours = hull_contact(c, shape, i, static_cast<Real>(x), static_cast<Real>(y),
                                   static_cast<Real>(psi), 0, 0, static_cast<Real>(yaw), scratch);
    fcl::CollisionRequestd request;
    request.gjk_solver_type = fcl::GJKSolverType::GST_LIBCCD;
    fcl::CollisionResultd plain;
    fcl::collide(c.hull.get(), fcl_pose(x, y, c.hull_center_z, static_cast<float>(psi)),
                 c.obstacles[i].get(),
                 fcl_pose(0, 0, c.obstacle_center_z[i], static_cast<float>(yaw)), request, plain);
    ASSERT_EQ(ours, plain.isCollision()) << "trial " << trial;
    contacts += ours;
    ++tested;
  }
  EXPECT_GT(contacts, tested / 10);
  EXPECT_LT(contacts, tested * 9 / 10);
}

}  // namespace
}  // namespace usv::detail

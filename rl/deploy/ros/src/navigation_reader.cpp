#include "navigation_reader.hpp"

#include <cmath>

namespace usv::ros_node {

double yaw_of(const geometry_msgs::Quaternion& q) {
  return std::atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z));
}

bool finite_odometry(const nav_msgs::Odometry& odom) {
  const auto& p = odom.pose.pose;
  const auto& t = odom.twist.twist;
  for (const double v : {p.position.x, p.position.y, p.orientation.x, p.orientation.y,
                         p.orientation.z, p.orientation.w, t.linear.x, t.angular.z}) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

usv_policy_navigation navigation_of(const nav_msgs::Odometry& odom, double goal_x, double goal_y) {
  const auto& p = odom.pose.pose;
  const auto& t = odom.twist.twist;
  return {p.position.x, p.position.y, yaw_of(p.orientation), t.linear.x, t.angular.z,
          goal_x,       goal_y};
}

}  // namespace usv::ros_node

#pragma once
// nav_msgs/Odometry read as libusvpolicy's navigation state: position and heading from the
// pose, surge and yaw rate from the body-frame twist (docs/deployment.md#topics).

#include "usv_policy.h"

#include <nav_msgs/Odometry.h>

namespace usv::ros_node {

/// Heading [rad] CCW from the frame's x axis: the yaw of a z-up quaternion.
double yaw_of(const geometry_msgs::Quaternion& q);

/// False if a field the node reads is NaN or infinite.
bool finite_odometry(const nav_msgs::Odometry& odom);

/// The boat's state for usv_policy_observe, with the goal (x, y) [m] in the odometry's frame.
usv_policy_navigation navigation_of(const nav_msgs::Odometry& odom, double goal_x, double goal_y);

}  // namespace usv::ros_node

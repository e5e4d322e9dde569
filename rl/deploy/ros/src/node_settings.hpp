#pragma once
// The node's parameters (docs/deployment.md#parameters) and the start-up checks of the policy
// file against what the node can feed it.

#include "cloud_reader.hpp"
#include "usv_policy.h"

#include <optional>
#include <ros/node_handle.h>
#include <stdexcept>
#include <string>

namespace usv::ros_node {

/// A parameter or policy file the node cannot start with; what() names it.
class SettingsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Goal {
  double x = 0, y = 0;  // [m] in the odometry's frame
};

struct NodeSettings {
  std::string policy;  // policy file (required)
  std::string cloud_topic = "velodyne_points", odom_topic = "odom", goal_topic = "goal";
  std::string actuator_topic = "usv/actuators", twist_topic = "cmd_vel";
  std::optional<Goal> goal;          // ~goal: [x, y] in place of the goal topic's first message
  double goal_radius = 1.0;          // [m] inside it the node holds zero push (Eq. 13's lambda)
  double input_timeout = 0.5;        // [s] of ROS time without a fresh pair: the safe command
  double sync_max_interval = 0.05;   // [s] cloud and odometry stamps at most this far apart
  int sync_queue = 10;               // messages per topic the synchroniser keeps
  double twist_linear_scale = 1.5;   // [m/s] linear.x at push 1
  double twist_angular_scale = 1.0;  // [rad/s] angular.z at turn 1 (> 0 to port)
  double diagnostics_period = 1.0;   // [s] of wall time between diagnostics
  std::string expected_layout;       // ~expected_layout: refuse a file of another layout
  CloudFormat cloud;
};

/// Reads the private parameters of `node`; throws SettingsError naming a bad or missing one.
NodeSettings read_settings(const ros::NodeHandle& node);

/// Throws SettingsError unless `policy` (loaded from `path`) can be fed by this node: it carries
/// the observation contract, its layout is settings.expected_layout when one is set, its
/// observation is the lidar and navigation entries alone (no target or memory channel), and
/// every ring it observes is within 0.5 degrees of one of the cloud's ring elevations.
void check_contract(const usv_policy* policy, const NodeSettings& settings);

}  // namespace usv::ros_node

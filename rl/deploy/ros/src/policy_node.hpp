#pragma once
// usv_policy_node's behaviour (docs/deployment.md#ros-node): the lidar cloud and the odometry
// paired by message_filters' approximate-time policy, as on the paper's boat (Sec. 4.4); for each
// pair one observation (usv_policy_observe) and one action (usv_policy_act), published as
// (push, turn) and as a twist with the cloud's stamp and frame. Whenever it cannot act (a cloud it
// cannot read, non-finite odometry, no goal, inputs older than the timeout) it publishes the
// safe command, zero push and zero turn, and says why on /diagnostics.

#include "latency_histogram.hpp"
#include "node_settings.hpp"

#include <cstdint>
#include <geometry_msgs/PoseStamped.h>
#include <memory>
#include <message_filters/subscriber.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <string>
#include <vector>

namespace usv::ros_node {

class PolicyNode {
 public:
  /// `policy` is owned by the caller and has passed check_contract.
  PolicyNode(ros::NodeHandle& node, NodeSettings settings, usv_policy* policy);

 private:
  using SyncPolicy =
      message_filters::sync_policies::ApproximateTime<sensor_msgs::PointCloud2, nav_msgs::Odometry>;
  enum Level : std::uint8_t { kOk = 0, kWarn = 1, kError = 2 };  // diagnostic_msgs levels

  void on_pair(const sensor_msgs::PointCloud2::ConstPtr& cloud,
               const nav_msgs::Odometry::ConstPtr& odom);
  void on_goal(const geometry_msgs::PoseStamped::ConstPtr& goal);
  void on_watchdog(const ros::TimerEvent&);
  /// The observation of a pair, or why it cannot be acted on ("").
  std::string observe(const sensor_msgs::PointCloud2& cloud, const nav_msgs::Odometry& odom,
                      bool& at_goal);
  /// Both command messages, with `header`: the answered cloud's stamp and frame, or for the
  /// watchdog's safe command the time now and no frame.
  void publish_command(const std_msgs::Header& header, float push, float turn);
  void hold_safe(const std_msgs::Header& header, Level level, const std::string& why);
  void set_status(Level level, const std::string& message);
  void publish_diagnostics();

  NodeSettings settings_;
  usv_policy* policy_;
  std::vector<float> observation_;  // [obs_dim]
  std::string goal_frame_;
  ros::Time goal_stamp_;  // of the goal message in use (zero: none, or the ~goal parameter)
  bool has_goal_ = false;
  Goal goal_;

  message_filters::Subscriber<sensor_msgs::PointCloud2> cloud_sub_;
  message_filters::Subscriber<nav_msgs::Odometry> odom_sub_;
  std::unique_ptr<message_filters::Synchronizer<SyncPolicy>> sync_;
  ros::Subscriber goal_sub_;
  ros::Publisher actuator_pub_, twist_pub_, diagnostics_pub_;
  ros::Timer watchdog_;
  ros::SteadyTimer diagnostics_timer_;
  ros::Time started_, last_input_;  // ROS time at the start and of the last fresh pair

  Level level_ = kOk;
  std::string message_ = "waiting for the first cloud and odometry";
  LatencyHistogram observe_us_, act_us_, publish_us_;
  std::int64_t actions_ = 0, safe_commands_ = 0, refused_clouds_ = 0;
  std::size_t last_non_finite_ = 0;
};

}  // namespace usv::ros_node

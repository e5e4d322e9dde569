#pragma once
// The ROS side of a software-in-the-loop run: a master (private unless given), simulated time,
// and per world a usv_policy_node in namespace /usv<w> with the bridge's publishers of its
// inputs and a subscriber of its commands; optionally a rosbag of everything that passes.

#include "ros_process.hpp"
#include "sil_run.hpp"

#include <chrono>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <map>
#include <memory>
#include <nav_msgs/Odometry.h>
#include <optional>
#include <ros/ros.h>
#include <rosbag/bag.h>
#include <sensor_msgs/PointCloud2.h>
#include <string>
#include <vector>

namespace usv::sil {

/// One world's node and the topics between it and the bridge.
/// The recording's goal radius [m] (std_msgs/Float64), for its replay.
inline constexpr const char* kGoalRadiusTopic = "/usv_sil/goal_radius";

struct WorldLink {
  std::string ns;  // "/usv<w>"
  ros::Publisher cloud, odom, goal;
  ros::Subscriber command;
  std::unique_ptr<ChildProcess> node;
  ros::Time expected;    // the stamp of the cloud awaiting an answer
  bool awaited = false;  // a cloud was published since the last wait
  bool answered = true;
  float push = 0, turn = 0;  // the last answer
  std::int64_t answers = 0;
  std::int64_t safe_answers = 0;  // answers of zero push and turn (refused, or at the goal)
  std::chrono::steady_clock::time_point sent, received;  // the cloud, its answer
};

class SilSession {
 public:
  /// Opens spec.bag if set, starts the master (unless spec.master), the nodes (holding zero push
  /// within `goal_radius` [m] of the goal, as the engine ends the episode there) and the links;
  /// waits until every node has connected. Throws InputError for a bag it cannot write, or
  /// naming the node's log when one exits or does not connect.
  SilSession(const SilSpec& spec, int worlds, double goal_radius);
  ~SilSession();

  int worlds() const { return static_cast<int>(links_.size()); }
  WorldLink& link(int w) { return links_[static_cast<std::size_t>(w)]; }

  void publish_clock(const ros::Time& t);
  /// Publishes world w's goal and waits until its node has taken it.
  void publish_goal(int w, const geometry_msgs::PoseStamped& goal);
  void publish_odometry(int w, const nav_msgs::Odometry& odom);
  /// Publishes world w's cloud and marks its answer awaited.
  void publish_cloud(int w, const sensor_msgs::PointCloud2& cloud);
  /// Waits for the answers to the clouds published since the last call, up to the spec's
  /// timeout; the unanswered get the safe command (zero push and turn) and are counted.
  /// Returns the number that timed out; adds each answer's round trip to `round_trip`.
  int wait_for_answers(ros_node::LatencyHistogram* round_trip);
  /// The nodes' safe commands (summed) and world 0's stage latencies from their diagnostics,
  /// once each node's count of actions and safe commands covers its answers (up to 3 s).
  void collect_diagnostics(SilResult& result);

 private:
  void on_command(int w, const geometry_msgs::Vector3Stamped::ConstPtr& command);
  void on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& array);
  void wait_connected(double timeout_s);
  template <typename M>
  void write_to_bag(const std::string& topic, const ros::Time& t, const M& message);

  SilSpec spec_;
  std::string ros_home_;
  bool remove_home_ = false;
  std::unique_ptr<PrivateMaster> master_;
  std::unique_ptr<ros::NodeHandle> handle_;
  ros::Publisher clock_;
  ros::Subscriber diagnostics_;
  std::vector<WorldLink> links_;
  // the last diagnostics of each node, by its name ("/usv0/usv_policy_node"), and when received
  std::map<std::string, std::map<std::string, std::string>> diagnostics_values_;
  std::optional<rosbag::Bag> bag_;
};

}  // namespace usv::sil

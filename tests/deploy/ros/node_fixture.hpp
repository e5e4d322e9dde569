#pragma once
// The ROS tests' world: one private rosmaster per test process (CTest runs each test in its
// own), a usv_policy_node started in a namespace of its own with parameters set on the master
// first, and the test's own publishers of its inputs and subscribers of its outputs.

#include "deploy/deploy_support.hpp"
#include "ros_process.hpp"
#include "sil_messages.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <fstream>
#include <functional>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Vector3Stamped.h>
#include <map>
#include <memory>
#include <nav_msgs/Odometry.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace usv::test {

/// A private master and this process's connection to it, for the whole test process.
class RosWorld : public ::testing::Environment {
 public:
  void SetUp() override {
    home_ = scratch_folder("ros_home");
    master_ = std::make_unique<sil::PrivateMaster>(home_.string());
    sil::connect_to_master(master_->uri(), "usv_test", 20);
    instance_ = this;
  }
  void TearDown() override {
    ros::shutdown();
    master_.reset();
    fs::remove_all(home_);
  }
  static const RosWorld& get() { return *instance_; }
  const std::string& uri() const { return master_->uri(); }
  std::string home() const { return home_.string(); }

 private:
  fs::path home_;
  std::unique_ptr<sil::PrivateMaster> master_;
  static inline RosWorld* instance_ = nullptr;
};

inline void spin_for(double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (std::chrono::steady_clock::now() < end) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
  }
}

/// Spins until `done()` or `seconds` of wall time; returns done().
inline bool spin_until(const std::function<bool()>& done, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done() && std::chrono::steady_clock::now() < end) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
  }
  return done();
}

/// Odometry at (x, y) heading psi with surge u and yaw rate r, in frame "map".
inline nav_msgs::Odometry odometry(double x, double y, double psi, double u, double r,
                                   const ros::Time& stamp) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "map";
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = x;
  o.pose.pose.position.y = y;
  o.pose.pose.orientation.z = std::sin(psi / 2);
  o.pose.pose.orientation.w = std::cos(psi / 2);
  o.twist.twist.linear.x = u;
  o.twist.twist.angular.z = r;
  return o;
}

inline geometry_msgs::PoseStamped goal_at(double x, double y, const ros::Time& stamp) {
  geometry_msgs::PoseStamped g;
  g.header.stamp = stamp;
  g.header.frame_id = "map";
  g.pose.position.x = x;
  g.pose.position.y = y;
  g.pose.orientation.w = 1;
  return g;
}

/// A list parameter [v0, v1, ...] of doubles.
inline XmlRpc::XmlRpcValue xml_list(std::initializer_list<double> values) {
  XmlRpc::XmlRpcValue list;
  list.setSize(static_cast<int>(values.size()));
  int i = 0;
  for (const double v : values) list[i++] = v;
  return list;
}

/// A usv_policy_node in namespace `ns` and the topics around it.
class NodeUnderTest {
 public:
  /// Sets `params` as the node's private parameters, then starts it.
  NodeUnderTest(const std::string& ns, const std::map<std::string, XmlRpc::XmlRpcValue>& params)
      : ns_(ns) {
    for (const auto& [name, value] : params) {
      ros::param::set(ns + "/usv_policy_node/" + name, value);
    }
    ros::NodeHandle h;
    cloud = h.advertise<sensor_msgs::PointCloud2>(ns + "/velodyne_points", 10);
    odom = h.advertise<nav_msgs::Odometry>(ns + "/odom", 10);
    goal = h.advertise<geometry_msgs::PoseStamped>(ns + "/goal", 1, true);
    actuators_ = h.subscribe<geometry_msgs::Vector3Stamped>(
        ns + "/usv/actuators", 100,
        [this](const geometry_msgs::Vector3Stamped::ConstPtr& m) { commands.push_back(*m); });
    diagnostics_ = h.subscribe<diagnostic_msgs::DiagnosticArray>(
        "/diagnostics", 100, [this](const diagnostic_msgs::DiagnosticArray::ConstPtr& m) {
          for (const auto& s : m->status) {
            if (s.name == ns_ + "/usv_policy_node") statuses.push_back(s);
          }
        });
    log_ = RosWorld::get().home() + "/" + ns.substr(1) + ".log";
    process_ = std::make_unique<sil::ChildProcess>(
        std::vector<std::string>{std::string(std::getenv("USV_BINARY_DIR")) + "/usv_policy_node",
                                 "__ns:=" + ns, "__name:=usv_policy_node"},
        sil::ros_environment(RosWorld::get().uri(), RosWorld::get().home()), log_);
  }

  /// True once the node subscribes to every input and publishes its commands.
  bool connected(double seconds = 20) {
    return spin_until(
        [this] {
          return cloud.getNumSubscribers() > 0 && odom.getNumSubscribers() > 0 &&
                 goal.getNumSubscribers() > 0 && actuators_.getNumPublishers() > 0 &&
                 diagnostics_.getNumPublishers() > 0;
        },
        seconds);
  }
  /// Waits for the node to exit; its status, or -1 if it still runs after `seconds`.
  int exit_status(double seconds = 20) {
    spin_until([this] { return !process_->running(); }, seconds);
    return process_->running() ? -1 : process_->exit_status();
  }
  bool running() { return process_->running(); }
  std::string log() const { return file_text(log_); }
  /// The first command stamped `stamp` received within `seconds`, or nullptr.
  const geometry_msgs::Vector3Stamped* command_at(const ros::Time& stamp, double seconds = 5) {
    const geometry_msgs::Vector3Stamped* found = nullptr;
    spin_until(
        [&] {
          for (const auto& c : commands) {
            if (c.header.stamp == stamp) found = &c;
          }
          return found != nullptr;
        },
        seconds);
    return found;
  }
  /// Publishes the goal (x, y) and waits until the node's diagnostics say it has taken it.
  bool set_goal(double x, double y, double seconds = 5) {
    const ros::Time stamp = ros::Time::now();
    goal.publish(goal_at(x, y, stamp));
    const std::string ns = std::to_string(stamp.toNSec());
    return spin_until(
        [&] {
          for (const auto& s : statuses) {
            for (const auto& kv : s.values) {
              if (kv.key == "goal_stamp_ns" && kv.value == ns) return true;
            }
          }
          return false;
        },
        seconds);
  }
  /// Whether a diagnostic of `level` whose message contains `text` arrives within `seconds`
  /// (clear `statuses` first to see only new ones).
  bool diagnosed(std::uint8_t level, const std::string& text, double seconds = 5) {
    return spin_until(
        [&] {
          for (const auto& s : statuses) {
            if (s.level == level && s.message.find(text) != std::string::npos) return true;
          }
          return false;
        },
        seconds);
  }

  ros::Publisher cloud, odom, goal;
  std::vector<geometry_msgs::Vector3Stamped> commands;
  std::vector<diagnostic_msgs::DiagnosticStatus> statuses;

 private:
  static std::string file_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  std::string ns_, log_;
  ros::Subscriber actuators_, diagnostics_;
  std::unique_ptr<sil::ChildProcess> process_;
};

// VLP-16 ring numbers 0..15 at -15, -13, ..., +15 degrees (Velodyne's ROS driver order).
inline std::vector<float> vlp16_elevations() {
  std::vector<float> e;
  for (int ring = 0; ring < 16; ++ring)
    e.push_back(static_cast<float>((-15 + 2 * ring) * kPi / 180));
  return e;
}

struct Point {
  float x, y, z;
  std::uint16_t ring;
};

/// The velodyne driver's layout: x, y, z, intensity (float32), ring (uint16), time (float32), 22
/// bytes a point; without_ring leaves the ring field out (and its bytes, 20 a point).
inline sensor_msgs::PointCloud2 vlp16_cloud(const std::vector<Point>& points,
                                            const ros::Time& stamp, bool without_ring = false) {
  sensor_msgs::PointCloud2 c;
  c.header.stamp = stamp;
  c.header.frame_id = "velodyne";
  using F = sensor_msgs::PointField;
  const auto field = sil::point_field;
  c.fields = {field("x", 0, F::FLOAT32), field("y", 4, F::FLOAT32), field("z", 8, F::FLOAT32),
              field("intensity", 12, F::FLOAT32)};
  if (!without_ring) c.fields.push_back(field("ring", 16, F::UINT16));
  c.fields.push_back(field("time", without_ring ? 16 : 18, F::FLOAT32));
  c.point_step = without_ring ? 20 : 22;
  c.height = 1;
  c.width = static_cast<std::uint32_t>(points.size());
  c.row_step = c.width * c.point_step;
  c.is_dense = false;
  c.data.assign(static_cast<std::size_t>(c.row_step), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    unsigned char* p = c.data.data() + i * c.point_step;
    const float xyzi[4] = {points[i].x, points[i].y, points[i].z, 7.0f};
    std::memcpy(p, xyzi, sizeof xyzi);
    if (!without_ring) std::memcpy(p + 16, &points[i].ring, 2);
  }
  return c;
}

/// A phase-1 policy file (spread-out actions) in `folder`, and its path.
inline std::string phase1_policy(const fs::path& folder, std::uint64_t seed = 3) {
  const std::string path = (folder / "p.usvpol").string();
  rl::save_policy(spread_policy(scenario("phase1"), seed), path);
  return path;
}

}  // namespace usv::test

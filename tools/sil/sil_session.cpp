#include "sil_session.hpp"

#include "usv/error.hpp"

#include <filesystem>
#include <fstream>
#include <ros/callback_queue.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>
#include <unistd.h>

namespace usv::sil {
namespace {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

constexpr double kConnectTimeout = 30;  // [s] a node loads its policy and subscribes

SteadyClock::time_point after(double seconds) {
  return SteadyClock::now() +
         std::chrono::duration_cast<SteadyClock::duration>(std::chrono::duration<double>(seconds));
}

double value_of(const std::map<std::string, std::string>& values, const std::string& key) {
  const auto it = values.find(key);
  return it == values.end() ? 0.0 : std::stod(it->second);
}

StageLatency stage(const std::map<std::string, std::string>& values, const std::string& name) {
  return {value_of(values, name + "_p50_us"), value_of(values, name + "_p99_us"),
          value_of(values, name + "_max_us")};
}

}  // namespace

SilSession::SilSession(const SilSpec& spec, int worlds, double goal_radius) : spec_(spec) {
  if (!spec.bag.empty()) {
    try {
      bag_.emplace();
      bag_->open(spec.bag, rosbag::bagmode::Write);
    } catch (const rosbag::BagException& e) {
      throw InputError("--bag " + spec.bag + ": " + e.what());
    }
  }
  ros_home_ = spec.ros_home;
  if (ros_home_.empty()) {
    ros_home_ = (fs::temp_directory_path() / ("usv-sil-" + std::to_string(getpid()))).string();
    remove_home_ = true;
  }
  fs::create_directories(ros_home_);
  std::string uri = spec.master;
  if (uri.empty()) {
    master_ = std::make_unique<PrivateMaster>(ros_home_);
    uri = master_->uri();
  }
  connect_to_master(uri, "usv_sil_bridge", 20);
  // before any node starts: each reads it once, as it starts
  ros::param::set("/use_sim_time", true);
  handle_ = std::make_unique<ros::NodeHandle>();
  clock_ = handle_->advertise<rosgraph_msgs::Clock>("/clock", 10);
  diagnostics_ = handle_->subscribe("/diagnostics", 100, &SilSession::on_diagnostics, this,
                                    ros::TransportHints().tcpNoDelay());
  links_.resize(static_cast<std::size_t>(worlds));
  for (int w = 0; w < worlds; ++w) {
    WorldLink& l = link(w);
    l.ns = "/usv" + std::to_string(w);
    l.cloud = handle_->advertise<sensor_msgs::PointCloud2>(l.ns + "/velodyne_points", 10);
    l.odom = handle_->advertise<nav_msgs::Odometry>(l.ns + "/odom", 50);
    l.goal = handle_->advertise<geometry_msgs::PoseStamped>(l.ns + "/goal", 1, true);
    l.command = handle_->subscribe<geometry_msgs::Vector3Stamped>(
        l.ns + "/usv/actuators", 10,
        [this, w](const geometry_msgs::Vector3Stamped::ConstPtr& m) { on_command(w, m); },
        ros::VoidConstPtr(), ros::TransportHints().tcpNoDelay());
    l.node = std::make_unique<ChildProcess>(
        std::vector<std::string>{spec.node, "__ns:=" + l.ns, "__name:=usv_policy_node",
                                 "_policy:=" + spec.policy, "_diagnostics_period:=0.2",
                                 "_goal_radius:=" + std::to_string(goal_radius)},
        ros_environment(uri, ros_home_), ros_home_ + "/usv" + std::to_string(w) + "_node.log");
  }
  wait_connected(kConnectTimeout);
  std_msgs::Float64 radius;
  radius.data = goal_radius;
  write_to_bag(kGoalRadiusTopic, ros::TIME_MIN, radius);
}

SilSession::~SilSession() {
  if (bag_) bag_->close();
  for (WorldLink& l : links_) l.node.reset();
  handle_.reset();
  ros::shutdown();
  master_.reset();
  if (remove_home_) {
    std::error_code ignored;
    fs::remove_all(ros_home_, ignored);
  }
}

void SilSession::wait_connected(double timeout_s) {
  const SteadyClock::time_point deadline = after(timeout_s);
  for (WorldLink& l : links_) {
    while (l.cloud.getNumSubscribers() == 0 || l.odom.getNumSubscribers() == 0 ||
           l.goal.getNumSubscribers() == 0 || l.command.getNumPublishers() == 0) {
      if (!l.node->running()) {
        throw InputError("usv_policy_node " + l.ns + " exited with status " +
                         std::to_string(l.node->exit_status()) + ": " + l.node->last_log_line());
      }
      if (SteadyClock::now() > deadline) {
        throw InputError("usv_policy_node " + l.ns + ": not connected within " +
                         std::to_string(static_cast<int>(timeout_s)) + " s (log " +
                         l.node->log_path() + ")");
      }
      ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
    }
  }
}

template <typename M>
void SilSession::write_to_bag(const std::string& topic, const ros::Time& t, const M& message) {
  if (bag_) bag_->write(topic, t, message);
}

void SilSession::publish_clock(const ros::Time& t) {
  rosgraph_msgs::Clock clock;
  clock.clock = t;
  clock_.publish(clock);
  write_to_bag("/clock", t, clock);
}

void SilSession::publish_goal(int w, const geometry_msgs::PoseStamped& goal) {
  link(w).goal.publish(goal);
  write_to_bag(link(w).ns + "/goal", goal.header.stamp, goal);
  // the goal travels on a connection of its own: the episode's first cloud waits until the
  // node says it has it (its diagnostics, at once)
  const std::string stamp = std::to_string(goal.header.stamp.toNSec());
  const std::string name = link(w).ns + "/usv_policy_node";
  const SteadyClock::time_point deadline = after(spec_.command_timeout_s);
  while (diagnostics_values_[name]["goal_stamp_ns"] != stamp) {
    if (SteadyClock::now() > deadline) {
      throw InputError("usv_policy_node " + link(w).ns + ": did not take its goal within " +
                       std::to_string(spec_.command_timeout_s) + " s");
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0005));
  }
}

void SilSession::publish_odometry(int w, const nav_msgs::Odometry& odom) {
  link(w).odom.publish(odom);
  write_to_bag(link(w).ns + "/odom", odom.header.stamp, odom);
}

void SilSession::publish_cloud(int w, const sensor_msgs::PointCloud2& cloud) {
  WorldLink& l = link(w);
  l.expected = cloud.header.stamp;
  l.answered = false;
  l.awaited = true;
  l.sent = SteadyClock::now();
  l.cloud.publish(cloud);
  write_to_bag(l.ns + "/velodyne_points", cloud.header.stamp, cloud);
}

void SilSession::on_command(int w, const geometry_msgs::Vector3Stamped::ConstPtr& command) {
  WorldLink& l = link(w);
  write_to_bag(l.ns + "/usv/actuators", command->header.stamp, *command);
  // a watchdog's safe command has no frame; a late answer, another stamp
  if (l.answered || command->header.stamp != l.expected || command->header.frame_id.empty()) {
    return;
  }
  l.answered = true;
  l.received = SteadyClock::now();
  l.push = static_cast<float>(command->vector.x);
  l.turn = static_cast<float>(command->vector.y);
  ++l.answers;
  l.safe_answers += l.push == 0 && l.turn == 0;
}

int SilSession::wait_for_answers(ros_node::LatencyHistogram* round_trip) {
  const SteadyClock::time_point deadline = after(spec_.command_timeout_s);
  auto pending = [this] {
    for (const WorldLink& l : links_) {
      if (l.awaited && !l.answered) return true;
    }
    return false;
  };
  while (pending() && SteadyClock::now() < deadline) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.0005));
  }
  int timeouts = 0;
  for (WorldLink& l : links_) {
    if (!l.awaited) continue;
    l.awaited = false;
    if (!l.answered) {
      l.answered = true;
      l.push = l.turn = 0;  // what the boat's controller does without a command
      ++timeouts;
    } else if (round_trip != nullptr) {
      round_trip->add(std::chrono::duration<double, std::micro>(l.received - l.sent).count());
    }
  }
  return timeouts;
}

void SilSession::on_diagnostics(const diagnostic_msgs::DiagnosticArray::ConstPtr& array) {
  for (const diagnostic_msgs::DiagnosticStatus& status : array->status) {
    auto& values = diagnostics_values_[status.name];
    for (const diagnostic_msgs::KeyValue& kv : status.values) values[kv.key] = kv.value;
  }
}

void SilSession::collect_diagnostics(SilResult& result) {
  const SteadyClock::time_point deadline = after(3);
  auto covered = [this] {
    for (const WorldLink& l : links_) {
      const auto it = diagnostics_values_.find(l.ns + "/usv_policy_node");
      if (it == diagnostics_values_.end() ||
          value_of(it->second, "actions") + value_of(it->second, "safe_commands") <
              static_cast<double>(l.answers)) {
        return false;
      }
    }
    return true;
  };
  while (!covered() && SteadyClock::now() < deadline) {
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.01));
  }
  result.safe_commands = result.safe_answers = 0;
  for (const WorldLink& l : links_) {
    result.safe_answers += l.safe_answers;
    const auto& values = diagnostics_values_[l.ns + "/usv_policy_node"];
    result.safe_commands += static_cast<std::int64_t>(value_of(values, "safe_commands"));
  }
  const auto& first = diagnostics_values_[link(0).ns + "/usv_policy_node"];
  result.observe = stage(first, "cloud_to_observation");
  result.act = stage(first, "act");
  result.publish = stage(first, "publish");
}

}  // namespace usv::sil

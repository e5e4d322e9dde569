#include "policy_node.hpp"

#include "navigation_reader.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/TwistStamped.h>
#include <geometry_msgs/Vector3Stamped.h>

namespace usv::ros_node {
namespace {

using Clock = std::chrono::steady_clock;

double microseconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::micro>(to - from).count();
}

diagnostic_msgs::KeyValue entry(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  return kv;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

}  // namespace

PolicyNode::PolicyNode(ros::NodeHandle& node, NodeSettings settings, usv_policy* policy)
    : settings_(std::move(settings)),
      policy_(policy),
      observation_(static_cast<std::size_t>(usv_policy_obs_dim(policy))) {
  if (settings_.goal) {
    has_goal_ = true;
    goal_ = *settings_.goal;
  }
  actuator_pub_ = node.advertise<geometry_msgs::Vector3Stamped>(settings_.actuator_topic, 10);
  twist_pub_ = node.advertise<geometry_msgs::TwistStamped>(settings_.twist_topic, 10);
  diagnostics_pub_ = node.advertise<diagnostic_msgs::DiagnosticArray>("/diagnostics", 10);
  // no Nagle delay on the inputs: a pose waiting 40 ms for an acknowledgement is a stale pose
  const ros::TransportHints no_delay = ros::TransportHints().tcpNoDelay();
  const auto queue = static_cast<std::uint32_t>(settings_.sync_queue);
  goal_sub_ = node.subscribe(settings_.goal_topic, 1, &PolicyNode::on_goal, this, no_delay);
  cloud_sub_.subscribe(node, settings_.cloud_topic, queue, no_delay);
  odom_sub_.subscribe(node, settings_.odom_topic, queue, no_delay);
  sync_ = std::make_unique<message_filters::Synchronizer<SyncPolicy>>(
      SyncPolicy(static_cast<std::uint32_t>(settings_.sync_queue)), cloud_sub_, odom_sub_);
  sync_->setMaxIntervalDuration(ros::Duration(settings_.sync_max_interval));
  sync_->registerCallback(&PolicyNode::on_pair, this);
  // ROS time, so a simulation's /clock drives it as it drives the stamps
  started_ = ros::Time::now();
  watchdog_ =
      node.createTimer(ros::Duration(settings_.input_timeout / 4), &PolicyNode::on_watchdog, this);
  diagnostics_timer_ =
      node.createSteadyTimer(ros::WallDuration(settings_.diagnostics_period),
                             [this](const ros::SteadyTimerEvent&) { publish_diagnostics(); });
}

void PolicyNode::on_goal(const geometry_msgs::PoseStamped::ConstPtr& goal) {
  const auto& p = goal->pose.position;
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
    has_goal_ = false;
    set_status(kError, "goal: non-finite position; holding the safe command");
    return;
  }
  goal_ = Goal{p.x, p.y};
  goal_frame_ = goal->header.frame_id;
  goal_stamp_ = goal->header.stamp;
  has_goal_ = true;
  publish_diagnostics();  // at once: a simulation waits for it before the episode's first cloud
}

std::string PolicyNode::observe(const sensor_msgs::PointCloud2& cloud,
                                const nav_msgs::Odometry& odom, bool& at_goal) {
  CloudView view;
  if (std::string error = read_cloud(cloud, settings_.cloud, view); !error.empty()) {
    ++refused_clouds_;
    return "cloud: " + error;
  }
  last_non_finite_ = view.non_finite_points;
  if (!finite_odometry(odom)) return "odometry: non-finite pose or twist";
  if (!has_goal_) {
    return "no goal: set ~goal or publish a geometry_msgs/PoseStamped on " + settings_.goal_topic;
  }
  if (!goal_frame_.empty() && !odom.header.frame_id.empty() &&
      goal_frame_ != odom.header.frame_id) {
    return "goal: frame '" + goal_frame_ + "' is not the odometry's '" + odom.header.frame_id +
           "' (the node does no transforms)";
  }
  const usv_policy_navigation nav = navigation_of(odom, goal_.x, goal_.y);
  at_goal = std::hypot(goal_.x - nav.x, goal_.y - nav.y) < settings_.goal_radius;
  if (usv_policy_observe(policy_, &view.cloud, &nav, observation_.data()) != 0) {
    return std::string("usv_policy_observe: ") + usv_policy_last_error(policy_);
  }
  return "";
}

void PolicyNode::on_pair(const sensor_msgs::PointCloud2::ConstPtr& cloud,
                         const nav_msgs::Odometry::ConstPtr& odom) {
  const Clock::time_point t0 = Clock::now();
  const std_msgs::Header& answered = cloud->header;
  const ros::Time stamp = answered.stamp;
  const double age = (ros::Time::now() - stamp).toSec();
  if (age > settings_.input_timeout) {
    hold_safe(answered, kWarn, "inputs stale: the cloud is " + number(age) + " s old");
    return;
  }
  last_input_ = ros::Time::now();
  bool at_goal = false;
  if (const std::string why = observe(*cloud, *odom, at_goal); !why.empty()) {
    hold_safe(answered, kError, why);
    return;
  }
  if (at_goal) {
    hold_safe(answered, kOk, "goal reached: holding zero push");
    return;
  }
  const Clock::time_point t1 = Clock::now();
  float action[2];
  if (usv_policy_act(policy_, observation_.data(), action) != 0) {
    hold_safe(answered, kError, std::string("usv_policy_act: ") + usv_policy_last_error(policy_));
    return;
  }
  const Clock::time_point t2 = Clock::now();
  publish_command(answered, action[0], action[1]);
  const Clock::time_point t3 = Clock::now();
  observe_us_.add(microseconds(t0, t1));
  act_us_.add(microseconds(t1, t2));
  publish_us_.add(microseconds(t2, t3));
  ++actions_;
  set_status(kOk, "acting");
}

void PolicyNode::on_watchdog(const ros::TimerEvent&) {
  const ros::Time now = ros::Time::now();
  // simulated time: the clock had not started, or went back (a replay looped, a reset)
  if (started_.isZero() || now < started_ || now < last_input_) {
    started_ = now;
    last_input_ = ros::Time();
  }
  const ros::Time since = std::max(started_, last_input_);
  if ((now - since).toSec() <= settings_.input_timeout) return;
  // keep the reason of a refusal; otherwise nothing has come in time
  std_msgs::Header unanswered;  // answers no cloud: the time it is sent, no frame
  unanswered.stamp = now;
  hold_safe(unanswered, level_ == kError ? kError : kWarn,
            level_ != kOk ? message_
                          : "inputs stale: no fresh cloud and odometry pair for " +
                                number(settings_.input_timeout) + " s");
}

void PolicyNode::publish_command(const std_msgs::Header& header, float push, float turn) {
  geometry_msgs::Vector3Stamped actuators;
  actuators.header = header;
  actuators.vector.x = push;
  actuators.vector.y = turn;
  actuator_pub_.publish(actuators);
  geometry_msgs::TwistStamped twist;
  twist.header = header;
  twist.twist.linear.x = push * settings_.twist_linear_scale;
  twist.twist.angular.z = turn * settings_.twist_angular_scale;
  twist_pub_.publish(twist);
}

void PolicyNode::hold_safe(const std_msgs::Header& header, Level level, const std::string& why) {
  publish_command(header, 0.0f, 0.0f);
  ++safe_commands_;
  set_status(level, why);
}

void PolicyNode::set_status(Level level, const std::string& message) {
  const bool changed = level != level_ || message != message_;
  level_ = level;
  message_ = message;
  if (changed) publish_diagnostics();  // at once, not at the next period
}

void PolicyNode::publish_diagnostics() {
  diagnostic_msgs::DiagnosticStatus status;
  status.level = level_;
  status.name = ros::this_node::getName();
  status.hardware_id = settings_.policy;
  status.message = message_;
  const std::pair<const char*, const LatencyHistogram*> stages[] = {
      {"cloud_to_observation", &observe_us_}, {"act", &act_us_}, {"publish", &publish_us_}};
  for (const auto& [name, h] : stages) {
    status.values.push_back(entry(std::string(name) + "_p50_us", number(h->quantile(0.5))));
    status.values.push_back(entry(std::string(name) + "_p99_us", number(h->quantile(0.99))));
    status.values.push_back(entry(std::string(name) + "_max_us", number(h->max())));
  }
  status.values.push_back(entry("actions", std::to_string(actions_)));
  status.values.push_back(entry("safe_commands", std::to_string(safe_commands_)));
  status.values.push_back(entry("refused_clouds", std::to_string(refused_clouds_)));
  status.values.push_back(entry("non_finite_points", std::to_string(last_non_finite_)));
  status.values.push_back(entry("goal_stamp_ns", std::to_string(goal_stamp_.toNSec())));
  diagnostic_msgs::DiagnosticArray array;
  array.header.stamp = ros::Time::now();
  array.status.push_back(std::move(status));
  diagnostics_pub_.publish(array);
}

}  // namespace usv::ros_node

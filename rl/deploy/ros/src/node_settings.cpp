#include "node_settings.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

namespace usv::ros_node {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;
constexpr double kRingTolerance = 0.5 * kDegree;  // libusvpolicy's own (usv_policy.h)

template <typename T>
void read(const ros::NodeHandle& node, const char* name, T& value) {
  if (node.hasParam(name) && !node.getParam(name, value)) {
    throw SettingsError("parameter ~" + std::string(name) + ": wrong type");
  }
}

void require_positive(double value, const char* name) {
  if (!(value > 0) || !std::isfinite(value)) {
    throw SettingsError("parameter ~" + std::string(name) + ": must be positive and finite, got " +
                        std::to_string(value));
  }
}

std::optional<Goal> read_goal(const ros::NodeHandle& node) {
  if (!node.hasParam("goal")) return std::nullopt;
  std::vector<double> xy;
  if (!node.getParam("goal", xy) || xy.size() != 2 || !std::isfinite(xy[0]) ||
      !std::isfinite(xy[1])) {
    throw SettingsError("parameter ~goal: must be [x, y] in metres");
  }
  return Goal{xy[0], xy[1]};
}

// VLP-16 ring numbers 0..15 at -15, -13, ..., +15 degrees (Velodyne's ROS driver order).
std::vector<float> vlp16_elevations() {
  std::vector<float> e;
  for (int ring = 0; ring < 16; ++ring) e.push_back(static_cast<float>((-15 + 2 * ring) * kDegree));
  return e;
}

std::vector<float> read_elevations(const ros::NodeHandle& node) {
  if (!node.hasParam("ring_elevations_deg")) return vlp16_elevations();
  std::vector<double> degrees;
  if (!node.getParam("ring_elevations_deg", degrees) || degrees.empty() || degrees.size() > 256) {
    throw SettingsError("parameter ~ring_elevations_deg: must list 1 to 256 angles in degrees");
  }
  std::vector<float> e;
  for (const double d : degrees) {
    if (!(std::fabs(d) < 90)) {
      throw SettingsError("parameter ~ring_elevations_deg: " + std::to_string(d) +
                          " is not an elevation in (-90, 90)");
    }
    e.push_back(static_cast<float>(d * kDegree));
  }
  return e;
}

std::string file_message(const NodeSettings& s, const std::string& what) {
  return "policy " + s.policy + ": " + what;
}

// Lidar and navigation entries of a layout line "d,theta,u,r,lidar[RxS]: ...", or -1.
int lidar_entries(const std::string& layout) {
  int rings = 0, sectors = 0;
  if (std::sscanf(layout.c_str(), "d,theta,u,r,lidar[%dx%d]", &rings, &sectors) != 2) return -1;
  return 4 + rings * sectors;
}

}  // namespace

NodeSettings read_settings(const ros::NodeHandle& node) {
  NodeSettings s;
  if (!node.getParam("policy", s.policy) || s.policy.empty()) {
    throw SettingsError("parameter ~policy: missing (the policy file written by usv train)");
  }
  read(node, "cloud_topic", s.cloud_topic);
  read(node, "odom_topic", s.odom_topic);
  read(node, "goal_topic", s.goal_topic);
  read(node, "actuator_topic", s.actuator_topic);
  read(node, "twist_topic", s.twist_topic);
  s.goal = read_goal(node);
  read(node, "goal_radius", s.goal_radius);
  read(node, "input_timeout", s.input_timeout);
  read(node, "sync_max_interval", s.sync_max_interval);
  read(node, "sync_queue", s.sync_queue);
  read(node, "twist_linear_scale", s.twist_linear_scale);
  read(node, "twist_angular_scale", s.twist_angular_scale);
  read(node, "diagnostics_period", s.diagnostics_period);
  read(node, "expected_layout", s.expected_layout);
  read(node, "ring_field", s.cloud.ring_field);
  read(node, "allow_missing_ring", s.cloud.allow_missing_ring);
  s.cloud.ring_elevations = read_elevations(node);
  require_positive(s.goal_radius, "goal_radius");
  require_positive(s.input_timeout, "input_timeout");
  require_positive(s.sync_max_interval, "sync_max_interval");
  require_positive(s.diagnostics_period, "diagnostics_period");
  if (s.sync_queue < 1 || s.sync_queue > 1000) {
    throw SettingsError("parameter ~sync_queue: must be in [1, 1000]");
  }
  return s;
}

void check_contract(const usv_policy* policy, const NodeSettings& s) {
  if (!usv_policy_has_observation_contract(policy)) {
    throw SettingsError(file_message(s,
                                     "no observation contract (a version-1 file: save it "
                                     "again with this build's usv)"));
  }
  const std::string layout = usv_policy_observation_layout(policy);
  if (!s.expected_layout.empty() && layout != s.expected_layout) {
    throw SettingsError(file_message(
        s,
        "observation layout '" + layout + "' is not ~expected_layout '" + s.expected_layout + "'"));
  }
  if (const int k = usv_policy_num_targets(policy); k > 0) {
    throw SettingsError(file_message(
        s, "a traffic policy (a target channel of " + std::to_string(k) +
               " vessels after the lidar): this node has no AIS or ARPA input to fill it"));
  }
  const int entries = lidar_entries(layout);
  if (entries != usv_policy_obs_dim(policy)) {
    throw SettingsError(
        file_message(s, "observation of " + std::to_string(usv_policy_obs_dim(policy)) +
                            " entries, not the navigation and lidar entries alone (layout '" +
                            layout + "'): this node cannot fill its other channels"));
  }
  for (int k = 0; k < usv_policy_num_rings(policy); ++k) {
    const double e = usv_policy_ring_elevation(policy, k);
    bool seen = false;
    for (const float c : s.cloud.ring_elevations) seen = seen || std::fabs(c - e) <= kRingTolerance;
    if (!seen) {
      throw SettingsError(
          file_message(s, "ring " + std::to_string(k) + " at " + std::to_string(e / kDegree) +
                              " degrees has no ring of ~ring_elevations_deg within 0.5 degrees"));
    }
  }
}

}  // namespace usv::ros_node

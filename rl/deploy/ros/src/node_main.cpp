// usv_policy_node: a usv-engine policy on a ROS 1 boat (docs/deployment.md#ros-node).
//   usv_policy_node _policy:=policy.usvpol [_goal:="[x, y]"] ...   or   roslaunch usv_policy.launch
// Exits with status 2 and the reason on stderr when a parameter or the policy file is refused.
#include "node_settings.hpp"
#include "policy_node.hpp"

#include <cstdio>
#include <memory>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, "usv_policy_node");
  ros::NodeHandle node, private_node("~");
  using usv::ros_node::SettingsError;
  try {
    usv::ros_node::NodeSettings settings = usv::ros_node::read_settings(private_node);
    char error[512];
    const std::unique_ptr<usv_policy, decltype(&usv_policy_free)> policy(
        usv_policy_load(settings.policy.c_str(), error, sizeof error), &usv_policy_free);
    if (!policy) throw SettingsError(error);
    usv::ros_node::check_contract(policy.get(), settings);
    ROS_INFO("usv_policy_node: %s (scenario %s, %d inputs, %.3f s period)", settings.policy.c_str(),
             usv_policy_scenario(policy.get()), usv_policy_obs_dim(policy.get()),
             usv_policy_action_period(policy.get()));
    usv::ros_node::PolicyNode running(node, std::move(settings), policy.get());
    ros::spin();
  } catch (const SettingsError& e) {
    std::fprintf(stderr, "usv_policy_node: %s\n", e.what());
    return 2;
  } catch (const ros::Exception& e) {  // a topic parameter that is not a valid ROS name, say
    std::fprintf(stderr, "usv_policy_node: %s\n", e.what());
    return 2;
  }
  return 0;
}

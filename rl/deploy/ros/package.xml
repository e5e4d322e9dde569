<?xml version="1.0"?>
<!-- Makes the installed share/usv/ros folder a ROS package named usv, so that roslaunch finds
     usv_policy_node in it (a link to the installed program): put the folder on ROS_PACKAGE_PATH
     (docs/deployment.md#launch). -->
<package format="2">
  <name>usv</name>
  <version>0.1.0</version>
  <description>usv-engine's trained collision-avoidance policy as a ROS 1 node</description>
  <maintainer email="usv-engine@localhost">usv-engine</maintainer>
  <license>none chosen yet</license>
</package>

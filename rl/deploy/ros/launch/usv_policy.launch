<!-- usv_policy_node on the boat (docs/deployment.md#ros-node):
     roslaunch usv_policy.launch policy:=/path/policy.usvpol [params:=my.yaml] -->
<launch>
  <arg name="policy" />
  <arg name="params" default="$(dirname)/../config/usv_policy.yaml" />
  <node name="usv_policy_node" pkg="usv" type="usv_policy_node" output="screen" required="true">
    <rosparam command="load" file="$(arg params)" />
    <param name="policy" value="$(arg policy)" />
  </node>
</launch>

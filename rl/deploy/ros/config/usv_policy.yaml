# usv_policy_node's parameters with their defaults (docs/deployment.md#parameters).
cloud_topic: velodyne_points    # sensor_msgs/PointCloud2, the VLP-16 driver's layout
odom_topic: odom                # nav_msgs/Odometry: pose in the goal's frame, body-frame twist
goal_topic: goal                # geometry_msgs/PoseStamped (or set goal: [x, y] here)
actuator_topic: usv/actuators   # geometry_msgs/Vector3Stamped: x push [0, 1], y turn [-1, 1]
twist_topic: cmd_vel            # geometry_msgs/TwistStamped: the same command as a twist
twist_linear_scale: 1.5         # [m/s] linear.x at full push
twist_angular_scale: 1.0        # [rad/s] angular.z at full turn (> 0 to port)
goal_radius: 1.0                # [m] zero push inside it
input_timeout: 0.5              # [s] no fresh pair this long: the safe command (zero push)
sync_max_interval: 0.05         # [s] cloud and odometry stamps at most this far apart
sync_queue: 10
diagnostics_period: 1.0         # [s] of wall time
ring_field: ring
allow_missing_ring: false       # true: a cloud without the ring field is read by elevation
ring_elevations_deg: [-15, -13, -11, -9, -7, -5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15]
expected_layout: ""             # non-empty: refuse a policy file of another observation layout

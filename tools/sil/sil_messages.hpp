#pragma once
// The engine's boat as the real one's sensors report it (docs/deployment.md#software-in-the-loop):
// its lidar's beams as a VLP-16 driver's point cloud, its state as odometry, its goal as a pose.

#include "usv/env.hpp"

#include <cstdint>
#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/PointCloud2.h>
#include <vector>

namespace usv::sil {

/// One value of `datatype` named `name` at `offset` bytes into each point.
sensor_msgs::PointField point_field(const char* name, std::uint32_t offset, std::uint8_t datatype);

/// The VLP-16 ring number (0..15 at -15, -13, ..., +15 degrees) of each of the scenario's lidar
/// rings; throws InputError for a ring the VLP-16 does not have.
std::vector<std::uint16_t> vlp16_rings(const ScenarioSpec& scenario);

/// World w's noise-free beams now (BatchEnv::cast_beams) as the velodyne driver's cloud: fields
/// x, y, z, intensity (float32), ring (uint16), time (float32), 22 bytes a point, in the sensor
/// frame (x to the bow, y to port, z up), one point per beam that returns.
void fill_cloud(const BatchEnv& env, int w, const std::vector<std::uint16_t>& rings,
                const ros::Time& stamp, sensor_msgs::PointCloud2& cloud);

/// World w's hull pose and body-frame velocities over ground ("map" to "base_link").
nav_msgs::Odometry odometry(const BatchEnv& env, int w, const ros::Time& stamp);

/// World w's goal in the "map" frame.
geometry_msgs::PoseStamped goal(const BatchEnv& env, int w, const ros::Time& stamp);

}  // namespace usv::sil

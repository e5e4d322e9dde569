#pragma once
// A sensor_msgs/PointCloud2 read as libusvpolicy's point cloud: its fields found by name and
// checked against the message's own sizes first, so that a malformed cloud is refused with the
// reason and never read past its end (docs/deployment.md#ros-node).

#include "usv_policy.h"

#include <cstddef>
#include <cstdint>
#include <sensor_msgs/PointCloud2.h>
#include <string>
#include <vector>

namespace usv::ros_node {

/// How the node reads a cloud: the ring field's name, and the sensor's elevation per ring
/// number [rad] (a VLP-16's -15, -13, ..., +15 degrees for numbers 0..15).
struct CloudFormat {
  std::string ring_field = "ring";
  /// Without the ring field, take each point's elevation from its geometry (atan2(z, rho));
  /// otherwise such a cloud is refused.
  bool allow_missing_ring = false;
  std::vector<float> ring_elevations;
};

/// A cloud ready for usv_policy_observe, pointing into the message's buffer (no copy).
struct CloudView {
  usv_policy_point_cloud cloud{};
  std::size_t non_finite_points = 0;  // points with a NaN or infinite coordinate: no return
};

/// Fills `view` from `msg`; returns "" or why the cloud cannot be read, naming the field
/// ("field 'ring' is missing").
std::string read_cloud(const sensor_msgs::PointCloud2& msg, const CloudFormat& format,
                       CloudView& view);

}  // namespace usv::ros_node

#include "sil_messages.hpp"

#include "usv/error.hpp"

#include <cmath>
#include <cstring>
#include <string>

namespace usv::sil {
namespace {

constexpr std::uint32_t kPointStep = 22;

}  // namespace

sensor_msgs::PointField point_field(const char* name, std::uint32_t offset, std::uint8_t datatype) {
  sensor_msgs::PointField f;
  f.name = name;
  f.offset = offset;
  f.datatype = datatype;
  f.count = 1;
  return f;
}

std::vector<std::uint16_t> vlp16_rings(const ScenarioSpec& scenario) {
  std::vector<std::uint16_t> rings;
  for (const double e : scenario.lidar.ring_elevations) {
    const double degrees = e * 180 / kPi;
    const long number = std::lround((degrees + 15) / 2);
    if (number < 0 || number > 15 || std::fabs(-15 + 2.0 * number - degrees) > 0.5) {
      throw InputError("scenario " + scenario.name + ": lidar ring at " + std::to_string(degrees) +
                       " degrees is not one of the VLP-16's");
    }
    rings.push_back(static_cast<std::uint16_t>(number));
  }
  return rings;
}

void fill_cloud(const BatchEnv& env, int w, const std::vector<std::uint16_t>& rings,
                const ros::Time& stamp, sensor_msgs::PointCloud2& cloud) {
  const int beams = env.num_beams(), num_rings = static_cast<int>(rings.size());
  const std::vector<float> angles = env.beam_angles();
  const std::vector<double>& elevations = env.scenario().lidar.ring_elevations;
  std::vector<float> ranges(static_cast<std::size_t>(num_rings) * beams);
  env.cast_beams(w, ranges.data());
  const float max_range = static_cast<float>(env.scenario().lidar.max_range);
  cloud.header.stamp = stamp;
  cloud.header.frame_id = "velodyne";
  using F = sensor_msgs::PointField;
  cloud.fields = {point_field("x", 0, F::FLOAT32),    point_field("y", 4, F::FLOAT32),
                  point_field("z", 8, F::FLOAT32),    point_field("intensity", 12, F::FLOAT32),
                  point_field("ring", 16, F::UINT16), point_field("time", 18, F::FLOAT32)};
  cloud.is_bigendian = false;
  cloud.point_step = kPointStep;
  cloud.height = 1;
  cloud.is_dense = true;
  cloud.data.clear();
  std::uint32_t points = 0;
  for (int k = 0; k < num_rings; ++k) {
    const float slope = static_cast<float>(std::tan(elevations[static_cast<std::size_t>(k)]));
    for (int b = 0; b < beams; ++b) {
      const float r = ranges[static_cast<std::size_t>(k) * beams + b];
      if (!(r < max_range)) continue;
      const float point[4] = {r * std::cos(angles[b]), r * std::sin(angles[b]), r * slope, 1.0f};
      const float time = 0;
      cloud.data.resize(cloud.data.size() + kPointStep);
      unsigned char* p = cloud.data.data() + static_cast<std::size_t>(points) * kPointStep;
      std::memcpy(p, point, sizeof point);
      std::memcpy(p + 16, &rings[static_cast<std::size_t>(k)], 2);
      std::memcpy(p + 18, &time, 4);
      ++points;
    }
  }
  cloud.width = points;
  cloud.row_step = points * kPointStep;
}

nav_msgs::Odometry odometry(const BatchEnv& env, int w, const ros::Time& stamp) {
  const State& s = env.state();
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = "map";
  o.child_frame_id = "base_link";
  o.pose.pose.position.x = s.hull_x[w];
  o.pose.pose.position.y = s.hull_y[w];
  const double psi = s.hull_psi[w];
  o.pose.pose.orientation.z = std::sin(psi / 2);
  o.pose.pose.orientation.w = std::cos(psi / 2);
  o.twist.twist.linear.x = s.hull_u[w];
  o.twist.twist.linear.y = s.hull_v[w];
  o.twist.twist.angular.z = s.hull_r[w];
  return o;
}

geometry_msgs::PoseStamped goal(const BatchEnv& env, int w, const ros::Time& stamp) {
  geometry_msgs::PoseStamped g;
  g.header.stamp = stamp;
  g.header.frame_id = "map";
  g.pose.position.x = env.goal_x()[w];
  g.pose.position.y = env.goal_y()[w];
  g.pose.orientation.w = 1;
  return g;
}

}  // namespace usv::sil

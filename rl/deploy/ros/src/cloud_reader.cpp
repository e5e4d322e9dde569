#include "cloud_reader.hpp"

#include <cmath>
#include <cstring>

namespace usv::ros_node {
namespace {

using Field = sensor_msgs::PointField;

const Field* find_field(const sensor_msgs::PointCloud2& msg, const std::string& name) {
  for (const Field& f : msg.fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// "" if field `name` is one value of `datatype` that fits in a point, else why not.
std::string check_field(const Field* f, const std::string& name, std::uint8_t datatype,
                        const char* type_name, std::size_t size, std::uint32_t point_step) {
  if (f == nullptr) return "field '" + name + "' is missing";
  if (f->datatype != datatype || f->count != 1) {
    return "field '" + name + "' is not one " + type_name + " (datatype " +
           std::to_string(f->datatype) + ", count " + std::to_string(f->count) + ")";
  }
  if (static_cast<std::size_t>(f->offset) + size > point_step) {
    return "field '" + name + "' at offset " + std::to_string(f->offset) +
           " does not fit in point_step " + std::to_string(point_step);
  }
  return "";
}

std::string check_sizes(const sensor_msgs::PointCloud2& msg) {
  if (msg.is_bigendian != (__BYTE_ORDER__ == __ORDER_BIG_ENDIAN__)) {
    return "is_bigendian: the cloud's byte order is not this machine's";
  }
  const std::size_t row = static_cast<std::size_t>(msg.width) * msg.point_step;
  if (msg.height > 1 && msg.row_step != row) {
    return "row_step " + std::to_string(msg.row_step) + " is not width x point_step (" +
           std::to_string(row) + "): padded rows are not read";
  }
  if (row != 0 && msg.height > msg.data.size() / row) {
    return "data holds " + std::to_string(msg.data.size()) + " bytes, fewer than height x " +
           "width x point_step";
  }
  return "";
}

std::size_t count_non_finite(const unsigned char* data, std::size_t count, std::size_t step,
                             std::size_t x_offset) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < count; ++i) {
    float xyz[3];
    std::memcpy(xyz, data + i * step + x_offset, sizeof xyz);
    n += !(std::isfinite(xyz[0]) && std::isfinite(xyz[1]) && std::isfinite(xyz[2]));
  }
  return n;
}

}  // namespace

std::string read_cloud(const sensor_msgs::PointCloud2& msg, const CloudFormat& format,
                       CloudView& view) {
  if (std::string error = check_sizes(msg); !error.empty()) return error;
  const Field* x = find_field(msg, "x");
  const Field* y = find_field(msg, "y");
  const Field* z = find_field(msg, "z");
  for (const auto& [f, name] : {std::pair{x, "x"}, std::pair{y, "y"}, std::pair{z, "z"}}) {
    std::string error = check_field(f, name, Field::FLOAT32, "float32", 4, msg.point_step);
    if (!error.empty()) return error;
  }
  // libusvpolicy reads x, y, z as three consecutive floats
  if (y->offset != x->offset + 4 || z->offset != x->offset + 8) {
    return "fields 'x', 'y', 'z' are not consecutive (offsets " + std::to_string(x->offset) + ", " +
           std::to_string(y->offset) + ", " + std::to_string(z->offset) + ")";
  }
  const Field* ring = find_field(msg, format.ring_field);
  if (ring != nullptr || !format.allow_missing_ring) {
    std::string error =
        check_field(ring, format.ring_field, Field::UINT16, "uint16", 2, msg.point_step);
    if (!error.empty()) return error;
  }
  usv_policy_point_cloud& c = view.cloud;
  c.data = msg.data.data();
  c.count = static_cast<std::size_t>(msg.width) * msg.height;
  c.point_step = msg.point_step;
  c.x_offset = x->offset;
  c.ring_offset = ring != nullptr ? static_cast<std::ptrdiff_t>(ring->offset) : -1;
  c.ring_elevations = format.ring_elevations.data();
  c.num_ring_elevations = static_cast<std::uint32_t>(format.ring_elevations.size());
  view.non_finite_points = count_non_finite(msg.data.data(), c.count, c.point_step, c.x_offset);
  return "";
}

}  // namespace usv::ros_node

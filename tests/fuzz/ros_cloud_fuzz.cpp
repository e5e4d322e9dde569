// Fuzz harness: usv_policy_node's reading of a cloud (rl/deploy/ros/src/cloud_reader.cpp), the
// input the boat's network hands it. The bytes are a PointCloud2's layout (width, height,
// point_step, row_step, byte order and up to 8 fields with name, offset, datatype and count)
// followed by its data; read_cloud refuses with a reason, or the cloud is observed and acted on
// by a small policy of phase 1's contract, which must succeed and never read outside the
// message (ASan).
#include "cloud_reader.hpp"
#include "fuzz_input.hpp"
#include "fuzz_policy.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/scenario.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace {

using Field = sensor_msgs::PointField;

struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  template <typename T>
  T take() {
    T v{};
    if (at + sizeof v <= size) std::memcpy(&v, data + at, sizeof v);
    at += sizeof v;
    return v;
  }
};

sensor_msgs::PointCloud2 cloud_of(const std::uint8_t* data, std::size_t size) {
  Reader r{data, size};
  sensor_msgs::PointCloud2 c;
  c.width = r.take<std::uint32_t>();
  c.height = r.take<std::uint32_t>();
  c.point_step = r.take<std::uint32_t>();
  c.row_step = r.take<std::uint32_t>();
  c.is_bigendian = r.take<std::uint8_t>() & 1;
  const int fields = r.take<std::uint8_t>() % 9;
  for (int i = 0; i < fields; ++i) {
    Field f;
    const char name[6] = {r.take<char>(), r.take<char>(), r.take<char>(),
                          r.take<char>(), r.take<char>(), '\0'};
    f.name = name;  // up to five characters: "x", "ring", ...
    f.offset = r.take<std::uint32_t>();
    f.datatype = r.take<std::uint8_t>();
    f.count = r.take<std::uint32_t>();
    c.fields.push_back(f);
  }
  if (r.at < size) c.data.assign(data + r.at, data + size);
  return c;
}

// The layout bytes of a velodyne cloud of `points` (x, y, z, intensity, ring), then its data.
std::string seed(const std::vector<std::array<float, 4>>& points, bool ring) {
  std::string s;
  auto put = [&](const auto& v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
  const std::uint32_t step = 22;
  put(static_cast<std::uint32_t>(points.size()));
  put(std::uint32_t{1});
  put(step);
  put(static_cast<std::uint32_t>(points.size() * step));
  put(std::uint8_t{0});
  put(static_cast<std::uint8_t>(ring ? 4 : 3));
  const char* names[4] = {"x\0\0\0\0", "y\0\0\0\0", "z\0\0\0\0", "ring\0"};
  const std::uint32_t offsets[4] = {0, 4, 8, 16};
  for (int i = 0; i < (ring ? 4 : 3); ++i) {
    s.append(names[i], 5);
    put(offsets[i]);
    put(static_cast<std::uint8_t>(i < 3 ? Field::FLOAT32 : Field::UINT16));
    put(std::uint32_t{1});
  }
  for (const auto& p : points) {
    const float xyzi[4] = {p[0], p[1], p[2], 1.0f};
    put(xyzi);
    put(static_cast<std::uint16_t>(p[3]));
    put(0.0f);
  }
  return s;
}

usv::ros_node::CloudFormat vlp16_format() {
  usv::ros_node::CloudFormat format;
  for (int ring = 0; ring < 16; ++ring) {
    format.ring_elevations.push_back(static_cast<float>((-15 + 2 * ring) / 57.29577951308232));
  }
  return format;
}

// Writes `bytes` as seed `name` once read_cloud has said `expected` of it ("" to accept).
void write_seed(const std::string& dir, const std::string& name, const std::string& bytes,
                const std::string& expected) {
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  usv::ros_node::CloudView view;
  if (usv::ros_node::read_cloud(cloud_of(data, bytes.size()), vlp16_format(), view) != expected) {
    std::abort();
  }
  std::ofstream(dir + "/" + name, std::ios::binary) << bytes;
}

void write_seeds(const std::string& dir) {
  std::vector<std::array<float, 4>> points;
  for (int i = 0; i < 30; ++i) {
    const float a = -1.5f + 0.1f * i, r = 1.0f + 0.25f * i, ring = static_cast<float>(i % 3 * 4);
    points.push_back(
        {r * std::cos(a), r * std::sin(a), r * std::tan((-15 + 2 * ring) / 57.3f), ring});
  }
  write_seed(dir, "vlp16.bin", seed(points, true), "");
  write_seed(dir, "no_ring.bin", seed(points, false), "field 'ring' is missing");
  points[3] = {std::nanf(""), 0, 0, 8};
  write_seed(dir, "nan.bin", seed(points, true), "");
}

// A small policy of phase 1's contract (rings +1, -7, -15 degrees, 30 sectors).
usv_policy* phase1_policy() {
  const usv::ScenarioSpec s = usv::load_scenario_file(usv::resolve_scenario_path("phase1"));
  usv::rl::Policy p = usv::fuzz::small_policy(4 + 3 * 30);
  p.contract = usv::rl::observation_contract(s);
  const std::string path = usv::fuzz::write_scratch("", ".usvpol");
  usv::rl::save_policy(p, path);
  char error[512];
  usv_policy* loaded = usv_policy_load(path.c_str(), error, sizeof error);
  if (loaded == nullptr) std::abort();
  return loaded;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static usv_policy* const policy = [] {
    const std::string dir = usv::fuzz::seed_folder();
    if (!dir.empty()) write_seeds(dir);
    return phase1_policy();
  }();
  const sensor_msgs::PointCloud2 msg = cloud_of(data, size);
  usv::ros_node::CloudFormat format = vlp16_format();
  for (const bool allow_missing : {false, true}) {
    format.allow_missing_ring = allow_missing;
    usv::ros_node::CloudView view;
    const std::string why = usv::ros_node::read_cloud(msg, format, view);
    if (!why.empty()) {
      if (why.find("field") == std::string::npos && why.find("data") == std::string::npos &&
          why.find("row_step") == std::string::npos &&
          why.find("is_bigendian") == std::string::npos) {
        std::abort();  // a refusal names what is wrong
      }
      continue;
    }
    if (view.non_finite_points > view.cloud.count) std::abort();
    const usv_policy_navigation nav{2, 3, 0.4, 1.0, 0.1, 12, 9};
    static std::vector<float> observation(static_cast<std::size_t>(usv_policy_obs_dim(policy)));
    float action[2];
    if (usv_policy_observe(policy, &view.cloud, &nav, observation.data()) != 0) std::abort();
    if (usv_policy_act(policy, observation.data(), action) != 0) std::abort();
    if (!(action[0] >= 0 && action[0] <= 1 && std::fabs(action[1]) <= 1)) std::abort();
  }
  return 0;
}

// Tests usv_policy_node through ROS itself: a private master, the real node process, clouds and
// odometry published by the test. Its action equals libusvpolicy's for the same inputs bitwise;
// whatever it cannot act on gives the safe command and a diagnostic, never a crash; a policy file
// it cannot feed is refused at start by name.
#include "deploy/ros/node_fixture.hpp"
#include "navigation_reader.hpp"
#include "support/usv_cli.hpp"

#include <cstring>
#include <random>

namespace usv::test {
namespace {

[[maybe_unused]] ::testing::Environment* const kRosWorld =
    ::testing::AddGlobalTestEnvironment(new RosWorld);

using Status = diagnostic_msgs::DiagnosticStatus;

// Returns of the three observed rings (+1, -7, -15 degrees: VLP-16 rings 8, 4, 0) in front.
std::vector<Point> random_points(std::mt19937& rng, int n) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const std::uint16_t rings[3] = {8, 4, 0};
  std::vector<Point> points;
  for (int i = 0; i < n; ++i) {
    const std::uint16_t ring = rings[i % 3];
    const float e = static_cast<float>((-15 + 2 * ring) * kPi / 180);
    const float a = 3.0f * u(rng) - 1.5f, r = 0.5f + 8.5f * u(rng);
    points.push_back({r * std::cos(a), r * std::sin(a), r * std::tan(e), ring});
  }
  return points;
}

struct Library {
  usv_policy* p = nullptr;
  explicit Library(const std::string& path) {
    char error[512];
    p = usv_policy_load(path.c_str(), error, sizeof error);
    EXPECT_NE(p, nullptr) << error;
  }
  ~Library() { usv_policy_free(p); }
  // the action libusvpolicy gives for this cloud and odometry
  std::array<float, 2> act(const sensor_msgs::PointCloud2& c, const nav_msgs::Odometry& o,
                           double gx, double gy) {
    const std::vector<float> elevations = vlp16_elevations();
    const usv_policy_point_cloud cloud{c.data.data(),     c.width, c.point_step, 0, 16,
                                       elevations.data(), 16};
    const usv_policy_navigation nav = ros_node::navigation_of(o, gx, gy);
    std::vector<float> observation(static_cast<std::size_t>(usv_policy_obs_dim(p)));
    std::array<float, 2> action{};
    EXPECT_EQ(usv_policy_observe(p, &cloud, &nav, observation.data()), 0);
    EXPECT_EQ(usv_policy_act(p, observation.data(), action.data()), 0);
    return action;
  }
};

bool same_bits(double published, float expected) {
  const float f = static_cast<float>(published);
  return std::memcmp(&f, &expected, sizeof f) == 0;
}

struct Fixture {
  fs::path dir;
  std::string policy;
  explicit Fixture(const std::string& name)
      : dir(deploy_scratch(name)), policy(phase1_policy(dir)) {}
  ~Fixture() { fs::remove_all(dir); }
};

TEST(PolicyNode, ActsBitwiseAsTheLibraryForPublishedCloudsAndPoses) {
  Fixture f("node_bitwise");
  NodeUnderTest node("/bitwise", {{"policy", f.policy}});
  ASSERT_TRUE(node.connected()) << node.log();
  Library library(f.policy);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0, moving = 0;
  for (int i = 0; i < 20; ++i) {
    const double gx = 5 + 20 * u(rng), gy = 5 + 20 * u(rng);
    ASSERT_TRUE(node.set_goal(gx, gy));
    const ros::Time stamp = ros::Time::now();
    const sensor_msgs::PointCloud2 cloud = vlp16_cloud(random_points(rng, 300), stamp);
    const nav_msgs::Odometry odom =
        odometry(30 * u(rng), 30 * u(rng), 6 * u(rng) - 3, 1.4 * u(rng), u(rng) - 0.5, stamp);
    node.odom.publish(odom);
    node.cloud.publish(cloud);
    const geometry_msgs::Vector3Stamped* c = node.command_at(stamp);
    ASSERT_NE(c, nullptr) << "no answer to cloud " << i << "\n" << node.log();
    const std::array<float, 2> expected = library.act(cloud, odom, gx, gy);
    EXPECT_TRUE(same_bits(c->vector.x, expected[0]) && same_bits(c->vector.y, expected[1]))
        << "cloud " << i << ": node (" << c->vector.x << ", " << c->vector.y << "), library ("
        << expected[0] << ", " << expected[1] << ")";
    moving += expected[0] != 0.0f || expected[1] != 0.0f;
    ++checked;
  }
  EXPECT_EQ(checked, 20);
  EXPECT_GE(moving, 18);  // real actions, not the safe command
  ASSERT_TRUE(node.diagnosed(Status::OK, "acting"));
  EXPECT_TRUE(node.running());
}

TEST(PolicyNode, YawOfTheOdometryQuaternionIsTheHeading) {
  for (const double psi : {-3.1, -1.0, 0.0, 0.4, 2.9}) {
    const nav_msgs::Odometry o = odometry(0, 0, psi, 0, 0, ros::Time(1));
    EXPECT_NEAR(ros_node::yaw_of(o.pose.pose.orientation), psi, 1e-12);
  }
}

// Sends one pair at `stamp` and expects the safe command for it and a diagnostic saying `why`.
void expect_safe(NodeUnderTest& node, const sensor_msgs::PointCloud2& cloud,
                 const nav_msgs::Odometry& odom, std::uint8_t level, const std::string& why) {
  node.statuses.clear();
  node.odom.publish(odom);
  node.cloud.publish(cloud);
  const geometry_msgs::Vector3Stamped* c = node.command_at(cloud.header.stamp);
  ASSERT_NE(c, nullptr) << "no answer (" << why << ")\n" << node.log();
  EXPECT_EQ(c->vector.x, 0.0) << why;
  EXPECT_EQ(c->vector.y, 0.0) << why;
  EXPECT_TRUE(node.diagnosed(level, why)) << why;
  EXPECT_TRUE(node.running()) << why << "\n" << node.log();
}

TEST(PolicyNode, ACloudWithoutTheRingFieldGivesTheSafeCommand) {
  Fixture f("node_no_ring");
  NodeUnderTest node("/no_ring", {{"policy", f.policy}, {"goal", xml_list({10, 10})}});
  ASSERT_TRUE(node.connected()) << node.log();
  std::mt19937 rng(6);
  const ros::Time t = ros::Time::now();
  expect_safe(node, vlp16_cloud(random_points(rng, 50), t, true), odometry(1, 1, 0, 0, 0, t),
              Status::ERROR, "field 'ring' is missing");
}

TEST(PolicyNode, NanPointsAreNoReturnsAndAreCounted) {
  Fixture f("node_nan");
  NodeUnderTest node("/nan", {{"policy", f.policy}});
  ASSERT_TRUE(node.connected()) << node.log();
  Library library(f.policy);
  ASSERT_TRUE(node.set_goal(12, 9));
  std::mt19937 rng(7);
  const std::vector<Point> points = random_points(rng, 200);
  std::vector<Point> with_nan = points;
  const float nan = std::nanf("");
  for (int i = 0; i < 37; ++i)
    with_nan.push_back({nan, nan, nan, static_cast<std::uint16_t>(i % 16)});
  with_nan.push_back({1.0f, nan, 0.0f, 8});
  const ros::Time t = ros::Time::now();
  const nav_msgs::Odometry odom = odometry(2, 3, 0.5, 0.8, 0.1, t);
  node.odom.publish(odom);
  node.cloud.publish(vlp16_cloud(with_nan, t));
  const geometry_msgs::Vector3Stamped* c = node.command_at(t);
  ASSERT_NE(c, nullptr) << node.log();
  const std::array<float, 2> expected = library.act(vlp16_cloud(points, t), odom, 12, 9);
  EXPECT_TRUE(same_bits(c->vector.x, expected[0]) && same_bits(c->vector.y, expected[1]));
  EXPECT_NE(expected[1], 0.0f);  // an action, not the safe command
  ASSERT_TRUE(spin_until(
      [&] {
        for (const auto& s : node.statuses) {
          for (const auto& kv : s.values) {
            if (kv.key == "non_finite_points" && kv.value == "38") return true;
          }
        }
        return false;
      },
      5));
}

TEST(PolicyNode, MalformedCloudsGiveTheSafeCommandAndNeverCrashIt) {
  Fixture f("node_malformed");
  NodeUnderTest node("/malformed", {{"policy", f.policy}, {"goal", xml_list({10, 10})}});
  ASSERT_TRUE(node.connected()) << node.log();
  std::mt19937 rng(8);
  using F = sensor_msgs::PointField;
  struct Case {
    const char* why;
    std::function<void(sensor_msgs::PointCloud2&)> damage;
  };
  const std::vector<Case> cases = {
      {"fewer than height", [](auto& c) { c.data.resize(c.data.size() / 2); }},
      {"does not fit in point_step", [](auto& c) { c.point_step = 10; }},
      {"field 'x' is not one float32", [](auto& c) { c.fields[0].datatype = F::FLOAT64; }},
      {"field 'ring' is not one uint16", [](auto& c) { c.fields[4].datatype = F::UINT8; }},
      {"field 'z' is missing", [](auto& c) { c.fields[2].name = "elevation"; }},
      {"not consecutive", [](auto& c) { c.fields[1].offset = 12; }},
      {"byte order", [](auto& c) { c.is_bigendian = true; }},
      {"padded rows",
       [](auto& c) {
         c.height = 2;
         c.width /= 2;
         c.row_step += 4;
       }},
      {"does not fit in point_step", [](auto& c) { c.fields[4].offset = 4000000000u; }},
  };
  for (const Case& k : cases) {
    const ros::Time t = ros::Time::now();
    sensor_msgs::PointCloud2 cloud = vlp16_cloud(random_points(rng, 40), t);
    k.damage(cloud);
    expect_safe(node, cloud, odometry(1, 1, 0, 0, 0, t), Status::ERROR, k.why);
    spin_for(0.02);
  }
  const ros::Time t = ros::Time::now();
  nav_msgs::Odometry bad = odometry(1, 1, 0, 0, 0, t);
  bad.pose.pose.position.x = std::nan("");
  expect_safe(node, vlp16_cloud(random_points(rng, 40), t), bad, Status::ERROR,
              "odometry: non-finite");
}

TEST(PolicyNode, WithoutAGoalItHoldsTheSafeCommand) {
  Fixture f("node_no_goal");
  NodeUnderTest node("/no_goal", {{"policy", f.policy}});
  ASSERT_TRUE(node.connected()) << node.log();
  std::mt19937 rng(9);
  const ros::Time t = ros::Time::now();
  expect_safe(node, vlp16_cloud(random_points(rng, 50), t), odometry(1, 1, 0, 0, 0, t),
              Status::ERROR, "no goal");
}

TEST(PolicyNode, HoldsZeroPushWithinTheGoalRadius) {
  Fixture f("node_at_goal");
  NodeUnderTest node("/at_goal", {{"policy", f.policy}, {"goal_radius", 1.5}});
  ASSERT_TRUE(node.connected()) << node.log();
  ASSERT_TRUE(node.set_goal(10, 10));
  std::mt19937 rng(12);
  const ros::Time t = ros::Time::now();
  expect_safe(node, vlp16_cloud(random_points(rng, 50), t), odometry(9, 9.5, 0.3, 1, 0, t),
              Status::OK, "goal reached");
}

TEST(PolicyNode, StaleOrStoppedInputsGiveTheSafeCommand) {
  Fixture f("node_stale");
  NodeUnderTest node("/stale", {{"policy", f.policy}, {"goal", xml_list({10, 10})}});
  ASSERT_TRUE(node.connected()) << node.log();
  std::mt19937 rng(10);
  // a pair two seconds old, beyond the 0.5 s timeout
  const ros::Time old = ros::Time::now() - ros::Duration(2.0);
  expect_safe(node, vlp16_cloud(random_points(rng, 50), old), odometry(1, 1, 0, 0, 0, old),
              Status::WARN, "inputs stale: the cloud is");
  // a fresh pair acts; then nothing comes, and the watchdog holds the safe command
  const ros::Time t = ros::Time::now();
  node.odom.publish(odometry(1, 1, 0, 0, 0, t));
  node.cloud.publish(vlp16_cloud(random_points(rng, 50), t));
  ASSERT_NE(node.command_at(t), nullptr);
  ASSERT_TRUE(node.diagnosed(Status::OK, "acting"));
  node.statuses.clear();
  const std::size_t before = node.commands.size();
  ASSERT_TRUE(node.diagnosed(Status::WARN, "no fresh cloud and odometry pair", 3));
  ASSERT_TRUE(spin_until([&] { return node.commands.size() > before; }, 3));
  EXPECT_EQ(node.commands.back().vector.x, 0.0);
  EXPECT_GT(node.commands.back().header.stamp, t);
  EXPECT_TRUE(node.commands.back().header.frame_id.empty());  // answers no cloud
}

// A policy file the node cannot feed, or a bad parameter: exit status 2 and the reason.
void expect_refused(const std::string& ns, const std::map<std::string, XmlRpc::XmlRpcValue>& params,
                    const std::string& why) {
  NodeUnderTest node(ns, params);
  EXPECT_EQ(node.exit_status(), 2) << node.log();
  EXPECT_NE(node.log().find(why), std::string::npos) << node.log();
}

TEST(PolicyNode, RefusesAPolicyFileOfAnotherContractByName) {
  const fs::path dir = deploy_scratch("node_contract");
  const std::string traffic = (dir / "traffic.usvpol").string();
  ScenarioSpec s = scenario("phase1");
  s.observation.targets.count = 3;
  rl::save_policy(spread_policy(s, 4), traffic);
  expect_refused("/refuse_traffic", {{"policy", traffic}},
                 "policy " + traffic + ": a traffic policy (a target channel of 3 vessels");
  const std::string plain = phase1_policy(dir);
  expect_refused("/refuse_layout",
                 {{"policy", plain}, {"expected_layout", "d,theta,u,r,lidar[1x30]"}},
                 "is not ~expected_layout 'd,theta,u,r,lidar[1x30]'");
  expect_refused("/refuse_rings", {{"policy", plain}, {"ring_elevations_deg", xml_list({0, 2})}},
                 "has no ring of ~ring_elevations_deg");
  expect_refused("/refuse_missing", {{"policy", (dir / "none.usvpol").string()}}, "none.usvpol");
  expect_refused("/refuse_no_policy", {}, "parameter ~policy: missing");
  expect_refused("/refuse_timeout", {{"policy", plain}, {"input_timeout", -1.0}},
                 "parameter ~input_timeout: must be positive");
  fs::remove_all(dir);
}

// `cmake --install` of this build, then `roslaunch usv usv_policy.launch` from the installed
// package with its parameter file: the node comes up on the default topics and acts.
TEST(PolicyNode, StartsFromItsInstalledLaunchFile) {
  Fixture f("node_launch");
  const fs::path prefix = f.dir / "prefix";
  const std::string build = std::getenv("USV_BINARY_DIR");
  ASSERT_EQ(
      run("cmake --install " + build + " --prefix " + prefix.string() + " >/dev/null").exit_code,
      0);
  const fs::path share = prefix / "share/usv/ros";
  ASSERT_TRUE(fs::exists(share / "usv_policy_node")) << "no link to the installed node";
  std::vector<std::string> env =
      sil::ros_environment(RosWorld::get().uri(), RosWorld::get().home());
  env.push_back("ROS_PACKAGE_PATH=" + share.string());
  ros::param::set("/usv_policy_node/goal", xml_list({9, 9}));  // beside the file's parameters
  sil::ChildProcess launch({"roslaunch", "usv", "usv_policy.launch", "policy:=" + f.policy}, env,
                           (f.dir / "roslaunch.log").string());
  ros::NodeHandle h;
  ros::Publisher cloud = h.advertise<sensor_msgs::PointCloud2>("/velodyne_points", 10);
  ros::Publisher odom = h.advertise<nav_msgs::Odometry>("/odom", 10);
  std::vector<geometry_msgs::Vector3Stamped> commands;
  ros::Subscriber sub = h.subscribe<geometry_msgs::Vector3Stamped>(
      "/usv/actuators", 10,
      [&](const geometry_msgs::Vector3Stamped::ConstPtr& m) { commands.push_back(*m); });
  ASSERT_TRUE(spin_until(
      [&] {
        return cloud.getNumSubscribers() > 0 && odom.getNumSubscribers() > 0 &&
               sub.getNumPublishers() > 0;
      },
      30))
      << file_bytes((f.dir / "roslaunch.log").string());
  std::mt19937 rng(11);
  const ros::Time t = ros::Time::now();
  odom.publish(odometry(1, 1, 0.7, 0.5, 0, t));
  cloud.publish(vlp16_cloud(random_points(rng, 100), t));
  ASSERT_TRUE(
      spin_until([&] { return !commands.empty() && commands.back().header.stamp == t; }, 5));
  EXPECT_TRUE(commands.back().vector.x != 0 || commands.back().vector.y != 0);
  EXPECT_EQ(launch.stop(), 0);
}

}  // namespace
}  // namespace usv::test

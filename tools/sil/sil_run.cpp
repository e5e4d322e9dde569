#include "sil_run.hpp"

#include "sil_messages.hpp"
#include "sil_session.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <map>
#include <rosbag/view.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Float64.h>

namespace usv::sil {
namespace {

using SteadyClock = std::chrono::steady_clock;

// A recorded command (float32 published as float64) equals `answer` bit for bit.
bool same_bits(double recorded, float answer) {
  const float r = static_cast<float>(recorded);
  return std::memcmp(&r, &answer, sizeof r) == 0;
}

void check_spec(const SilSpec& spec) {
  if (spec.episodes < 1) throw InputError("--episodes: must be at least 1");
  if (spec.worlds < 1 || spec.worlds > 64) throw InputError("--worlds: must be in [1, 64]");
  if (!(spec.command_timeout_s > 0)) throw InputError("--command-timeout: must be positive");
  for (const auto& [path, option] :
       {std::pair{spec.policy, "--policy"}, std::pair{spec.node, "--node"}}) {
    if (!std::filesystem::is_regular_file(path)) {
      throw InputError(std::string(option) + " " + path + ": no such file");
    }
  }
}

// The scenario stepped once per physics step, so that the pose can be published at the physics
// rate; the step limit is the same time. Its own command delay would stack on the node's.
ScenarioSpec per_physics_step(ScenarioSpec s) {
  if (s.step.command_delay_substeps != 0) {
    throw InputError("scenario " + s.name +
                     ": [timing] command delay: the loop's delay is the "
                     "node's own; run the scenario without its realism overlay");
  }
  s.episode.max_steps *= s.step.substeps;
  s.step.substeps = 1;
  return s;
}

// Simulated time of physics step `tick`: from 1 s, as a stamp of 0 means "unset" in ROS.
ros::Time sim_time(std::int64_t tick, std::int64_t dt_ns) {
  ros::Time t;
  t.fromNSec(1'000'000'000LL + tick * dt_ns);
  return t;
}

void count(const EpisodeRecord& ended, SilResult& r) {
  ++r.episodes;
  r.success += ended.outcome == Outcome::kSuccess;
  r.collision += ended.outcome == Outcome::kCollision;
  r.lost += ended.outcome == Outcome::kLost;
  r.diverged += ended.outcome == Outcome::kDiverged;
}

// Worlds [first, first + n) to the end of their first episodes; returns the ticks stepped.
std::int64_t run_batch(const ScenarioSpec& physics, const SilSpec& spec, int first, int n,
                       int substeps, std::int64_t tick, SilSession& session, SilResult& r) {
  EnvConfig config;
  config.num_worlds = n;
  config.seed = spec.seed;
  config.first_world = static_cast<std::uint32_t>(first);
  BatchEnv env(physics, config);
  env.reset();
  const std::vector<std::uint16_t> rings = vlp16_rings(physics);
  const auto dt_ns = static_cast<std::int64_t>(std::llround(physics.step.physics_dt * 1e9));
  session.publish_clock(sim_time(tick, dt_ns));
  for (int w = 0; w < n; ++w) session.publish_goal(w, goal(env, w, sim_time(tick, dt_ns)));
  std::vector<float> actions(2 * static_cast<std::size_t>(n), 0.0f);
  std::vector<char> done(static_cast<std::size_t>(n), 0);
  sensor_msgs::PointCloud2 cloud;
  int remaining = n;
  const std::int64_t start = tick;
  for (std::int64_t k = 0; remaining > 0; ++k, ++tick) {
    const ros::Time t = sim_time(tick, dt_ns);
    session.publish_clock(t);
    for (int w = 0; w < n; ++w) {
      if (!done[w]) session.publish_odometry(w, odometry(env, w, t));
    }
    if (k % substeps == 0) {
      for (int w = 0; w < n; ++w) {
        if (done[w]) continue;
        fill_cloud(env, w, rings, t, cloud);
        session.publish_cloud(w, cloud);
        ++r.clouds;
      }
      r.timeouts += session.wait_for_answers(&r.round_trip);
      for (int w = 0; w < n; ++w) {
        actions[2 * w] = session.link(w).push;
        actions[2 * w + 1] = session.link(w).turn;
      }
    }
    env.step(actions.data());
    for (int w = 0; w < n; ++w) {
      if (done[w] || !(env.terminated()[w] || env.truncated()[w])) continue;
      count(env.episode_records()[w], r);
      r.episode_s += static_cast<double>(k + 1) * physics.step.physics_dt;
      done[w] = 1;
      --remaining;
    }
  }
  r.simulated_s += static_cast<double>(tick - start) * physics.step.physics_dt;
  return tick;
}

using Recorded = std::map<ros::Time, std::pair<double, double>>;

// Publishes one recorded input; for a cloud, awaits the node's answer and compares it.
void replay_one(const rosbag::MessageInstance& m, const Recorded& recorded, SilSession& session,
                ReplayResult& r) {
  if (const auto clock = m.instantiate<rosgraph_msgs::Clock>()) {
    session.publish_clock(clock->clock);
  } else if (const auto goal = m.instantiate<geometry_msgs::PoseStamped>()) {
    session.publish_goal(0, *goal);
  } else if (const auto odom = m.instantiate<nav_msgs::Odometry>()) {
    session.publish_odometry(0, *odom);
  } else if (const auto cloud = m.instantiate<sensor_msgs::PointCloud2>()) {
    session.publish_cloud(0, *cloud);
    ++r.clouds;
    if (session.wait_for_answers(nullptr) > 0) {
      ++r.timeouts;
      return;
    }
    const auto it = recorded.find(cloud->header.stamp);
    const WorldLink& l = session.link(0);
    r.equal += it != recorded.end() && same_bits(it->second.first, l.push) &&
               same_bits(it->second.second, l.turn);
  }
}

}  // namespace

SilResult run_sil(const ScenarioSpec& scenario, const SilSpec& spec, const SilProgress& progress) {
  check_spec(spec);
  const ScenarioSpec physics = per_physics_step(scenario);
  vlp16_rings(physics);  // refuse a lidar the bridge cannot publish before starting anything
  const SteadyClock::time_point start = SteadyClock::now();
  SilSession session(spec, std::min(spec.worlds, spec.episodes), scenario.reward.goal_radius);
  SilResult r;
  std::int64_t tick = 0;
  for (int first = 0; first < spec.episodes; first += session.worlds()) {
    const int n = std::min(session.worlds(), spec.episodes - first);
    tick = run_batch(physics, spec, first, n, scenario.step.substeps, tick, session, r);
    if (progress) progress(r.episodes, spec.episodes);
  }
  session.collect_diagnostics(r);
  r.wall_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
  return r;
}

ReplayResult replay_bag(const SilSpec& spec) {
  SilSpec node_spec = spec;
  node_spec.bag.clear();  // read, not written
  check_spec(node_spec);
  rosbag::Bag bag;
  try {
    bag.open(spec.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw InputError(spec.bag + ": " + e.what());
  }
  const std::string ns = "/usv0";
  // the recorded answer to each cloud, by its stamp
  Recorded recorded;
  for (const rosbag::MessageInstance& m :
       rosbag::View(bag, rosbag::TopicQuery(ns + "/usv/actuators"))) {
    const auto c = m.instantiate<geometry_msgs::Vector3Stamped>();
    // answers only: a watchdog's safe command has no frame
    if (c && !c->header.frame_id.empty()) {
      recorded.emplace(c->header.stamp, std::pair{c->vector.x, c->vector.y});
    }
  }
  double goal_radius = -1;
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(kGoalRadiusTopic))) {
    if (const auto radius = m.instantiate<std_msgs::Float64>()) goal_radius = radius->data;
  }
  if (!(goal_radius > 0)) throw InputError(spec.bag + ": not a usv sil recording (no goal radius)");
  SilSession session(node_spec, 1, goal_radius);
  ReplayResult r;
  const std::vector<std::string> inputs = {"/clock", ns + "/goal", ns + "/odom",
                                           ns + "/velodyne_points"};
  // the messages of one instant in the order the bridge published them (a bag sorts by time
  // only), so that each cloud's odometry is there before its answer is awaited
  std::vector<rosbag::MessageInstance> instant;
  auto publish_instant = [&] {
    const auto rank = [&](std::size_t i) {
      return std::find(inputs.begin(), inputs.end(), instant[i].getTopic()) - inputs.begin();
    };
    std::vector<std::size_t> order(instant.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return rank(a) < rank(b); });
    for (const std::size_t i : order) replay_one(instant[i], recorded, session, r);
    instant.clear();
  };
  for (const rosbag::MessageInstance& m : rosbag::View(bag, rosbag::TopicQuery(inputs))) {
    if (!instant.empty() && m.getTime() != instant.front().getTime()) publish_instant();
    instant.push_back(m);
  }
  publish_instant();
  return r;
}

}  // namespace usv::sil

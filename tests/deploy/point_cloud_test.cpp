// Tests usv_policy_observe against the engine: VLP-16 point clouds synthesized from the env's
// own beams (BatchEnv::cast_beams) in random scenes give BatchEnv's observation within 1e-5.
#include "deploy/deploy_support.hpp"
#include "usv_policy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace usv::test {
namespace {

// VLP-16 ring numbers 0..15 at -15, -13, ..., +15 degrees (Velodyne's ROS driver order).
std::vector<float> vlp16_elevations() {
  std::vector<float> e;
  for (int ring = 0; ring < 16; ++ring)
    e.push_back(static_cast<float>((-15 + 2 * ring) * kPi / 180));
  return e;
}

// A PointCloud2-like point: x, y, z, intensity, ring, padding (22 bytes per point, unaligned).
constexpr std::size_t kStep = 22, kRingOffset = 16;

struct Cloud {
  std::vector<unsigned char> bytes;
  std::size_t count = 0;
  void add(float x, float y, float z, std::uint16_t ring) {
    bytes.resize(bytes.size() + kStep, 0);
    unsigned char* p = bytes.data() + count * kStep;
    const float xyz[4] = {x, y, z, 42.0f};
    std::memcpy(p, xyz, sizeof xyz);
    std::memcpy(p + kRingOffset, &ring, 2);
    ++count;
  }
};

// A scene with every obstacle kind ahead of the start (phase 1's arena emptied): buoys, drums and
// reefs at random places, sizes and heights, some lower than the upper ring passes.
ScenarioSpec random_scene(unsigned seed) {
  ScenarioSpec s = open_water();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 9; ++i) {
    ObstacleSpec o;
    o.kind = static_cast<ObstacleKind>(i % 3);
    // ahead of the fixed start, within the lidar's view and the arena
    const double distance = 2.8 + 6.2 * u(rng);
    const double bearing = s.episode.start_heading + 1.4 * u(rng) - 0.7;
    o.x = s.episode.start_x + distance * std::cos(bearing);
    o.y = s.episode.start_y + distance * std::sin(bearing);
    o.radius = 0.15 + 0.4 * u(rng);
    o.length = 0.5 + 2.0 * u(rng);
    o.width = 0.3 + 1.0 * u(rng);
    o.yaw = 3.0 * u(rng);
    o.height = o.kind == ObstacleKind::kReef ? 0.03 + 0.2 * u(rng) : 0.2 + 0.8 * u(rng);
    s.obstacles.push_back(o);
  }
  s.lidar.noise_variance = 0;
  return s;
}

struct SceneCheck {
  int worlds_checked = 0, returns = 0;
  float worst = 0;
};

// Steps `env` with random actions and compares, in every world and step, the engine's
// observation with the one built from a synthesized point cloud, in both ring modes.
void check_scene(BatchEnv& env, usv_policy* p, unsigned seed, SceneCheck& check) {
  const int worlds = env.num_worlds(), d = env.obs_dim(), beams = env.num_beams();
  const EnvSpec& spec = env.spec();
  const std::vector<float> angles = env.beam_angles();
  const std::vector<float> vlp = vlp16_elevations();
  const std::vector<double>& elevations = env.scenario().lidar.ring_elevations;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  std::vector<float> actions(2 * worlds), ranges(static_cast<std::size_t>(spec.num_rings) * beams);
  std::vector<float> observation(d);
  env.reset();
  for (int step = 0; step < 12; ++step) {
    for (int w = 0; w < worlds; ++w) {
      actions[2 * w] = 0.3f + 0.7f * u(rng);
      actions[2 * w + 1] = 2.0f * u(rng) - 1.0f;
    }
    env.step(actions.data());
    for (int w = 0; w < worlds; ++w) {
      env.cast_beams(w, ranges.data());
      Cloud cloud;
      for (int k = 0; k < spec.num_rings; ++k) {
        const float slope = static_cast<float>(std::tan(elevations[k]));
        const auto ring =
            static_cast<std::uint16_t>(std::lround((elevations[k] * 180 / kPi + 15) / 2));
        for (int b = 0; b < beams; ++b) {
          const float r = ranges[static_cast<std::size_t>(k) * beams + b];
          const float c = std::cos(angles[b]), s = std::sin(angles[b]);
          if (r < spec.max_range) {
            cloud.add(r * c, r * s, r * slope, ring);
            ++check.returns;
          } else if (slope < 0) {
            // the water where a descending ring meets it, and past it: not obstacles
            const float water = spec.ring_reach[k] * (1.02f + 0.5f * u(rng));
            cloud.add(water * c, water * s, water * slope, ring);
          }
        }
      }
      // the other 13 rings of the VLP-16 see things too: not part of the observation
      for (int ring = 0; ring < 16; ++ring) {
        const double e = vlp[ring];
        bool observed = false;
        for (const double o : elevations) observed = observed || std::fabs(o - e) < 1e-6;
        if (observed) continue;
        for (int i = 0; i < 40; ++i) {
          const float a = 3.0f * u(rng) - 1.5f, r = 0.4f + 6.0f * u(rng);
          cloud.add(r * std::cos(a), r * std::sin(a), r * static_cast<float>(std::tan(e)),
                    static_cast<std::uint16_t>(ring));
        }
      }
      // behind the boat (outside a frontal fan) and below the water (a reflection): dropped
      const bool all_round = env.scenario().lidar.fan > 2 * kPi - 1e-9;
      for (int i = 0; i < 20; ++i) {
        const float a = 1.7f + 2.8f * u(rng), r = 0.5f + 5.0f * u(rng);
        if (!all_round) cloud.add(r * std::cos(a), r * std::sin(a), r * std::tan(vlp[8]), 8);
        cloud.add(0.6f + u(rng), 0.5f - u(rng), -0.5f - u(rng), 4);  // -7 degree ring
      }
      const State& st = env.state();
      const usv_policy_navigation nav{st.hull_x[w], st.hull_y[w],    st.hull_psi[w], st.hull_u[w],
                                      st.hull_r[w], env.goal_x()[w], env.goal_y()[w]};
      const float* expected = env.observations() + static_cast<std::size_t>(w) * d;
      for (const bool by_number : {true, false}) {
        const usv_policy_point_cloud pc{cloud.bytes.data(),
                                        cloud.count,
                                        kStep,
                                        0,
                                        by_number ? static_cast<std::ptrdiff_t>(kRingOffset) : -1,
                                        vlp.data(),
                                        16};
        ASSERT_EQ(usv_policy_observe(p, &pc, &nav, observation.data()), 0)
            << usv_policy_last_error(p);
        for (int i = 0; i < d; ++i) {
          const float error = std::fabs(observation[i] - expected[i]);
          check.worst = std::max(check.worst, error);
          ASSERT_LE(error, 1e-5f) << "world " << w << " step " << step << " index " << i
                                  << (by_number ? " (ring numbers)" : " (elevations)");
        }
      }
      ++check.worlds_checked;
    }
  }
}

// check_scene in `worlds` worlds of `scene` under `seed`, for a policy file of the scene's
// contract (spread_policy's weights of `policy_seed`, `seed` by default) in a scratch folder.
void check_policy_in(const ScenarioSpec& scene, const std::string& folder, unsigned seed,
                     int worlds, SceneCheck& check, int policy_seed = -1) {
  const fs::path dir = deploy_scratch(folder);
  const std::string path = (dir / "p.usvpol").string();
  rl::save_policy(spread_policy(scene, policy_seed < 0 ? seed : policy_seed), path);
  char error[512];
  usv_policy* p = usv_policy_load(path.c_str(), error, sizeof error);
  ASSERT_NE(p, nullptr) << error;
  EnvConfig config;
  config.num_worlds = worlds;
  config.seed = seed;
  BatchEnv env(scene, config);
  check_scene(env, p, seed, check);
  usv_policy_free(p);
  fs::remove_all(dir);
}

TEST(PointCloudObservation, EqualsTheEnginesInRandomScenes) {
  SceneCheck check;
  for (const unsigned seed : {1u, 2u, 3u, 4u}) {
    check_policy_in(random_scene(seed), "cloud" + std::to_string(seed), seed, 6, check);
  }
  // the shipped scenarios' own obstacle fields and scales (phase 2's random layouts)
  for (const std::string name : {"phase1", "phase2"}) {
    ScenarioSpec scene = scenario(name);
    scene.lidar.noise_variance = 0;
    check_policy_in(scene, "cloud_" + name, 11, 8, check, 5);
  }
  EXPECT_EQ(check.worlds_checked, 4 * 6 * 12 + 2 * 8 * 12);
  EXPECT_GT(check.returns, 5000);  // the scenes put obstacles in view
  std::printf("point-cloud observation: %d world steps, %d returns, worst error %.3g\n",
              check.worlds_checked, check.returns, static_cast<double>(check.worst));
}

// The wide lidar (docs/learner.md#memory-and-view): five of the VLP-16's rings all round to
// 25 m, obstacles on every side.
TEST(PointCloudObservation, EqualsTheEnginesWithTheWideLidar) {
  SceneCheck check;
  for (const unsigned seed : {7u, 8u}) {
    ScenarioSpec scene = random_scene(seed);
    scene.lidar.ring_elevations = {1.0 * kPi / 180, -1.0 * kPi / 180, -3.0 * kPi / 180,
                                   -7.0 * kPi / 180, -15.0 * kPi / 180};
    scene.lidar.fan = 2 * kPi;
    scene.lidar.sectors = 60;
    scene.lidar.max_range = 25;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int i = 0; i < 6; ++i) {  // abeam and astern, out to 20 m
      ObstacleSpec o;
      const double distance = 3 + 17 * u(rng);
      const double bearing = scene.episode.start_heading + kPi / 2 + kPi * u(rng);
      o.x = scene.episode.start_x + distance * std::cos(bearing);
      o.y = scene.episode.start_y + distance * std::sin(bearing);
      o.radius = 0.2 + 0.3 * u(rng);
      o.height = 0.3 + 0.7 * u(rng);
      scene.obstacles.push_back(o);
    }
    ASSERT_EQ(describe(scene).obs_dim, 4 + 5 * 60);
    check_policy_in(scene, "cloud_wide" + std::to_string(seed), seed, 4, check);
  }
  EXPECT_EQ(check.worlds_checked, 2 * 4 * 12);
  EXPECT_GT(check.returns, 2000);
}

// One point straight ahead on the upper ring: sector 15 of ring 0 (the bow is the fan's middle)
// at its range, every other feature at max range; bad layouts are refused with a reason.
TEST(PointCloudObservation, OnePointAndBadLayouts) {
  const ScenarioSpec scene = open_water();
  const fs::path dir = deploy_scratch("cloud_one");
  const std::string path = (dir / "p.usvpol").string();
  rl::save_policy(spread_policy(scene, 2), path);
  char error[512];
  usv_policy* p = usv_policy_load(path.c_str(), error, sizeof error);
  ASSERT_NE(p, nullptr) << error;
  const EnvSpec spec = describe(scene);
  const float e = static_cast<float>(scene.lidar.ring_elevations[0]);
  const float xyz[3] = {4.0f, 0.01f, 4.0f * std::tan(e)};
  const usv_policy_point_cloud cloud{xyz, 1, 12, 0, -1, nullptr, 0};
  const usv_policy_navigation nav{2, 3, kPi / 2, 0.5, -0.2, 2, 13};  // goal 10 m dead ahead
  std::vector<float> obs(spec.obs_dim);
  ASSERT_EQ(usv_policy_observe(p, &cloud, &nav, obs.data()), 0) << usv_policy_last_error(p);
  EXPECT_NEAR(obs[kObsGoalDistance], 10.0f * spec.scale.goal_distance, 1e-6f);
  EXPECT_NEAR(obs[kObsGoalBearing], 0.0f, 1e-5f);
  EXPECT_FLOAT_EQ(obs[kObsSurge], 0.5f * spec.scale.surge);
  EXPECT_FLOAT_EQ(obs[kObsYawRate], -0.2f * spec.scale.yaw_rate);
  for (int f = 0; f < spec.num_rings * spec.sectors; ++f) {
    const float expected = f == spec.sectors / 2 ? std::hypot(4.0f, 0.01f) : spec.max_range;
    EXPECT_FLOAT_EQ(obs[kObsLidar + f], expected * spec.scale.range) << "feature " << f;
  }
  const usv_policy_point_cloud short_step{xyz, 1, 8, 0, -1, nullptr, 0};
  EXPECT_EQ(usv_policy_observe(p, &short_step, &nav, obs.data()), -1);
  EXPECT_NE(std::string(usv_policy_last_error(p)).find("point_step"), std::string::npos);
  const usv_policy_point_cloud no_table{xyz, 1, 16, 0, 12, nullptr, 0};
  EXPECT_EQ(usv_policy_observe(p, &no_table, &nav, obs.data()), -1);
  EXPECT_NE(std::string(usv_policy_last_error(p)).find("ring_elevations"), std::string::npos);
  EXPECT_EQ(usv_policy_observe(p, nullptr, &nav, obs.data()), -1);
  usv_policy_free(p);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace usv::test

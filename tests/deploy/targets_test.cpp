// Tests rl/deploy/src/targets.cpp and policy file version 3: a traffic policy's target channel
// settings carried in the file, read alike by libusvpolicy and rl::load_policy, and the channel
// a boat builds from its AIS targets bitwise the engine's for the same vessels.
#include "deploy_support.hpp"
#include "support/scratch_dir.hpp"
#include "traffic/traffic.hpp"
#include "usv_policy.h"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace usv {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(PolicyTargets, AChannelPolicyIsVersionThreeAndRoundTrips) {
  const test::ScratchDir scratch;
  const test::fs::path dir = scratch.path();
  const ScenarioSpec scenario = test::scenario("traffic/head-on");
  const rl::Policy p = test::spread_policy(scenario, 3);
  ASSERT_EQ(p.obs_dim(), 94 + 4 * kTargetFeatures);
  EXPECT_EQ(p.contract.target_count, 4);
  for (const char* name : {"p.usvpol", "p.json"}) {
    const std::string path = (dir / name).string();
    rl::save_policy(p, path);
    const rl::Policy back = rl::load_policy(path);
    EXPECT_EQ(back.contract.target_count, 4) << name;
    EXPECT_EQ(back.contract.target_range, 50.0) << name;
    EXPECT_EQ(back.contract.target_tcpa_horizon, scenario.observation.targets.tcpa_horizon);
    EXPECT_EQ(back.contract.target_scale.velocity, p.contract.target_scale.velocity) << name;
  }
  std::uint32_t version = 0;
  std::memcpy(&version, read_bytes((dir / "p.usvpol").string()).data() + 8, 4);
  EXPECT_EQ(version, 3u);
  // a policy without a channel is still the version-2 file it was
  rl::save_policy(test::spread_policy(test::scenario("phase2"), 3), (dir / "q.usvpol").string());
  std::memcpy(&version, read_bytes((dir / "q.usvpol").string()).data() + 8, 4);
  EXPECT_EQ(version, 2u);
  // a count that the observation has no room for is refused by both
  rl::Policy bad = p;
  bad.contract.target_count = 3;
  EXPECT_THROW(rl::save_policy(bad, (dir / "bad.usvpol").string()), InputError);
}

TEST(PolicyTargets, TheLibraryBuildsTheEnginesChannelBitwise) {
  const test::ScratchDir scratch;
  const test::fs::path dir = scratch.path();
  const ScenarioSpec scenario = test::scenario("traffic/random");
  const std::string path = (dir / "p.usvpol").string();
  rl::save_policy(test::spread_policy(scenario, 5), path);
  char error[256];
  usv_policy* policy = usv_policy_load(path.c_str(), error, sizeof error);
  ASSERT_NE(policy, nullptr) << error;
  EXPECT_EQ(usv_policy_num_targets(policy), 4);
  EXPECT_EQ(usv_policy_target_range(policy), 50.0);
  EnvConfig config;
  config.num_worlds = 16;
  config.seed = 9;
  BatchEnv env(scenario, config);
  std::vector<float> actions(32, 0.6f);
  const EnvSpec& spec = env.spec();
  int listed = 0;
  for (int step = 0; step < 60; ++step) {
    for (int w = 0; w < 16; ++w) {
      const State& s = env.state();
      const colregs::Ship own =
          detail::own_ship(s.hull_x[w], s.hull_y[w], s.hull_psi[w], s.hull_u[w], s.hull_v[w]);
      std::vector<usv_policy_target> targets;
      const int first = w * env.num_obstacles() + env.traffic_first()[w];
      for (int k = 0; k < env.traffic_counts()[w]; ++k) {
        targets.push_back({env.obstacle_x()[first + k], env.obstacle_y()[first + k],
                           env.obstacle_vx()[first + k], env.obstacle_vy()[first + k]});
      }
      const usv_policy_navigation nav{s.hull_x[w], s.hull_y[w], s.hull_psi[w], 0, 0, 0, 0};
      std::vector<float> obs(spec.obs_dim, -7.0f);
      ASSERT_EQ(usv_policy_observe_targets(policy, &nav, own.vx, own.vy, targets.data(),
                                           targets.size(), obs.data()),
                0)
          << usv_policy_last_error(policy);
      const float* engine = env.observations() + static_cast<std::size_t>(w) * spec.obs_dim;
      for (int i = spec.target_offset; i < spec.obs_dim; ++i) {
        ASSERT_EQ(obs[i], engine[i]) << "world " << w << " step " << step << " entry " << i;
      }
      EXPECT_EQ(obs[0], -7.0f);  // only the channel is written
      listed += obs[spec.target_offset] == 1.0f;
    }
    env.step(actions.data());
  }
  EXPECT_GT(listed, 100);
  usv_policy_free(policy);
}

TEST(PolicyTargets, ObservingTargetsNeedsTheChannelsSettings) {
  const test::ScratchDir scratch;
  const test::fs::path dir = scratch.path();
  const std::string path = (dir / "p.usvpol").string();
  rl::save_policy(test::spread_policy(test::scenario("phase2"), 5), path);
  usv_policy* policy = usv_policy_load(path.c_str(), nullptr, 0);
  ASSERT_NE(policy, nullptr);
  EXPECT_EQ(usv_policy_num_targets(policy), 0);
  const usv_policy_navigation nav{0, 0, 0, 0, 0, 1, 1};
  std::vector<float> obs(94);
  EXPECT_EQ(usv_policy_observe_targets(policy, &nav, 0, 0, nullptr, 0, obs.data()), -1);
  EXPECT_NE(std::string(usv_policy_last_error(policy)).find("no target channel"),
            std::string::npos);
  usv_policy_free(policy);
  // a traffic policy written before version 3 (no channel settings): it acts, and says why it
  // cannot observe its targets
  rl::Policy old = test::spread_policy(test::scenario("traffic/head-on"), 5);
  old.contract.target_count = 0;
  rl::save_policy(old, path);
  policy = usv_policy_load(path.c_str(), nullptr, 0);
  ASSERT_NE(policy, nullptr);
  EXPECT_EQ(usv_policy_num_targets(policy), 4);
  EXPECT_EQ(usv_policy_target_range(policy), 0.0);
  std::vector<float> channel_obs(old.obs_dim(), 0.0f), action(2);
  EXPECT_EQ(usv_policy_act(policy, channel_obs.data(), action.data()), 0);
  EXPECT_EQ(usv_policy_observe_targets(policy, &nav, 0, 0, nullptr, 0, channel_obs.data()), -1);
  EXPECT_NE(std::string(usv_policy_last_error(policy)).find("version-2"), std::string::npos);
  usv_policy_free(policy);
}

}  // namespace
}  // namespace usv

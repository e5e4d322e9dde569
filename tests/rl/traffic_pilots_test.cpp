// Tests rl/src/policy/traffic_pilots.cpp: policy files as the pilots of self-play traffic, read
// as the boat's own policy would be, refused by the scenario's file, line and key when they are
// of another contract, and bitwise the same for any thread count.
#include "usvrl/policy/traffic_pilots.hpp"

#include "support/scenario_text.hpp"
#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"
#include "usvrl/ppo/ppo.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace usv::rl {
namespace {

std::string self_play_text(const std::string& policy) {
  std::ifstream in(test::kTrafficDir + "/self-play.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string shipped = "../../runs/traffic/policy.usvpol";
  for (std::size_t at = s.find(shipped); at != std::string::npos; at = s.find(shipped)) {
    s.replace(at, shipped.size(), policy);
  }
  return s;
}

std::string write_policy(const test::ScratchDir& dir, int obs_dim) {
  ActorCritic model(obs_dim, 2, modern_profile(), 0.3, 4);
  const std::string path = dir.file("policy_" + std::to_string(obs_dim) + ".usvpol");
  save_policy(policy_from_model(model, "traffic-self-play"), path);
  return path;
}

EnvConfig config(int worlds, int threads) {
  EnvConfig c;
  c.num_worlds = worlds;
  c.num_threads = threads;
  c.seed = 11;
  return c;
}

std::string attach_error(const std::string& text) {
  BatchEnv env(parse_scenario(text, "self.toml", test::kTrafficDir), config(2, 1));
  try {
    attach_traffic_pilots(env, 1);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TrafficPilots, APolicyOfTheScenariosContractOrItsPrefixSteersTheVessels) {
  const test::ScratchDir dir;
  for (const int obs_dim : {122, 94}) {  // with the target channel, and the paper's prefix
    const std::string text = self_play_text(write_policy(dir, obs_dim));
    BatchEnv env(parse_scenario(text, "self.toml", test::kTrafficDir), config(4, 1));
    ASSERT_EQ(env.obs_dim(), 122);
    attach_traffic_pilots(env, 1);
    std::vector<float> a(8, 0.5f);
    for (int i = 0; i < 40; ++i) env.step(a.data());
    float moved = 0;
    for (int k = 0; k < 4 * env.pilot_lanes(); ++k) {
      moved = std::max(moved, std::abs(env.pilot_state().hull_u[k]));
    }
    EXPECT_GT(moved, 0.1f) << obs_dim;
  }
}

TEST(TrafficPilots, APolicyOfAnotherContractIsRefusedByFileLineAndKey) {
  const test::ScratchDir dir;
  const std::string text = self_play_text(write_policy(dir, 50));
  const std::string where = "self.toml:" + std::to_string(test::line_of(text, "policy = ")) +
                            ": traffic.vessels[0].policy";
  const std::string error = attach_error(text);
  EXPECT_NE(error.find(where), std::string::npos) << error;
  EXPECT_NE(error.find("another contract"), std::string::npos) << error;
  EXPECT_NE(error.find("obs_dim: 50"), std::string::npos) << error;
  const std::string missing = attach_error(self_play_text(dir.file("nowhere.usvpol")));
  EXPECT_NE(missing.find(where), std::string::npos) << missing;
  EXPECT_NE(missing.find("nowhere.usvpol"), std::string::npos) << missing;
}

TEST(TrafficPilots, AContractNamesTheFirstFieldThatDiffers) {
  const ScenarioSpec s = parse_scenario(self_play_text("p.usvpol"), "self.toml", test::kTrafficDir);
  const ObservationContract own = observation_contract(s);
  EXPECT_EQ(contract_mismatch(own, own), "");
  ObservationContract other = own;
  other.sectors = 20;
  EXPECT_EQ(contract_mismatch(other, own), "contract.sectors: 20, the scenario's 30");
  other = own;
  other.action_period = 0.2;
  EXPECT_NE(contract_mismatch(other, own).find("contract.action_period"), std::string::npos);
  other = own;
  other.scale.range *= 2;
  EXPECT_NE(contract_mismatch(other, own).find("contract.scale.range"), std::string::npos);
  other.present = false;  // a version-1 file carries none
  EXPECT_EQ(contract_mismatch(other, own), "");
}

TEST(TrafficPilots, SelfPlayIsBitwiseTheSameForAnyThreadCount) {
  const test::ScratchDir dir;
  const ScenarioSpec s =
      parse_scenario(self_play_text(write_policy(dir, 122)), "self.toml", test::kTrafficDir);
  const auto run = [&](int threads) {
    BatchEnv env(s, config(16, threads));
    attach_traffic_pilots(env, threads);
    std::vector<float> a(32);
    for (int i = 0; i < 320; ++i) {
      for (int w = 0; w < 16; ++w) a[2 * w] = 1.0f, a[2 * w + 1] = 0.3f * ((w + i / 40) % 3 - 1);
      env.step(a.data());
    }
    return env.state_hash();
  };
  EXPECT_EQ(run(1), run(2));
}

}  // namespace
}  // namespace usv::rl

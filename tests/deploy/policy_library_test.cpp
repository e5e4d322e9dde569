// Tests rl/deploy (libusvpolicy): actions bitwise as rl's Policy::act, sampling by Philox, no
// allocation after load, independent handles, clear errors for bad files.
#include "deploy/deploy_support.hpp"
#include "support/counting_allocator.hpp"
#include "usv_policy.h"

#include "usv/fnv.hpp"
#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

namespace usv::test {
namespace {

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool bitwise_equal(const float* a, const float* b, std::size_t n) {
  return std::memcmp(a, b, n * sizeof(float)) == 0;
}

struct Fixture {
  ScenarioSpec scenario = test::scenario("phase2");
  rl::Policy policy = spread_policy(scenario, 21);
  fs::path dir;
  std::string path;
  explicit Fixture(const std::string& name) : dir(deploy_scratch(name)) {
    path = (dir / "p.usvpol").string();
    rl::save_policy(policy, path);
  }
  ~Fixture() { fs::remove_all(dir); }
};

usv_policy* load(const std::string& path) {
  char error[512];
  usv_policy* p = usv_policy_load(path.c_str(), error, sizeof error);
  EXPECT_NE(p, nullptr) << error;
  return p;
}

TEST(PolicyLibrary, ActionsAreBitwisePolicyActs) {
  Fixture f("bitwise");
  usv_policy* p = load(f.path);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(usv_policy_obs_dim(p), f.policy.obs_dim());
  EXPECT_EQ(usv_policy_action_dim(p), 2);
  EXPECT_EQ(usv_policy_parameter_count(p), f.policy.parameter_count());
  EXPECT_STREQ(usv_policy_scenario(p), "phase2");
  EXPECT_EQ(usv_policy_observation_layout(p), f.policy.observation_layout);
  EXPECT_EQ(usv_policy_has_observation_contract(p), 1);
  EXPECT_DOUBLE_EQ(usv_policy_action_period(p), describe(f.scenario).action_period);
  EXPECT_EQ(usv_policy_num_rings(p), 3);
  EXPECT_DOUBLE_EQ(usv_policy_ring_elevation(p, 1), f.scenario.lidar.ring_elevations[1]);
  EXPECT_TRUE(std::isnan(usv_policy_ring_elevation(p, 3)));

  const int n = 53, d = f.policy.obs_dim();
  const std::vector<float> obs = random_observations(n, d, 5);
  std::vector<float> expected(2 * n), batch(2 * n), one(2);
  f.policy.act(obs.data(), n, expected.data());
  ASSERT_EQ(usv_policy_act_batch(p, obs.data(), n, batch.data()), 0);
  EXPECT_TRUE(bitwise_equal(batch.data(), expected.data(), batch.size()));
  // a batch at an offset: the same bits
  ASSERT_EQ(usv_policy_act_batch(p, obs.data() + d, 3, batch.data()), 0);
  EXPECT_TRUE(bitwise_equal(batch.data(), expected.data() + 2, 6));
  float spread = 0;
  for (int w = 0; w < n; ++w) {
    ASSERT_EQ(usv_policy_act(p, &obs[static_cast<std::size_t>(w) * d], one.data()), 0);
    EXPECT_TRUE(bitwise_equal(one.data(), &expected[2 * w], 2)) << "observation " << w;
    spread = std::max(spread, std::fabs(one[1]));
  }
  EXPECT_GT(spread, 0.3f);  // the actions are not all near 0, so the comparison means something
  usv_policy_free(p);
}

TEST(PolicyLibrary, SampledActionsAreTheTrainersPhiloxDraws) {
  Fixture f("sampled");
  usv_policy* p = load(f.path);
  ASSERT_NE(p, nullptr);
  const int n = 20, d = f.policy.obs_dim();
  const std::vector<float> obs = random_observations(n, d, 6);
  std::vector<float> mean(2 * n), sampled(2 * n), again(2 * n), other(2 * n);
  f.policy.mean_action(obs.data(), n, mean.data());
  ASSERT_EQ(usv_policy_act_batch_sampled(p, obs.data(), n, 77, 3, 9, sampled.data()), 0);
  ASSERT_EQ(usv_policy_act_batch_sampled(p, obs.data(), n, 77, 3, 9, again.data()), 0);
  ASSERT_EQ(usv_policy_act_batch_sampled(p, obs.data(), n, 78, 3, 9, other.data()), 0);
  EXPECT_TRUE(bitwise_equal(sampled.data(), again.data(), sampled.size()));
  EXPECT_FALSE(bitwise_equal(sampled.data(), other.data(), sampled.size()));
  for (int w = 0; w < n; ++w) {
    Rng rng(77, static_cast<std::uint32_t>(w), 3, 9, RngStream::kPolicy);
    for (int k = 0; k < 2; ++k) {
      const float a = mean[2 * w + k] + std::exp(f.policy.log_std[k]) * float(rng.normal());
      const float env = std::clamp(kPolicyActionScale[k] * a + kPolicyActionOffset[k],
                                   kActionLow[k], kActionHigh[k]);
      EXPECT_EQ(sampled[2 * w + k], env) << "observation " << w << " action " << k;
    }
  }
  float single[2];
  ASSERT_EQ(usv_policy_act_sampled(p, obs.data(), 77, 3, 9, single), 0);
  EXPECT_TRUE(bitwise_equal(single, sampled.data(), 2));  // world 0 of the batch
  usv_policy_free(p);
}

TEST(PolicyLibrary, NothingIsAllocatedAfterLoad) {
  Fixture f("allocation");
  usv_policy* p = load(f.path);
  ASSERT_NE(p, nullptr);
  const int n = 40, d = f.policy.obs_dim();
  const std::vector<float> obs = random_observations(n, d, 7);
  std::vector<float> actions(2 * n), observation(d);
  const std::vector<float> cloud = {1.0f, 0.2f, -0.05f, 3.0f, -1.0f, 0.05f};
  const usv_policy_point_cloud pc{cloud.data(), 2, 12, 0, -1, nullptr, 0};
  const usv_policy_navigation nav{1, 2, 0.3, 0.8, 0.1, 9, -4};
  const long before = allocation_count();
  for (int repeat = 0; repeat < 20; ++repeat) {
    ASSERT_EQ(usv_policy_act(p, obs.data(), actions.data()), 0);
    ASSERT_EQ(usv_policy_act_batch(p, obs.data(), n, actions.data()), 0);
    ASSERT_EQ(usv_policy_act_batch_sampled(p, obs.data(), n, 1, 2, 3, actions.data()), 0);
    ASSERT_EQ(usv_policy_observe(p, &pc, &nav, observation.data()), 0);
  }
  EXPECT_EQ(usv_policy_act(p, nullptr, actions.data()), -1);  // errors do not allocate either
  EXPECT_EQ(allocation_count(), before);
  EXPECT_NE(std::string(usv_policy_last_error(p)).find("NULL"), std::string::npos);
  usv_policy_free(p);
}

TEST(PolicyLibrary, TwoHandlesActOnTwoThreads) {
  Fixture f("threads");
  const int n = 300, d = f.policy.obs_dim();
  const std::vector<float> obs = random_observations(n, d, 8);
  std::vector<float> expected(2 * n);
  f.policy.act(obs.data(), n, expected.data());
  std::vector<float> out[2] = {std::vector<float>(2 * n), std::vector<float>(2 * n)};
  usv_policy* handles[2] = {load(f.path), load(f.path)};
  ASSERT_NE(handles[0], nullptr);
  ASSERT_NE(handles[1], nullptr);
  std::thread threads[2];
  for (int t = 0; t < 2; ++t) {
    threads[t] = std::thread([&, t] {
      // one action at a time, interleaving with the other thread's use of its own handle
      for (int repeat = 0; repeat < 5; ++repeat) {
        for (int w = 0; w < n; ++w) {
          usv_policy_act(handles[t], &obs[static_cast<std::size_t>(w) * d], &out[t][2 * w]);
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  for (int t = 0; t < 2; ++t) {
    EXPECT_TRUE(bitwise_equal(out[t].data(), expected.data(), expected.size())) << "thread " << t;
    usv_policy_free(handles[t]);
  }
}

// Loads `bytes` from memory; expects NULL and an error naming `name` and containing `word`.
void expect_refused(const std::string& bytes, const std::string& word) {
  char error[512] = "untouched";
  usv_policy* p =
      usv_policy_load_memory(bytes.data(), bytes.size(), "bad.usvpol", error, sizeof error);
  EXPECT_EQ(p, nullptr) << "accepted a file that should say: " << word;
  usv_policy_free(p);
  const std::string message = error;
  EXPECT_EQ(message.rfind("bad.usvpol: ", 0), 0u) << message;
  EXPECT_NE(message.find(word), std::string::npos) << message;
}

TEST(PolicyLibrary, BadFilesGiveAnErrorStringAndNoHandle) {
  Fixture f("bad");
  const std::string bytes = read_bytes(f.path);
  // every truncation: whatever the cut, a message and no handle
  for (std::size_t size = 0; size < bytes.size(); size += size < 2048 ? 1 : 4099) {
    expect_refused(bytes.substr(0, size), size < 8 ? "magic" : "truncated");
  }
  // corruptions: flipped bytes anywhere are refused (header checks or the checksum)
  for (std::size_t at = 8; at < bytes.size(); at += 997) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x24);
    char error[512];
    usv_policy* p =
        usv_policy_load_memory(flipped.data(), flipped.size(), "bad.usvpol", error, sizeof error);
    EXPECT_EQ(p, nullptr) << "byte " << at;
    EXPECT_GT(std::strlen(error), 12u);
    usv_policy_free(p);
  }
  std::string weights = bytes;
  weights[bytes.size() / 2] ^= 0x10;  // inside the first layer's weights: only the checksum sees
  expect_refused(weights, "checksum: mismatch");
  std::string magic = bytes;
  magic[3] = 'X';
  expect_refused(magic, "magic");
  std::string version = bytes;
  version[8] = 4;
  expect_refused(version, "version: 4 unsupported");
  std::string checksum = bytes;
  checksum.back() ^= 0x01;
  expect_refused(checksum, "checksum");
  expect_refused(bytes + '\0', "trailing");
  expect_refused("{\"format\": \"usv-policy\"}", "JSON");
  expect_refused("", "magic");

  char error[512];
  EXPECT_EQ(usv_policy_load((f.dir / "missing.usvpol").c_str(), error, sizeof error), nullptr);
  EXPECT_NE(std::string(error).find("cannot open"), std::string::npos) << error;
  EXPECT_EQ(usv_policy_load(nullptr, error, sizeof error), nullptr);
  usv_policy* good = usv_policy_load_memory(bytes.data(), bytes.size(), "ok", nullptr, 0);
  EXPECT_NE(good, nullptr);  // a null error buffer is allowed
  usv_policy_free(good);
  char tiny[8];  // a short buffer gets a cut, terminated message
  EXPECT_EQ(usv_policy_load_memory("", 0, "bad.usvpol", tiny, sizeof tiny), nullptr);
  EXPECT_EQ(std::strlen(tiny), 7u);
}

// A version-1 file (no contract) loads and acts; observing says why it cannot.
TEST(PolicyLibrary, VersionOneFilesActButCannotObserve) {
  Fixture f("version1");
  rl::Policy old = f.policy;
  old.contract = rl::ObservationContract{};
  rl::save_policy(old, f.path);
  std::string bytes = read_bytes(f.path);
  // version 1 is version 2 without the contract's presence word before the checksum
  bytes.erase(bytes.size() - 12, 4);
  bytes[8] = 1;
  const std::uint64_t h = fnv1a(bytes.data(), bytes.size() - 8);
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
  std::ofstream(f.path, std::ios::binary | std::ios::trunc) << bytes;
  const rl::Policy reread = rl::load_policy(f.path);  // rl reads version 1 too
  EXPECT_FALSE(reread.contract.present);
  usv_policy* p = load(f.path);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(usv_policy_has_observation_contract(p), 0);
  const std::vector<float> obs = random_observations(1, f.policy.obs_dim(), 9);
  float expected[2], action[2];
  f.policy.act(obs.data(), 1, expected);
  ASSERT_EQ(usv_policy_act(p, obs.data(), action), 0);
  EXPECT_TRUE(bitwise_equal(action, expected, 2));
  std::vector<float> observation(f.policy.obs_dim());
  const usv_policy_point_cloud pc{obs.data(), 0, 12, 0, -1, nullptr, 0};
  const usv_policy_navigation nav{};
  EXPECT_EQ(usv_policy_observe(p, &pc, &nav, observation.data()), -1);
  EXPECT_NE(std::string(usv_policy_last_error(p)).find("contract"), std::string::npos);
  usv_policy_free(p);
}

}  // namespace
}  // namespace usv::test

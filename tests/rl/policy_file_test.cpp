// Tests rl/src/policy/policy_file.cpp and its codecs: the deployable actor's file, its
// errors.
#include "usvrl/policy/policy_file.hpp"

#include "policy_fixtures.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace usv::rl {
namespace {

using namespace test_policy;

// What `load_policy` must throw for `bytes`: an InputError naming the file and `field`.
void expect_refused(const fs::path& path, const std::string& bytes, const std::string& field,
                    int expected_obs_dim = 0) {
  write_bytes(path, bytes);
  try {
    load_policy(path.string(), expected_obs_dim);
    ADD_FAILURE() << "accepted a file that should fail on " << field;
  } catch (const InputError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(field), std::string::npos) << message;
  }
}

TEST(PolicyFile, PaperActorHas180482Parameters) {
  const ActorCritic model(94, 2, paper_profile(), 0.3, 1);
  const Policy p = policy_from_model(model, "phase1");
  EXPECT_EQ(p.parameter_count(), 180482);
  EXPECT_EQ(p.obs_dim(), 94);
  EXPECT_EQ(p.action_dim(), 2);
  EXPECT_EQ(p.spec.sizes, (std::vector<int>{94, 512, 256, 2}));
  const fs::path dir = scratch("count");
  save_policy(p, (dir / "a.usvpol").string());
  EXPECT_EQ(load_policy((dir / "a.usvpol").string(), 94).parameter_count(), 180482);
  fs::remove_all(dir);
}

TEST(PolicyFile, BinaryRoundTripIsBitwise) {
  const ActorCritic model = trained_like_model(94, true, 3);
  const Policy p = policy_from_model(model, "phase1", "the layout");
  const fs::path dir = scratch("roundtrip");
  const std::string path = (dir / "policy.usvpol").string();
  save_policy(p, path);
  const Policy q = load_policy(path, 94);
  const Vector params = q.mlp_parameters();
  ASSERT_EQ(params.size(), model.actor.parameters().size());
  EXPECT_TRUE(bitwise_equal(params.data(), model.actor.parameters().data(), params.size()));
  EXPECT_EQ(q.spec.output, OutputActivation::kTanh);
  EXPECT_TRUE(q.normalizer.enabled);
  EXPECT_EQ(q.normalizer.clip, p.normalizer.clip);
  EXPECT_TRUE(bitwise_equal(q.normalizer.mean.data(), p.normalizer.mean.data(), 94));
  EXPECT_TRUE(bitwise_equal(q.normalizer.inv_std.data(), p.normalizer.inv_std.data(), 94));
  EXPECT_TRUE(bitwise_equal(q.log_std.data(), model.log_std.data(), 2));
  EXPECT_EQ(q.scenario, "phase1");
  EXPECT_EQ(q.observation_layout, "the layout");
  const std::vector<float> obs = random_observations(37, 94, 5);
  const std::vector<float> a = act(p, obs), b = act(q, obs);
  EXPECT_TRUE(bitwise_equal(a.data(), b.data(), a.size()));
  // saving the loaded policy reproduces the file byte for byte
  save_policy(q, (dir / "again.usvpol").string());
  EXPECT_EQ(read_bytes(dir / "again.usvpol"), read_bytes(path));
  fs::remove_all(dir);
}

TEST(PolicyFile, JsonRoundTripIsBitwise) {
  const ActorCritic model = trained_like_model(20, true, 4);
  const Policy p = policy_from_model(model, "phase2");
  const fs::path dir = scratch("json");
  const std::string path = (dir / "policy.json").string();
  save_policy(p, path);
  EXPECT_EQ(read_bytes(path).front(), '{');
  const Policy q = load_policy(path, 20);
  EXPECT_EQ(q.scenario, "phase2");
  EXPECT_TRUE(bitwise_equal(q.mlp_parameters().data(), model.actor.parameters().data(),
                            model.actor.parameters().size()));
  const std::vector<float> obs = random_observations(19, 20, 6);
  const std::vector<float> a = act(p, obs), b = act(q, obs);
  EXPECT_TRUE(bitwise_equal(a.data(), b.data(), a.size()));
  fs::remove_all(dir);
}

// Version 2: the observation contract survives both forms exactly, and is validated.
TEST(PolicyFile, ObservationContractRoundTripsAndIsValidated) {
  ScenarioSpec scenario = load_scenario_file(resolve_scenario_path("phase2"));
  const EnvSpec env = describe(scenario);
  Policy p = policy_from_model(trained_like_model(env.obs_dim, true, 5), "phase2");
  p.contract = observation_contract(scenario);
  EXPECT_EQ(p.contract.beams, 180);
  EXPECT_EQ(p.contract.ring_reach, env.ring_reach);
  EXPECT_EQ(p.contract.scale.range, env.scale.range);
  const fs::path dir = scratch("contract");
  for (const std::string name : {"p.usvpol", "p.json"}) {
    const std::string path = (dir / name).string();
    save_policy(p, path);
    const ObservationContract c = load_policy(path).contract;
    ASSERT_TRUE(c.present) << name;
    EXPECT_EQ(c.ring_elevations, p.contract.ring_elevations) << name;
    EXPECT_EQ(c.sectors, 30);
    EXPECT_EQ(c.beams, 180);
    EXPECT_EQ(c.fan, scenario.lidar.fan);
    EXPECT_EQ(c.beam_spacing, scenario.lidar.beam_spacing);
    EXPECT_EQ(c.max_range, scenario.lidar.max_range);
    EXPECT_EQ(c.mount_height, scenario.lidar.mount_height);
    EXPECT_EQ(c.action_period, env.action_period);
    EXPECT_EQ(c.ring_reach, env.ring_reach) << name;
    EXPECT_EQ(std::memcmp(&c.scale, &env.scale, sizeof c.scale), 0) << name;
  }
  Policy bad = p;
  bad.contract.sectors = 29;  // 3 x 29 lidar features do not make obs_dim 94
  EXPECT_THROW(save_policy(bad, (dir / "bad.usvpol").string()), InputError);
  bad = p;
  bad.contract.mount_height = -1;
  EXPECT_THROW(save_policy(bad, (dir / "bad.usvpol").string()), InputError);
  EXPECT_FALSE(fs::exists(dir / "bad.usvpol"));
  fs::remove_all(dir);
}

// A contract's lidar must be one a scenario can have: a fan of 6 to 360 degrees split into
// `beams` of beam_spacing. Otherwise a point's beam index overflowed an int in
// usv_policy_observe (undefined behaviour; the deploy fuzz harness found it with a fan of
// 1e10 rad): refused when written, and when read under a valid checksum.
TEST(PolicyFile, AContractLidarNoScenarioCanHaveIsRefused) {
  const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path("phase2"));
  Policy p = policy_from_model(trained_like_model(describe(scenario).obs_dim, true, 5), "phase2");
  p.contract = observation_contract(scenario);
  const fs::path dir = scratch("lidar");
  const fs::path good = dir / "good.usvpol", bad = dir / "bad.usvpol";
  save_policy(p, good.string());
  const std::string bytes = read_bytes(good);
  // fan and beam_spacing are the contract's first two f64, after sectors and beams
  double fan = 0;
  const std::size_t at = bytes.rfind(
      std::string(reinterpret_cast<const char*>(&p.contract.fan), sizeof p.contract.fan));
  ASSERT_NE(at, std::string::npos);
  std::memcpy(&fan, &bytes[at], sizeof fan);
  double spacing = 0;
  std::memcpy(&spacing, &bytes[at + 8], sizeof spacing);
  ASSERT_EQ(fan, p.contract.fan);
  ASSERT_EQ(spacing, p.contract.beam_spacing);  // 180 beams over pi
  const auto with = [&](double new_fan, double spacing) {
    std::string b = bytes.substr(0, bytes.size() - 8);
    std::memcpy(&b[at], &new_fan, 8);
    std::memcpy(&b[at + 8], &spacing, 8);
    const std::uint64_t sum = fnv1a(b, b.size());
    return b.append(reinterpret_cast<const char*>(&sum), 8);
  };
  expect_refused(bad, with(1e10, spacing), "contract.fan: must be within [6, 360] degrees");
  expect_refused(bad, with(0.1, 0.1 / 180), "contract.fan");
  expect_refused(bad, with(fan, spacing / 2), "contract.beam_spacing: round(fan / beam_spacing)");
  write_bytes(bad, with(fan, spacing * 1.001));  // 179.8 beams: still round(fan / spacing)
  EXPECT_EQ(load_policy(bad.string()).contract.beam_spacing, spacing * 1.001);
  for (const auto& [new_fan, new_spacing] :
       {std::pair{7.0, 7.0 / 180}, std::pair{fan, spacing / 2}}) {
    Policy q = p;
    q.contract.fan = new_fan;
    q.contract.beam_spacing = new_spacing;
    EXPECT_THROW(save_policy(q, (dir / "q.usvpol").string()), InputError);
  }
  EXPECT_FALSE(fs::exists(dir / "q.usvpol"));
  fs::remove_all(dir);
}

// The action mapping must take [-1, 1] onto the env's range (push [0, 1], turn [-1, 1]): an
// action_scale of -3.4e38 under a valid checksum made the boat's action on a zero observation
// infinite (the deploy fuzz harness found it). Refused when read and when written.
TEST(PolicyFile, AnActionMappingBeyondTheEnvironmentsRangeIsRefused) {
  const Policy p = policy_from_model(trained_like_model(10, true, 7), "phase1");
  const fs::path dir = scratch("mapping");
  const fs::path good = dir / "good.usvpol", bad = dir / "bad.usvpol";
  save_policy(p, good.string());
  const std::string bytes = read_bytes(good);
  // action_scale and action_offset follow log_std: (0.5, 1) and (0.5, 0)
  const float mapping[4] = {0.5f, 1.0f, 0.5f, 0.0f};
  const std::size_t at = bytes.find(std::string(reinterpret_cast<const char*>(mapping), 16));
  ASSERT_NE(at, std::string::npos);
  const auto with = [&](int index, float value) {
    std::string b = bytes.substr(0, bytes.size() - 8);
    std::memcpy(&b[at + 4 * index], &value, 4);
    const std::uint64_t sum = fnv1a(b, b.size());
    return b.append(reinterpret_cast<const char*>(&sum), 8);
  };
  expect_refused(bad, with(1, -3.4e38f), "action_scale: action 1: scale and offset map [-1, 1]");
  expect_refused(bad, with(2, 0.75f), "action_scale: action 0");  // push up to 1.25
  write_bytes(bad, with(1, -1.0f));                               // turn = -a: still within [-1, 1]
  EXPECT_EQ(load_policy(bad.string()).action_scale[1], -1.0f);
  Policy q = p;
  q.action_offset[1] = 0.5f;  // turn up to 1.5
  EXPECT_THROW(save_policy(q, (dir / "q.json").string()), InputError);
  EXPECT_FALSE(fs::exists(dir / "q.json"));
  fs::remove_all(dir);
}

// Finite weights whose forward pass overflows (a hidden bias of 3e38 into weights 2 and -2:
// infinity minus infinity) gave a NaN action on a zero observation (the deploy fuzz harness
// found such a file): refused when read and when written.
TEST(PolicyFile, AForwardPassThatOverflowsIsRefused) {
  Policy p;
  p.spec = MlpSpec{{6, 3, 2}, OutputActivation::kTanh};
  for (int l = 0; l < 2; ++l) {
    PolicyLayer layer;
    layer.weight.setConstant(p.spec.sizes[l + 1], p.spec.sizes[l], 0.25f);
    layer.bias.setConstant(p.spec.sizes[l + 1], -0.125f);
    p.layers.push_back(layer);
  }
  p.normalizer.mean.setZero(6);
  p.normalizer.inv_std.setOnes(6);
  p.log_std.setConstant(2, -1.0f);
  // element by element: a Vector2f trips GCC 12's false -Warray-bounds (docs/reliability.md)
  p.action_scale = Eigen::VectorXf::Constant(2, 1.0f);
  p.action_scale[0] = 0.5f;
  p.action_offset = Eigen::VectorXf::Zero(2);
  p.action_offset[0] = 0.5f;
  const fs::path dir = scratch("overflow");
  const fs::path good = dir / "good.usvpol", bad = dir / "bad.usvpol";
  save_policy(p, good.string());
  Policy q = p;
  q.layers[0].bias.setConstant(3e38f);
  q.layers[1].weight(0, 0) = 2.0f;
  q.layers[1].weight(0, 1) = -2.0f;
  q.layers[1].weight(0, 2) = 0.0f;
  EXPECT_THROW(save_policy(q, (dir / "q.json").string()), InputError);
  EXPECT_FALSE(fs::exists(dir / "q.json"));
  // the same numbers in the binary file: the last layer's weights (6 floats) and bias (2) come
  // before contract.present and the checksum, the first layer's bias (3) before them
  std::string b = read_bytes(good);
  b.resize(b.size() - 8);
  const std::size_t last = b.size() - 4 - 4 * 8;
  for (int i = 0; i < 3; ++i) std::memcpy(&b[last - 4 * (3 - i)], &q.layers[0].bias[i], 4);
  for (int i = 0; i < 3; ++i) std::memcpy(&b[last + 4 * i], &q.layers[1].weight(0, i), 4);
  const std::uint64_t sum = fnv1a(b, b.size());
  expect_refused(bad, b.append(reinterpret_cast<const char*>(&sum), 8),
                 "layers: the action of a zero observation is not finite");
  fs::remove_all(dir);
}

// The loader of docs/policy-format.md, written as a C programmer would from the document alone:
// it must reproduce the actions bitwise.
std::vector<float> reference_c_act(const std::string& file, const float* obs) {
  const unsigned char* b = reinterpret_cast<const unsigned char*>(file.data());
  std::size_t at = 8;
  const auto u32 = [&] {
    std::uint32_t v;
    std::memcpy(&v, b + at, 4);
    at += 4;
    return v;
  };
  const auto f32s = [&](std::size_t n) {
    std::vector<float> v(n);
    std::memcpy(v.data(), b + at, 4 * n);
    at += 4 * n;
    return v;
  };
  u32();  // version
  const std::uint32_t obs_dim = u32(), action_dim = u32(), layers = u32();
  std::vector<std::uint32_t> sizes(layers + 1), activation(layers);
  for (auto& s : sizes) s = u32();
  for (auto& a : activation) a = u32();
  const std::uint32_t enabled = u32();
  const float clip = f32s(1)[0];
  const std::vector<float> mean = f32s(obs_dim), inv_std = f32s(obs_dim);
  f32s(action_dim);  // log_std
  const std::vector<float> scale = f32s(action_dim), offset = f32s(action_dim);
  for (int text = 0; text < 2; ++text) at += (u32() + 3) / 4 * 4;
  std::vector<float> x(obs, obs + obs_dim);
  for (std::uint32_t i = 0; enabled && i < obs_dim; ++i) {
    x[i] = (x[i] - mean[i]) * inv_std[i];
    if (x[i] < -clip) x[i] = -clip;
    if (x[i] > clip) x[i] = clip;
  }
  for (std::uint32_t l = 0; l < layers; ++l) {
    const std::uint32_t in = sizes[l], out = sizes[l + 1];
    const std::vector<float> w = f32s(static_cast<std::size_t>(out) * in), bias = f32s(out);
    std::vector<float> y(out);
    for (std::uint32_t o = 0; o < out; ++o) {
      float s = bias[o];
      for (std::uint32_t i = 0; i < in; ++i) s += w[o * in + i] * x[i];
      y[o] = activation[l] == 1 ? (s > 0 ? s : 0) : activation[l] == 2 ? std::tanh(s) : s;
    }
    x = y;
  }
  for (std::uint32_t k = 0; k < action_dim; ++k) x[k] = scale[k] * x[k] + offset[k];
  return x;
}

TEST(PolicyFile, DocumentedLayoutReproducesActionsBitwise) {
  const ActorCritic model = trained_like_model(94, true, 12);
  const fs::path dir = scratch("layout");
  const std::string path = (dir / "p.usvpol").string();
  save_policy(policy_from_model(model, "phase1", "odd-length layout"), path);
  const std::string bytes = read_bytes(path);
  const Policy p = load_policy(path);
  const std::vector<float> obs = random_observations(9, 94, 13);
  const std::vector<float> actions = act(p, obs);
  for (int w = 0; w < 9; ++w) {
    const std::vector<float> c = reference_c_act(bytes, &obs[w * 94]);
    EXPECT_TRUE(bitwise_equal(c.data(), &actions[2 * w], 2)) << "world " << w;
  }
  // the sizes the document gives: header, normaliser, texts, weights, checksum
  const std::size_t expected =
      8 + 4 * 4 + 4 * 4 + 4 * 3 + 4 + 4 + 94 * 8 + 2 * 12 + (4 + 8) + (4 + 20) + 180482 * 4 + 4 + 8;
  EXPECT_EQ(bytes.size(), expected);
  fs::remove_all(dir);
}

TEST(PolicyFile, CorruptionsAreRefusedNamingTheFileAndField) {
  const ActorCritic model = trained_like_model(94, true, 14);
  const fs::path dir = scratch("corrupt");
  const fs::path good = dir / "good.usvpol", bad = dir / "bad.usvpol";
  save_policy(policy_from_model(model, "phase1"), good.string());
  const std::string bytes = read_bytes(good);

  expect_refused(bad, bytes.substr(0, bytes.size() - 1), "truncated");
  expect_refused(bad, bytes.substr(0, bytes.size() / 2), "truncated");
  expect_refused(bad, bytes.substr(0, 5), "magic");
  expect_refused(bad, "", "magic");
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;  // inside the first layer's weights
  expect_refused(bad, flipped, "checksum");
  std::string magic = bytes;
  magic[3] = 'X';
  expect_refused(bad, magic, "magic");
  std::string version = bytes;
  version[8] = 4;
  expect_refused(bad, version, "version");
  expect_refused(bad, bytes + '\0', "trailing");
  expect_refused(bad, bytes, "obs_dim", 90);

  // a NaN weight under a valid checksum: the checksum cannot vouch for finiteness
  std::string nan = bytes.substr(0, bytes.size() - 8);
  const float quiet_nan = std::nanf("");
  std::memcpy(&nan[bytes.size() - 8 - 4 * 5], &quiet_nan, 4);  // a weight of the last layer
  const std::uint64_t sum = fnv1a(nan, nan.size());
  nan.append(reinterpret_cast<const char*>(&sum), 8);
  expect_refused(bad, nan, "layers[2].weight: non-finite");

  EXPECT_THROW(load_policy((dir / "missing.usvpol").string()), InputError);
  fs::remove_all(dir);
}

TEST(PolicyFile, EverySingleByteFlipIsRefused) {
  PpoSpec spec = modern_profile();
  spec.normalize_observations = true;
  ActorCritic model(6, 2, spec, 0.5, 15);
  model.actor = Mlp<float>(MlpSpec{{6, 5, 2}, OutputActivation::kTanh});
  model.actor.parameters().setConstant(0.25f);
  const fs::path dir = scratch("flips");
  const fs::path good = dir / "good.usvpol", bad = dir / "bad.usvpol";
  save_policy(policy_from_model(model, "tiny"), good.string());
  const std::string bytes = read_bytes(good);
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    std::string b = bytes;
    b[i] ^= 0x01;
    write_bytes(bad, b);
    EXPECT_THROW(load_policy(bad.string()), InputError) << "byte " << i;
  }
  fs::remove_all(dir);
}

TEST(PolicyFile, InvalidPoliciesAreNotWritten) {
  ActorCritic model = trained_like_model(10, false, 16);
  model.actor.parameters()[3] = std::numeric_limits<float>::infinity();
  const fs::path dir = scratch("invalid");
  const std::string path = (dir / "p.usvpol").string();
  try {
    save_policy(policy_from_model(model, "phase1"), path);
    ADD_FAILURE() << "saved a non-finite weight";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("layers[0].weight: non-finite"), std::string::npos)
        << error.what();
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_THROW(save_policy(policy_from_model(trained_like_model(10, false, 17), "x"),
                           (dir / "no" / "such" / "folder.usvpol").string()),
               InputError);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace usv::rl

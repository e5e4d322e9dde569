// Tests rl/src/ppo/checkpoint.cpp and the trainer's phases: a checkpoint holds the whole learner
// state bitwise, a resumed run is reproducible from it, bad checkpoints change nothing, and the
// curriculum carries the networks from phase to phase.
#include "support/scratch_dir.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/error.hpp"
#include "usv/fnv.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace usv::rl {
namespace {

namespace fs = std::filesystem;

ScenarioSpec scenario(const char* name) { return load_scenario_file(resolve_scenario_path(name)); }

TrainSpec small_spec(long long steps) {
  TrainSpec spec;
  spec.ppo = modern_profile();
  spec.worlds = 8;
  spec.rollout_steps = 32;
  spec.total_steps = steps;
  spec.seed = 5;
  return spec;
}

bool same(const Vector& a, const Vector& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(float) * a.size()) == 0;
}

class Checkpoint : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
  test::ScratchDir scratch_;  // one folder per test and process
  const fs::path& dir_ = scratch_.path();
};

TEST_F(Checkpoint, HoldsTheLearnerStateBitwise) {
  const ScenarioSpec s = scenario("phase1");
  Trainer a(s, small_spec(3 * 8 * 32));
  a.run([](const UpdateMetrics&) {});
  a.save_checkpoint(path("run.usvckpt"), "cfg");
  Trainer b(s, small_spec(3 * 8 * 32));
  b.load_checkpoint(path("run.usvckpt"), "cfg");
  EXPECT_TRUE(same(a.model().actor.parameters(), b.model().actor.parameters()));
  EXPECT_TRUE(same(a.model().critic.parameters(), b.model().critic.parameters()));
  EXPECT_TRUE(same(a.model().log_std, b.model().log_std));
  EXPECT_TRUE(
      same(a.model().actor_optimiser.second_moment(), b.model().actor_optimiser.second_moment()));
  EXPECT_EQ(a.model().critic_optimiser.steps(), b.model().critic_optimiser.steps());
  EXPECT_EQ(a.model().obs_norm.mean, b.model().obs_norm.mean);
  EXPECT_EQ(a.model().obs_norm.count, b.model().obs_norm.count);
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_EQ(a.updates(), 3);
  EXPECT_EQ(b.updates(), 3);
}

// A run killed after its checkpoint and resumed twice ends in the same parameters both times,
// and it did learn on after the resume.
TEST_F(Checkpoint, ResumedRunsAreReproducibleFromTheCheckpoint) {
  const ScenarioSpec s = scenario("phase1");
  {
    Trainer first(s, small_spec(2 * 8 * 32));
    first.run([](const UpdateMetrics&) {});
    first.save_checkpoint(path("run.usvckpt"), "cfg");
  }
  const auto resume = [&] {
    Trainer t(s, small_spec(2 * 8 * 32));
    t.load_checkpoint(path("run.usvckpt"), "cfg");
    const Vector at_checkpoint = t.model().actor.parameters();
    t.begin_phase(0, s, nullptr, 4 * 8 * 32);
    int updates = 0;
    t.run([&](const UpdateMetrics& m) {
      ++updates;
      EXPECT_GT(m.env_steps, 2 * 8 * 32);
    });
    EXPECT_EQ(updates, 2);
    EXPECT_FALSE(same(at_checkpoint, t.model().actor.parameters()));
    return t.model().actor.parameters();
  };
  EXPECT_TRUE(same(resume(), resume()));
}

TEST_F(Checkpoint, RefusesCorruptTruncatedAndForeignFilesAndChangesNothing) {
  const ScenarioSpec s = scenario("phase1");
  Trainer a(s, small_spec(8 * 32));
  a.run([](const UpdateMetrics&) {});
  a.save_checkpoint(path("run.usvckpt"), "cfg");
  std::ifstream in(path("run.usvckpt"), std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto write = [&](const std::string& name, const std::string& content) {
    std::ofstream(path(name), std::ios::binary) << content;
    return path(name);
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x10;
  Trainer b(s, small_spec(8 * 32));
  const Vector fresh = b.model().actor.parameters();
  const auto refused = [&](const std::string& file, const std::string& config,
                           const std::string& message, Trainer* t = nullptr) {
    try {
      (t ? *t : b).load_checkpoint(file, config);
      ADD_FAILURE() << file << " was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    }
  };
  refused(write("truncated.usvckpt", bytes.substr(0, bytes.size() - 1)), "cfg", "checksum");
  refused(write("flipped.usvckpt", flipped), "cfg", "checksum");
  refused(path("run.usvckpt"), "other", "config");
  refused(path("missing.usvckpt"), "cfg", "cannot open");
  EXPECT_TRUE(same(fresh, b.model().actor.parameters()));
  EXPECT_EQ(b.steps(), 0);
  // a checkpoint of another observation size
  ScenarioSpec single = s;
  single.lidar.ring_elevations = {kPi / 180};
  Trainer c(single, small_spec(8 * 32));
  refused(path("run.usvckpt"), "cfg", "actor", &c);
}

// The expert's labels (docs/learner.md#expert-labels) are learner state: a checkpoint holds the
// ring, wrapped here (3 updates x 32 steps x 4 labelled worlds = 384 labels into 300 columns),
// a checkpoint of the loaded trainer is the same bytes, the loaded labels reach the resumed run's
// bc term (the next update overwrites 128 of the 300), and a run keeping another count is refused.
TEST_F(Checkpoint, KeepsTheExpertsLabels) {
  const ScenarioSpec s = scenario("phase1");
  const auto labelled = [](int capacity) {
    TrainSpec spec = small_spec(3 * 8 * 32);
    spec.demo_mode = DemoMode::kBc;
    spec.demo_fraction = 0.25;
    spec.label_worlds = 4;
    spec.label_capacity = capacity;
    return spec;
  };
  const auto bytes = [&](const std::string& name) {
    std::ifstream in(path(name), std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  Trainer a(s, labelled(300));
  a.run([](const UpdateMetrics&) {});
  a.save_checkpoint(path("a.usvckpt"), "cfg");
  Trainer b(s, labelled(300));
  b.load_checkpoint(path("a.usvckpt"), "cfg");
  b.save_checkpoint(path("b.usvckpt"), "cfg");
  EXPECT_EQ(bytes("a.usvckpt"), bytes("b.usvckpt"));
  Trainer unlabelled(s, small_spec(3 * 8 * 32));
  unlabelled.save_checkpoint(path("c.usvckpt"), "cfg");
  EXPECT_GT(bytes("a.usvckpt").size(), bytes("c.usvckpt").size() + 300 * 94 * 4);

  // the same checkpoint with every label's action negated (the ring's last field, before the
  // FNV-1a checksum), resealed
  std::string flipped = bytes("a.usvckpt");
  const std::size_t actions = 300 * 2 * sizeof(float), end = flipped.size() - 8;
  for (std::size_t at = end - actions; at < end; at += sizeof(float)) {
    float v;
    std::memcpy(&v, flipped.data() + at, sizeof v);
    v = -v;
    std::memcpy(flipped.data() + at, &v, sizeof v);
  }
  const std::uint64_t h = fnv1a(flipped.data(), end);
  std::memcpy(flipped.data() + end, &h, sizeof h);
  std::ofstream(path("flipped.usvckpt"), std::ios::binary) << flipped;
  const auto resumed = [&](const std::string& name) {
    Trainer t(s, labelled(300));
    t.load_checkpoint(path(name), "cfg");
    t.begin_phase(0, s, nullptr, 4 * 8 * 32);
    t.run([](const UpdateMetrics& m) { EXPECT_GT(m.demo_weight, 0.0); });
    return t.model().actor.parameters();
  };
  const Vector kept = resumed("a.usvckpt");
  EXPECT_TRUE(same(kept, resumed("a.usvckpt")));
  EXPECT_FALSE(same(kept, resumed("flipped.usvckpt")));

  Trainer other(s, labelled(50));
  try {
    other.load_checkpoint(path("a.usvckpt"), "cfg");
    ADD_FAILURE() << "a checkpoint of 300 label columns loaded into a run of 50";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("labels"), std::string::npos) << e.what();
  }
}

TEST(Curriculum, NextPhaseKeepsTheNetworksAndCountsOn) {
  Trainer t(scenario("phase1"), small_spec(8 * 32));
  t.run([](const UpdateMetrics& m) { EXPECT_EQ(m.phase, 0); });
  const Vector after_phase1 = t.model().actor.parameters();
  t.begin_phase(1, scenario("phase2"), nullptr, 2 * 8 * 32);
  EXPECT_TRUE(same(after_phase1, t.model().actor.parameters()));
  int rows = 0;
  t.run([&](const UpdateMetrics& m) {
    ++rows;
    EXPECT_EQ(m.phase, 1);
    EXPECT_EQ(m.env_steps, 2 * 8 * 32);
  });
  EXPECT_EQ(rows, 1);
  EXPECT_EQ(t.updates(), 2);
  ScenarioSpec single = scenario("phase2");
  single.lidar.ring_elevations = {kPi / 180};
  EXPECT_THROW(t.begin_phase(2, single, nullptr, 3 * 8 * 32), InputError);
}

}  // namespace
}  // namespace usv::rl

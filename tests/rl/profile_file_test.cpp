// Tests rl/src/ppo/profile_file.cpp: the shipped profile files are exactly the profiles in code,
// and a bad file is refused with its line and key.
#include "usvrl/ppo/profile_file.hpp"

#include "support/scratch_dir.hpp"

#include "usv/error.hpp"
#include "usv/toml_fields.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace usv::rl {
namespace {

void expect_same(const PpoSpec& a, const PpoSpec& b) {
  EXPECT_EQ(a.profile, b.profile);
  EXPECT_EQ(a.epochs, b.epochs);
  EXPECT_EQ(a.minibatches, b.minibatches);
  EXPECT_EQ(a.gamma, b.gamma);
  EXPECT_EQ(a.gae_lambda, b.gae_lambda);
  EXPECT_EQ(a.clip, b.clip);
  EXPECT_EQ(a.actor_learning_rate, b.actor_learning_rate);
  EXPECT_EQ(a.critic_learning_rate, b.critic_learning_rate);
  EXPECT_EQ(a.value_coefficient, b.value_coefficient);
  EXPECT_EQ(a.entropy_coefficient, b.entropy_coefficient);
  EXPECT_EQ(a.normalize_returns, b.normalize_returns);
  EXPECT_EQ(a.normalize_advantages, b.normalize_advantages);
  EXPECT_EQ(a.normalize_observations, b.normalize_observations);
  EXPECT_EQ(a.anneal_learning_rate, b.anneal_learning_rate);
  EXPECT_EQ(a.max_grad_norm, b.max_grad_norm);
  EXPECT_EQ(a.target_kl, b.target_kl);
  EXPECT_EQ(a.bootstrap_truncation, b.bootstrap_truncation);
  EXPECT_EQ(a.bootstrap_cut, b.bootstrap_cut);
}

TEST(ProfileFile, ShippedFilesAreTheProfilesInCode) {
  const LearnerProfile paper = load_profile_file(resolve_profile_path("paper"));
  expect_same(paper.ppo, paper_profile());
  EXPECT_FALSE(paper.learn_std);
  EXPECT_DOUBLE_EQ(paper.initial_std * paper.initial_std, 0.1);  // expl_noise as the variance
  const LearnerProfile modern = load_profile_file(resolve_profile_path("modern"));
  expect_same(modern.ppo, modern_profile());
  EXPECT_TRUE(modern.learn_std);
}

TEST(ProfileFile, PaperKlIsThePaperProfileWithAnEarlyStop) {
  const LearnerProfile guarded = load_profile_file(resolve_profile_path("paper-kl"));
  EXPECT_DOUBLE_EQ(guarded.ppo.target_kl, 0.05);
  PpoSpec expected = paper_profile();
  expected.profile = guarded.ppo.profile;
  expected.target_kl = 0.05;
  expect_same(guarded.ppo, expected);
  EXPECT_FALSE(guarded.learn_std);
}

TEST(ProfileFile, RefusesUnknownMissingAndOutOfRangeKeys) {
  const usv::test::ScratchDir scratch;
  const std::string path = scratch.file("bad.toml");
  const std::string good = read_text_file(resolve_profile_path("modern"));
  const auto refused = [&](const std::string& text, const std::string& message) {
    std::ofstream(path) << text;
    try {
      load_profile_file(path);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  refused(good + "\n[extra]\nx = 1\n", "extra");
  std::string typo = good;
  typo.replace(typo.find("epochs = 10"), 11, "epoch = 10");
  refused(typo, "epoch");
  std::string negative = good;
  negative.replace(negative.find("clip = 0.2"), 10, "clip = -1");
  refused(negative, ":8: ppo.clip");
  std::string both = good;
  both.replace(both.find("minibatches = 32"), 16, "minibatches = 32\nminibatch_size = 64");
  refused(both, "exactly one of minibatches and minibatch_size");
  std::string no_rollout = good;
  no_rollout.erase(no_rollout.find("[rollout]"),
                   no_rollout.find("[policy]") - no_rollout.find("[rollout]"));
  refused(no_rollout, "rollout");
  refused(good + "\n[demos]\nmode = \"dagger\"\nfraction = 0.2\nbc_weight = 1\nbc_decay = 0.9\n",
          "demos.mode");
  const std::string bc =
      "\n[demos]\nmode = \"bc\"\nfraction = 0.2\nbc_weight = 1\nbc_decay = 0.9\n";
  refused(good + bc + "label_worlds = -1\n", "demos.label_worlds");
  refused(good + bc + "label_worlds = 8\nlabel_capacity = 0\n", "demos.label_capacity");
  std::string paper_labels = good + bc + "label_worlds = 8\n";
  paper_labels.replace(paper_labels.find("mode = \"bc\""), 11, "mode = \"paper\"");
  refused(paper_labels, "expert labels need mode = \"bc\"");
  std::string widths = good;
  widths.replace(widths.find("[rollout]"), 9, "critic_hidden = [64.5]\n[rollout]");
  refused(widths, "ppo.critic_hidden");
  std::filesystem::remove(path);
}

TEST(ProfileFile, OpenSeaTrainsAtScaleWithItsOwnCriticAndDemoSchedule) {
  const LearnerProfile open_sea = load_profile_file(resolve_profile_path("open-sea"));
  EXPECT_GE(open_sea.worlds, 4096);
  EXPECT_GT(open_sea.ppo.minibatch_size, 0);
  EXPECT_EQ(open_sea.ppo.critic_hidden, (std::vector<int>{256, 256}));
  ASSERT_TRUE(open_sea.demos.has_value());
  EXPECT_EQ(open_sea.demos->mode, DemoMode::kBc);
  EXPECT_EQ(open_sea.demos->label_worlds, 512);  // docs/learner.md#expert-labels
  EXPECT_EQ(open_sea.demos->bc_decay, 1.0);
  // the shipped small-scale profiles keep the 3,000 samples of Table 3's update_timestep
  for (const char* name : {"paper", "modern", "paper-kl"}) {
    const LearnerProfile p = load_profile_file(resolve_profile_path(name));
    EXPECT_EQ(p.worlds * p.rollout_steps, 3000) << name;
    EXPECT_EQ(p.ppo.critic_hidden, (std::vector<int>{512, 256})) << name;
    EXPECT_FALSE(p.demos.has_value()) << name;
  }
}

TEST(ProfileFile, ExpertLabelsAreOptionalDemoKeys) {
  const usv::test::ScratchDir scratch;
  const std::string path = scratch.file("labels.toml");
  const std::string demos =
      read_text_file(resolve_profile_path("modern")) +
      "\n[demos]\nmode = \"bc\"\nfraction = 0.2\nbc_weight = 1\nbc_decay = 0.9\n";
  std::ofstream(path) << demos;
  const LearnerProfile plain = load_profile_file(path);
  EXPECT_EQ(plain.demos->label_worlds, 0);  // none unless asked for
  EXPECT_EQ(train_spec_of(plain).label_worlds, 0);
  std::ofstream(path) << demos << "label_worlds = 64\nlabel_capacity = 5000\n";
  const TrainSpec labelled = train_spec_of(load_profile_file(path));
  EXPECT_EQ(labelled.label_worlds, 64);
  EXPECT_EQ(labelled.label_capacity, 5000);
  std::ofstream(path) << demos << "label_worlds = 64\n";
  EXPECT_EQ(load_profile_file(path).demos->label_capacity, 131072);  // the default ring
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace usv::rl

// Tests rl/src/ppo/profile_file.cpp: the shipped profile files are exactly the profiles in code,
// and a bad file is refused with its line and key.
#include "usvrl/ppo/profile_file.hpp"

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
  const std::string path =
      (std::filesystem::temp_directory_path() / "usv_profile_test_bad.toml").string();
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
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace usv::rl

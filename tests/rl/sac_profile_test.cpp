// Tests rl/src/sac/sac_profile.cpp: scenarios/sac/default.toml is exactly the defaults in code, and
// a bad file is refused with its line and key.
#include "support/scratch_dir.hpp"
#include "usvrl/sac/sac.hpp"

#include "usv/error.hpp"
#include "usv/toml_fields.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace usv::rl {
namespace {

TEST(SacProfile, ShippedFileIsTheDefaultsInCode) {
  const SacSpec a = load_sac_profile_file(resolve_sac_profile_path("default"));
  const SacSpec b = sac_default_profile();
  EXPECT_EQ(a.profile, b.profile);
  EXPECT_EQ(a.hidden, b.hidden);
  EXPECT_EQ(a.gamma, b.gamma);
  EXPECT_EQ(a.tau, b.tau);
  EXPECT_EQ(a.batch_size, b.batch_size);
  EXPECT_EQ(a.buffer_size, b.buffer_size);
  EXPECT_EQ(a.learning_starts, b.learning_starts);
  EXPECT_EQ(a.updates_per_step, b.updates_per_step);
  EXPECT_EQ(a.actor_learning_rate, b.actor_learning_rate);
  EXPECT_EQ(a.critic_learning_rate, b.critic_learning_rate);
  EXPECT_EQ(a.alpha_learning_rate, b.alpha_learning_rate);
  EXPECT_EQ(a.initial_alpha, b.initial_alpha);
  EXPECT_EQ(a.autotune, b.autotune);
  EXPECT_EQ(a.target_entropy, b.target_entropy);
  EXPECT_EQ(a.log_std_min, b.log_std_min);
  EXPECT_EQ(a.log_std_max, b.log_std_max);
  EXPECT_EQ(a.target_entropy, -2.0);  // -|A|
}

TEST(SacProfile, RefusesUnknownMissingAndOutOfRangeKeys) {
  const test::ScratchDir dir;
  const std::string path = dir.file("bad.toml");
  const std::string good = read_text_file(resolve_sac_profile_path("default"));
  const auto refused = [&](const std::string& text, const std::string& message) {
    std::ofstream(path) << text;
    try {
      load_sac_profile_file(path);
      ADD_FAILURE() << "accepted: " << message;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  refused(good + "\n[extra]\nx = 1\n", "extra");
  std::string typo = good;
  typo.replace(typo.find("tau = "), 6, "tao = ");
  refused(typo, "sac.tau: missing");
  std::string negative = good;
  negative.replace(negative.find("batch_size = 256"), 16, "batch_size = 0");
  refused(negative, ":7: sac.batch_size");
  std::string fraction = good;
  fraction.replace(fraction.find("hidden = [128, 128]"), 19, "hidden = [128.5]");
  refused(fraction, "network.hidden");
}

}  // namespace
}  // namespace usv::rl

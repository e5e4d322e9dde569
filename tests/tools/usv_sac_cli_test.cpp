// Tests `usv train --algo sac`: a short run writes PPO's outputs, its policy evaluates and
// reports its sizes, and the flags SAC does not support are refused, not ignored.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using usv::test::CommandResult;
using usv::test::usv;

// The shipped profile with a short warm-up and small networks, so a few thousand steps update.
std::string small_profile(const usv::test::ScratchDir& dir) {
  std::ifstream in(std::string(USV_SCENARIO_DIR) + "/sac/default.toml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("learning_starts = 5000"), 22, "learning_starts = 1000");
  text.replace(text.find("hidden = [128, 128]"), 19, "hidden = [64, 64]");
  const std::string path = dir.file("small.toml");
  std::ofstream(path) << text;
  return path;
}

TEST(UsvSacCli, TrainsAndTheSquashedMeanPolicyEvaluates) {
  const usv::test::ScratchDir dir;
  const std::string out = dir.file("run");
  CommandResult r =
      usv("train --algo sac --scenario phase1 --steps 3000 --worlds 10 --seed 3 "
          "--threads 2 --quiet --profile " +
          small_profile(dir) + " --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("gradient steps"), std::string::npos) << r.output;
  for (const char* name : {"metrics.csv", "policy.usvpol", "reward_curve.svg"}) {
    EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(out) / name)) << name;
  }
  std::ifstream csv(out + "/metrics.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("env_steps,wall_s,episodes,mean_return,success_rate", 0), 0u);
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_EQ(rows, 1);  // one row per 3,000 env steps
  r = usv("eval --scenario phase1 --episodes 10 --json --policy " + out + "/policy.usvpol", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["success"].get<int>() + json["collision"].get<int>() + json["lost"].get<int>(),
            10);
  EXPECT_EQ(json["policy_parameters"].get<int>(), 94 * 64 + 64 + 64 * 64 + 64 + 64 * 2 + 2);
  r = usv("policy info --json --policy " + out + "/policy.usvpol", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
}

TEST(UsvSacCli, RefusesTheFlagsSacDoesNotSupport) {
  const usv::test::ScratchDir dir;
  const std::string base = "train --algo sac --steps 3000 --quiet --out " + dir.file("run");
  for (const char* flag : {" --resume", " --checkpoint-every 2", " --demos a.usvdemo",
                           " --demo-fraction 0.3", " --demo-mode paper"}) {
    const CommandResult r = usv(base + flag);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.output;
    EXPECT_NE(r.output.find("not supported with --algo sac"), std::string::npos) << r.output;
  }
  const CommandResult r = usv(base + " --profile /nonexistent/sac.toml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("/nonexistent/sac.toml"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("run/metrics.csv")));
}

}  // namespace

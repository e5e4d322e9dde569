// Tests `usv eval` (a policy or --algo dwa) and `usv policy info`: JSON that parses and adds up,
// and bad files or option combinations refused with a non-zero exit naming the problem.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/ppo/ppo.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

using usv::test::CommandResult;
using usv::test::usv;

fs::path write_policy(const fs::path& dir, int obs_dim) {
  usv::rl::ActorCritic model(obs_dim, 2, usv::rl::modern_profile(), 0.3, 4);
  const fs::path path = dir / "policy.usvpol";
  usv::rl::save_policy(usv::rl::policy_from_model(model, "phase1"), path.string());
  return path;
}

// A fresh folder of its own (support/scratch_dir.hpp).
fs::path scratch(const std::string& name) { return usv::test::scratch_folder("eval_cli_" + name); }

TEST(UsvEvalCli, JsonParsesAndCountsSumToEpisodes) {
  const fs::path dir = scratch("json");
  const fs::path policy = write_policy(dir, 94);
  const CommandResult r = usv("eval --scenario phase1 --policy " + policy.string() +
                                  " --episodes 24 --seed 3 --threads 2 --json",
                              false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["episodes"].get<int>(), 24);
  EXPECT_EQ(json["success"].get<int>() + json["collision"].get<int>() + json["lost"].get<int>() +
                json["diverged"].get<int>(),
            24);
  EXPECT_EQ(json["diverged"].get<int>(), 0);  // an ordinary scenario never diverges
  EXPECT_TRUE(json["success"].is_number_integer());
  EXPECT_EQ(json["policy_parameters"].get<int>(), 180482);
  EXPECT_EQ(json["scenario"].get<std::string>(), "phase1");
  EXPECT_GT(json["mean_steps"].get<double>(), 0.0);
  EXPECT_TRUE(json["mean_return"].is_number());
  EXPECT_EQ(json["method"].get<std::string>(), "policy");
  EXPECT_EQ(json.size(), 19u);
  const auto& kinds = json["collision_by_kind"];
  EXPECT_EQ(kinds["buoy"].get<int>() + kinds["drum"].get<int>() + kinds["reef"].get<int>(),
            json["collision"].get<int>());
  for (const char* key : {"success_ci", "collision_ci", "lost_ci", "diverged_ci", "mean_time_s_ci",
                          "mean_path_m_ci"}) {
    EXPECT_EQ(json[key].size(), 2u) << key;
  }
  // the table names the outcomes
  const CommandResult table = usv("eval --policy " + policy.string() + " --episodes 8 --threads 1");
  ASSERT_EQ(table.exit_code, 0) << table.output;
  for (const char* word : {"success", "collision", "lost", "diverged", "180482"}) {
    EXPECT_NE(table.output.find(word), std::string::npos) << table.output;
  }
  fs::remove_all(dir);
}

TEST(UsvEvalCli, DwaPlannerEvaluatesWithTheSameOutput) {
  const fs::path dir = scratch("dwa");
  const fs::path picture = dir / "dwa.svg";
  const CommandResult r =
      usv("eval --scenario phase1 --algo dwa --episodes 4 --seed 3 --threads 2 "
          "--json --picture " +
              picture.string() + " --picture-episodes 2",
          false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["method"].get<std::string>(), "dwa");
  EXPECT_EQ(json.size(), 19u);
  EXPECT_EQ(json["episodes"].get<int>(), 4);
  EXPECT_EQ(json["success"].get<int>() + json["collision"].get<int>() + json["lost"].get<int>(), 4);
  EXPECT_EQ(json["policy_parameters"].get<int>(), 0);
  EXPECT_TRUE(fs::exists(picture));
  // the table, with the settings file named
  const CommandResult table = usv("eval --algo dwa --dwa-config default --episodes 2 --threads 1");
  ASSERT_EQ(table.exit_code, 0) << table.output;
  for (const char* word : {"dwa", "default.toml", "success", "collision", "lost"}) {
    EXPECT_NE(table.output.find(word), std::string::npos) << table.output;
  }
  fs::remove_all(dir);
}

// On a chart what a boat hits is named by the chart (a coastline or a pier has no ObstacleKind):
// every collision is counted under one chart kind.
TEST(UsvEvalCli, ChartCollisionsAreCountedByChartKind) {
  const fs::path dir = scratch("chart_kinds");
  const fs::path policy = write_policy(dir, 94);  // untrained: it hits things
  const CommandResult r = usv("eval --scenario harbour --policy " + policy.string() +
                              " --episodes 40 --seed 1 --threads 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  int counted = 0;
  for (const auto& [kind, count] : j.at("collision_by_chart_kind").items()) {
    counted += count.get<int>();
  }
  EXPECT_GT(j.at("collision").get<int>(), 0);
  EXPECT_EQ(counted, j.at("collision").get<int>());
  const CommandResult table = usv("eval --scenario harbour --policy " + policy.string() +
                                  " --episodes 8 --seed 1 --threads 1");
  EXPECT_NE(table.output.find("collisions by chart kind:"), std::string::npos) << table.output;
  fs::remove_all(dir);
}

TEST(UsvEvalCli, PolicyOrAlgoExactlyOne) {
  const fs::path dir = scratch("one");
  const fs::path policy = write_policy(dir, 94);
  CommandResult r = usv("eval --episodes 2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("exactly one of --policy FILE and --algo dwa"), std::string::npos)
      << r.output;
  r = usv("eval --episodes 2 --algo dwa --policy " + policy.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("excludes"), std::string::npos) << r.output;
  r = usv("eval --episodes 2 --algo sac");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--algo"), std::string::npos) << r.output;
  r = usv("eval --episodes 2 --dwa-config default --policy " + policy.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--dwa-config"), std::string::npos) << r.output;
  r = usv("eval --episodes 2 --algo dwa --dwa-config " + (dir / "missing.toml").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find((dir / "missing.toml").string()), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(UsvEvalCli, PolicyInfoPrintsDimensions) {
  const fs::path dir = scratch("info");
  const fs::path policy = write_policy(dir, 94);
  CommandResult r = usv("policy info --policy " + policy.string() + " --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["obs_dim"].get<int>(), 94);
  EXPECT_EQ(json["action_dim"].get<int>(), 2);
  EXPECT_EQ(json["parameters"].get<int>(), 180482);
  EXPECT_EQ(json["scenario"].get<std::string>(), "phase1");
  r = usv("policy info --policy " + policy.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("94 -> 512 -> 256 -> 2"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

TEST(UsvEvalCli, BadPolicyFilesFailNamingTheFile) {
  const fs::path dir = scratch("bad");
  CommandResult r = usv("eval --policy " + (dir / "missing.usvpol").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find((dir / "missing.usvpol").string() + ": cannot open"), std::string::npos)
      << r.output;

  const fs::path small = write_policy(dir, 10);  // not the scenario's 94 observations
  r = usv("eval --scenario phase1 --episodes 2 --policy " + small.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(small.string() + ": obs_dim: 10"), std::string::npos) << r.output;

  std::ofstream(dir / "junk.usvpol") << "not a policy";
  r = usv("policy info --policy " + (dir / "junk.usvpol").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("junk.usvpol: magic"), std::string::npos) << r.output;

  r = usv("eval --episodes 0 --policy " + small.string());
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--episodes"), std::string::npos) << r.output;
  fs::remove_all(dir);
}

}  // namespace

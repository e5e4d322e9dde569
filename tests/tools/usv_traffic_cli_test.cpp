// Tests `usv eval` on traffic (docs/traffic.md): the `encounters` object and the vessel collision
// count in --json, a policy of the paper's contract reading the prefix of an observation with a
// target channel, a policy with a channel refused on a scenario without one, and the expert as a
// method.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/ppo/ppo.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

using usv::test::CommandResult;
using usv::test::usv;

fs::path write_policy(const fs::path& dir, int obs_dim) {
  usv::rl::ActorCritic model(obs_dim, 2, usv::rl::modern_profile(), 0.3, 4);
  const fs::path path = dir / ("policy_" + std::to_string(obs_dim) + ".usvpol");
  usv::rl::save_policy(usv::rl::policy_from_model(model, "phase2"), path.string());
  return path;
}

TEST(UsvTrafficCli, EvalJsonCountsEncountersAndVesselCollisions) {
  const CommandResult r =
      usv("eval --scenario traffic/head-on --algo expert --episodes 12 --seed 3 --threads 2 --json",
          false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_EQ(json["method"].get<std::string>(), "expert");
  EXPECT_TRUE(json["collision_by_kind"].contains("vessel"));
  const auto& e = json["encounters"];
  EXPECT_EQ(e["vessels"].get<int>(), 12);  // one rule-following target per episode
  EXPECT_GT(e["total"].get<int>(), 6);
  EXPECT_LE(e["compliant"].get<int>(), e["total"].get<int>());
  int classes = 0;
  for (const auto& [name, count] : e["by_class"].items()) classes += count.get<int>();
  EXPECT_EQ(classes, e["total"].get<int>());
  EXPECT_TRUE(e["violations"].contains("rule14_head_on_not_port_to_port"));
  EXPECT_TRUE(e["scores"].contains("rule14"));
  EXPECT_GT(e["cpa_m"]["min"].get<double>(), 0.0);
  EXPECT_LE(e["cpa_m"]["min"].get<double>(), e["cpa_m"]["p50"].get<double>());
  EXPECT_TRUE(e["near_misses"].is_number_integer());
}

TEST(UsvTrafficCli, ScenariosWithoutTrafficPrintWhatTheyAlwaysDid) {
  const CommandResult r =
      usv("eval --scenario phase1 --algo expert --episodes 4 --seed 3 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto json = nlohmann::json::parse(r.output);
  EXPECT_FALSE(json.contains("encounters"));
  EXPECT_FALSE(json["collision_by_kind"].contains("vessel"));
  EXPECT_EQ(json.size(), 19u);
}

TEST(UsvTrafficCli, APolicyWithoutAChannelReadsThePrefixAndOneWithAChannelNeedsIt) {
  const usv::test::ScratchDir scratch;
  const fs::path dir = scratch.path();
  const CommandResult paper = usv("eval --scenario traffic/head-on --policy " +
                                      write_policy(dir, 94).string() + " --episodes 4 --json",
                                  false);
  ASSERT_EQ(paper.exit_code, 0) << paper.output;
  EXPECT_EQ(nlohmann::json::parse(paper.output)["episodes"].get<int>(), 4);

  const std::string traffic = write_policy(dir, 94 + 4 * 7).string();
  const CommandResult refused = usv("eval --scenario phase2 --policy " + traffic + " --episodes 4");
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("observation.targets.count = 4"), std::string::npos)
      << refused.output;
  const CommandResult added = usv("eval --scenario phase2 --policy " + traffic +
                                      " --episodes 4 --set 'observation.targets.count = 4'",
                                  false);
  EXPECT_EQ(added.exit_code, 0) << added.output;
}

// usv sweep --vessels: a density axis whose cells hold the first vessels of the same draws.
TEST(UsvTrafficCli, SweepOverTrafficDensityWritesARowAndABarPerCount) {
  const usv::test::ScratchDir scratch;
  const std::string out = (scratch.path() / "sweep").string();
  const CommandResult r =
      usv("sweep --scenario traffic/random --algo expert --levels II --noise 0 --vessels 0,2,4 "
          "--episodes 10 --seed 2 --out " +
              out,
          false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream csv(out + "/sweep.csv");
  std::string header, line;
  std::getline(csv, header);
  EXPECT_NE(header.find(",vessels,collision_vessel"), std::string::npos) << header;
  std::vector<std::string> rows;
  while (std::getline(csv, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  // no vessels, no vessel collisions: the row's last two fields
  EXPECT_EQ(rows[0].substr(rows[0].size() - 4), ",0,0") << rows[0];
  EXPECT_NE(rows[2].find(",4,"), std::string::npos) << rows[2];
  EXPECT_TRUE(fs::exists(out + "/outcomes_by_vessels.svg"));
  const CommandResult refused =
      usv("sweep --scenario traffic/random --algo expert --levels II --noise 0 --vessels 5 "
          "--episodes 4 --out " +
          out);
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find("at most 4"), std::string::npos) << refused.output;
  const CommandResult bad =
      usv("sweep --scenario traffic/random --algo expert --vessels two --episodes 4 --out " + out);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("--vessels: 'two'"), std::string::npos) << bad.output;
}

}  // namespace

// Tests tools/usv/cmd_navigate.cpp: JSON whose counts add up, the same hash for any thread
// count, the picture and the replay file, and bad input refused with a non-zero exit naming it.
#include "support/scratch_dir.hpp"
#include "support/usv_cli.hpp"
#include "support/virtual_display.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/ppo/ppo.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace {

using usv::test::CommandResult;
using usv::test::usv;

// A small random chart and an untrained policy of phase 2's observation (94 entries).
struct Inputs {
  usv::test::ScratchDir dir;
  std::string map = dir.file("map.toml");
  std::string policy = dir.file("policy.usvpol");
  Inputs() {
    const CommandResult r = usv("chart generate --size 1000 --density 60 --seed 4 --out " + map);
    EXPECT_EQ(r.exit_code, 0) << r.output;
    usv::rl::ActorCritic model(94, 2, usv::rl::modern_profile(), 0.3, 4);
    usv::rl::save_policy(usv::rl::policy_from_model(model, "phase2"), policy);
  }
  // a few short missions, so that a test takes seconds
  std::string navigate(const std::string& more, int missions = 3) const {
    return "navigate --map " + map + " --missions " + std::to_string(missions) +
           " --min-distance 120 --seed 5 --quiet " + more;
  }
};

TEST(NavigateCli, JsonCountsAddUpAndTheHashIgnoresThreads) {
  const Inputs in;
  nlohmann::json first;
  for (const char* threads : {"1", "2"}) {
    const CommandResult r = usv(in.navigate("--controller switching --policy " + in.policy +
                                            " --json --threads " + threads),
                                false);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto json = nlohmann::json::parse(r.output);
    EXPECT_EQ(json["map"].get<std::string>(), in.map);
    EXPECT_EQ(json["missions"].get<int>(), 3);
    EXPECT_EQ(json["controller"].get<std::string>(), "switching");
    EXPECT_EQ(json["success"].get<int>() + json["collision"].get<int>() + json["lost"].get<int>() +
                  json["diverged"].get<int>(),
              3);
    EXPECT_EQ(json["collision_charted"].get<int>() + json["collision_uncharted"].get<int>(),
              json["collision"].get<int>());
    for (const char* key : {"success_ci", "collision_ci", "lost_ci", "mean_driven_path_m",
                            "mean_planned_path_m", "path_ratio", "mean_time_s", "policy_share",
                            "planning_s", "replans", "collision_by_kind", "hash"}) {
      EXPECT_TRUE(json.contains(key)) << key;
    }
    if (first.is_null()) {
      first = json;
    } else {
      EXPECT_EQ(json["hash"], first["hash"]);
      EXPECT_EQ(json["steps"], first["steps"]);
    }
  }
}

TEST(NavigateCli, ThreeControllersAPictureAndAReplay) {
  const Inputs in;
  const std::string picture = in.dir.file("nav.svg"), replay = in.dir.file("mission.json");
  const CommandResult r =
      usv(in.navigate("--controller all --policy " + in.policy + " --picture " + picture +
                          " --record " + replay + " --record-mission 0",
                      1));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* line : {"policy controller", "pursuit controller", "switching controller",
                           "pursuit alone hit an uncharted obstacle", "replay of mission 0"}) {
    EXPECT_NE(r.output.find(line), std::string::npos) << line << "\n" << r.output;
  }
  EXPECT_GT(std::filesystem::file_size(picture), 2000u);
  const auto json = nlohmann::json::parse(usv::test::file_bytes(replay));
  EXPECT_EQ(json["world_key"].get<int>(), 0);
  EXPECT_EQ(json["controller"].get<std::string>(), "policy");
  EXPECT_GT(json["steps"].size(), 10u);
}

TEST(NavigateCli, TheViewerReplaysARecordedMission) {
  USV_REQUIRE_DISPLAY();
  const Inputs in;
  const std::string replay = in.dir.file("mission.json"), script = in.dir.file("keys.txt");
  const std::string shot = in.dir.file("replay.png");
  ASSERT_EQ(usv(in.navigate("--controller pursuit --record " + replay, 1)).exit_code, 0);
  std::ofstream(script) << "6 q down\n";  // 60 actions, then quit
  const CommandResult r = usv("view --replay " + replay + " --fast --script " + script +
                              " --screenshot " + shot + " --screenshot-at 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("replayed 60 actions; the replay kept to its recording"),
            std::string::npos)
      << r.output;
  EXPECT_GT(std::filesystem::file_size(shot), 10000u);
  // a file that is no replay
  const CommandResult bad = usv("view --replay " + in.map + " --fast --script " + script);
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find(in.map + ": not JSON"), std::string::npos) << bad.output;
}

TEST(NavigateCli, RefusesBadInput) {
  const Inputs in;
  const auto refuses = [&](const std::string& args, const std::string& message) {
    const CommandResult r = usv(args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  };
  refuses(in.navigate("--controller pursuit", 0), "--missions");
  refuses("navigate --map /nonexistent.toml --controller pursuit --missions 1",
          "/nonexistent.toml");
  refuses(in.navigate("--controller policy"), "--policy: the policy controller needs");
  refuses(in.navigate("--controller bogus"), "--controller: \"bogus\"");
  refuses(in.navigate("--policy " + in.map), in.map);  // not a policy file
  // the random chart has no [[mission]]s
  refuses(in.navigate("--controller pursuit --missions-from-map"), "has no missions");
  // a mission 2000 m long on a 1 km chart cannot be drawn
  refuses("navigate --map " + in.map + " --controller pursuit --missions 1 --min-distance 2000",
          "no mission 0");
}

}  // namespace

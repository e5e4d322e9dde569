// Tests rl/src/demos/demos.cpp and rl/src/planners/expert.cpp: both file forms round-trip, every
// kind of bad file is refused with its file and field, writes are atomic, and the expert stores
// complete successful episodes only and reaches the goal in nearly every episode.
#include "usvrl/demos/demos.hpp"

#include "support/scratch_dir.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace usv::rl {
namespace {

namespace fs = std::filesystem;

DemoSet tiny() {
  DemoSet d;
  d.scenario = "phase1";
  d.obs_dim = 3;
  DemoEpisode e;
  e.seed = 9, e.world = 2, e.episode = 4, e.outcome = DemoOutcome::kSuccess;
  e.observations = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  e.actions = {0.5f, -0.25f, 1.0f, 0.0f};
  e.rewards = {0.4f, 100.0f};
  e.dones = {0, 1};
  d.episodes = {e, e};
  d.episodes[1].outcome = DemoOutcome::kLost;
  return d;
}

std::string error_of(const std::string& path, int expected_obs_dim = 0) {
  try {
    load_demos(path, expected_obs_dim);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

class Demos : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return scratch_.file(name); }
  test::ScratchDir scratch_;  // one folder per test and process
  const fs::path& dir_ = scratch_.path();
};

TEST_F(Demos, JsonAndBinaryRoundTripExactly) {
  for (const char* name : {"set.json", "set.usvdemo"}) {
    save_demos(tiny(), path(name));
    const DemoSet d = load_demos(path(name), 3);
    ASSERT_EQ(d.episodes.size(), 2u);
    EXPECT_EQ(d.scenario, "phase1");
    EXPECT_EQ(d.episodes[0].observations, tiny().episodes[0].observations);
    EXPECT_EQ(d.episodes[0].actions, tiny().episodes[0].actions);
    EXPECT_EQ(d.episodes[0].rewards, tiny().episodes[0].rewards);
    EXPECT_EQ(d.episodes[1].outcome, DemoOutcome::kLost);
    EXPECT_EQ(d.episodes[0].seed, 9u);
    EXPECT_EQ(d.transitions(), 4);
  }
  // only the final files remain: the writes went through a temporary and a rename
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir_)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST_F(Demos, TruncatedOrCorruptedBinaryIsRefused) {
  save_demos(tiny(), path("set.usvdemo"));
  std::string bytes;
  {
    std::ifstream in(path("set.usvdemo"), std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(path("cut.usvdemo"), std::ios::binary) << bytes.substr(0, bytes.size() - 20);
  EXPECT_NE(error_of(path("cut.usvdemo")).find("cut.usvdemo: checksum mismatch"),
            std::string::npos);
  bytes[40] ^= 0x5a;
  std::ofstream(path("flip.usvdemo"), std::ios::binary) << bytes;
  EXPECT_NE(error_of(path("flip.usvdemo")).find("checksum mismatch"), std::string::npos);
  std::ofstream(path("short.usvdemo"), std::ios::binary) << "USVDEMO1";
  EXPECT_NE(error_of(path("short.usvdemo")).find("truncated"), std::string::npos);
}

TEST_F(Demos, MalformedOrMismatchedJsonIsRefused) {
  std::ofstream(path("bad.json")) << "{\"format\": \"usv-demos\", \"episodes\": [";
  EXPECT_NE(error_of(path("bad.json")).find("bad.json: malformed JSON"), std::string::npos);
  save_demos(tiny(), path("set.json"));
  EXPECT_NE(error_of(path("set.json"), 94).find("obs_dim: 3 does not match"), std::string::npos);
  std::string text;
  {
    std::ifstream in(path("set.json"));
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = text.find("[0.4");
  std::ofstream(path("short_obs.json"))
      << text.substr(0, at) + "[0.4" + text.substr(text.find(']', at));
  EXPECT_NE(
      error_of(path("short_obs.json")).find("episodes[0].steps[1].obs: 1 values, obs_dim is 3"),
      std::string::npos)
      << error_of(path("short_obs.json"));
  EXPECT_NE(error_of(path("none.json")).find("none.json: cannot open"), std::string::npos);
  // a file of a later format version is refused by name, not read by today's rules
  const std::string version = "\"version\":1";
  ASSERT_NE(text.find(version), std::string::npos);
  std::ofstream(path("v2.json")) << std::string(text).replace(text.find(version), version.size(),
                                                              "\"version\":2");
  EXPECT_NE(error_of(path("v2.json")).find("v2.json: version: 2 unsupported (expected 1)"),
            std::string::npos)
      << error_of(path("v2.json"));
}

TEST_F(Demos, IncompleteOrInvalidEpisodesAreNeverWritten) {
  DemoSet d = tiny();
  d.episodes[0].dones = {0, 0};
  EXPECT_THROW(save_demos(d, path("incomplete.json")), InputError);
  EXPECT_FALSE(fs::exists(path("incomplete.json")));
  d = tiny();
  d.episodes[1].actions[0] = 1.5f;
  try {
    save_demos(d, path("range.usvdemo"));
    FAIL();
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("episodes[1].actions: value outside [-1, 1]"),
              std::string::npos);
  }
  EXPECT_FALSE(fs::exists(path("range.usvdemo")));
}

TEST_F(Demos, ExpertStoresCompleteSuccessfulEpisodes) {
  const ScenarioSpec s = load_scenario_file(resolve_scenario_path("phase1"));
  const DemoSet d = generate_expert_demos(s, 12, 5);
  ASSERT_EQ(d.episodes.size(), 12u);
  EXPECT_EQ(d.obs_dim, 94);
  for (const DemoEpisode& e : d.episodes) {
    EXPECT_EQ(e.outcome, DemoOutcome::kSuccess);
    EXPECT_EQ(e.dones.back(), 1);
    EXPECT_LE(e.steps(), s.episode.max_steps);
    EXPECT_GT(e.rewards.back(), 50.0f);  // the goal reward of the last step
  }
  save_demos(d, path("expert.usvdemo"));
  EXPECT_EQ(load_demos(path("expert.usvdemo"), 94).transitions(), d.transitions());
}

// The expert stands in for the human operator: its demonstrations are only as good as it is.
// Measured at seed 7 over 100 episodes: 100 successes in phase 1 and in phase 2.
TEST(Expert, ReachesTheGoalInNearlyEveryEpisode) {
  for (const char* name : {"phase1", "phase2"}) {
    const ScenarioSpec s = load_scenario_file(resolve_scenario_path(name));
    ExpertStats stats;
    const DemoSet d = generate_expert_demos(s, 100, 7, false, 16, &stats);
    ASSERT_EQ(d.episodes.size(), 100u);
    EXPECT_GE(stats.episodes, 100) << name;
    EXPECT_EQ(stats.successes + stats.collisions + stats.lost, stats.episodes) << name;
    EXPECT_GE(stats.success_rate(), 0.93)
        << name << ": " << stats.successes << " of " << stats.episodes << ", " << stats.collisions
        << " collisions, " << stats.lost << " lost";
  }
}

// On generated water the expert reads each world's own layout. Measured at seed 7: 298 of 300
// episodes on open-sea (2 lost, 0 collisions); the threshold leaves room for 100 episodes.
TEST(Expert, SolvesGeneratedOpenSea) {
  const ScenarioSpec s = load_scenario_file(resolve_scenario_path("open-sea"));
  ExpertStats stats;
  const DemoSet d = generate_expert_demos(s, 100, 7, false, 16, &stats);
  ASSERT_EQ(d.episodes.size(), 100u);
  EXPECT_GE(stats.success_rate(), 0.94)
      << stats.successes << " of " << stats.episodes << ", " << stats.collisions << " collisions, "
      << stats.lost << " lost";
}

// A channel fence square across the course, its 4 m gap anywhere along 40 m: the expert's field,
// built over the box around boat and goal, must reach round to a gap beyond that box.
TEST(Expert, FindsTheGapOfAFenceBeyondItsWindow) {
  const ScenarioSpec s = load_scenario_file(
      resolve_scenario_path("open-sea"),
      {"generator.arena_width_m = 40", "generator.arena_height_m = 40", "generator.wave_level = 1",
       "generator.current_speed_mps = 0", "generator.wind_speed_mps = 0",
       "generator.buoys = {count = 0}", "generator.drums = {count = 0}",
       "generator.reefs = {count = 0}", "generator.moored = {count = 0}",
       "generator.lines = {count = 0}", "generator.clusters = {count = 0}",
       "generator.reef_fields = {count = 0}",
       "generator.barriers = {count = 1, buoys = 41, gaps = 1, spacing_m = 1.0, gap_m = 4.0, "
       "at = 0.5, skew_deg = 0}",
       "episode.min_goal_distance_m = 12", "episode.max_goal_distance_m = 16",
       "episode.max_steps = 500"});
  ExpertStats stats;
  generate_expert_demos(s, 40, 3, false, 8, &stats);
  EXPECT_GE(stats.success_rate(), 0.9)
      << stats.successes << " of " << stats.episodes << ", " << stats.collisions << " collisions, "
      << stats.lost << " lost";
}

}  // namespace
}  // namespace usv::rl

// Tests tools/viewer/src/demo_recorder.cpp: complete episodes are saved at once and appended
// across sessions, incomplete ones are dropped, and the file always loads with the learner's
// loader.
#include "usvviewer/demo_recorder.hpp"

#include "support/scenes.hpp"
#include "support/scratch_dir.hpp"

#include "usv/error.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace usv::viewer {
namespace {

// Drives world 0 at full push and a slight port turn until `steps` steps or the episode's end;
// returns whether it ended.
bool drive(BatchEnv& env, DemoRecorder& recorder, int steps, std::uint64_t seed) {
  const float action[2] = {1.0f, 0.1f};
  for (int k = 0; k < steps; ++k) {
    recorder.begin_step(env, action[0], action[1]);
    env.step(action);
    recorder.end_step(env, seed);
    if (env.terminated()[0] || env.truncated()[0]) return true;
  }
  return false;
}

TEST(DemoRecorder, SavesCompleteEpisodesAndAppendsAcrossSessions) {
  const test::ScratchDir dir;
  const std::string path = dir.file("demos.json");
  const ScenarioSpec s = test::scenario("phase1");
  EnvConfig config;
  config.seed = 1;
  int first_length = 0;
  {
    BatchEnv env(s, config);
    DemoRecorder recorder(path, s.name, env.obs_dim());
    EXPECT_EQ(recorder.loaded_episodes(), 0);
    EXPECT_EQ(recorder.largest_seed(), 0u);
    ASSERT_TRUE(drive(env, recorder, 1000, 1));
    first_length = recorder.demos().episodes.front().steps();
    EXPECT_EQ(recorder.saved_episodes(), 1);
    ASSERT_TRUE(std::filesystem::exists(path));  // saved the moment it ended
    // a second episode cut short: dropped, the file keeps the first only
    EXPECT_FALSE(drive(env, recorder, 5, 1));
    EXPECT_EQ(recorder.current_steps(), 5);
  }
  rl::DemoSet set = rl::load_demos(path, 94);
  ASSERT_EQ(set.episodes.size(), 1u);
  EXPECT_EQ(set.episodes[0].steps(), first_length);
  EXPECT_EQ(set.episodes[0].episode, 1u);
  EXPECT_EQ(set.episodes[0].actions[0], 1.0f);  // push 1 in the policy's space
  EXPECT_FLOAT_EQ(set.episodes[0].actions[1], 0.1f);
  // a second session appends, under a fresh seed
  {
    config.seed = 2;
    BatchEnv env(s, config);
    DemoRecorder recorder(path, s.name, env.obs_dim());
    EXPECT_EQ(recorder.loaded_episodes(), 1);
    EXPECT_EQ(recorder.largest_seed(), 1u);
    EXPECT_FALSE(drive(env, recorder, 3, 2));
    recorder.discard();  // R: the 3 steps go, and the rest of that episode is not an episode
    ASSERT_TRUE(drive(env, recorder, 1000, 2));
    EXPECT_EQ(recorder.saved_episodes(), 0);
    EXPECT_EQ(recorder.dropped_episodes(), 0);
    // after a reset, as the teleop does, the next episode is whole
    recorder.discard();
    env.reset();
    EXPECT_FALSE(drive(env, recorder, 3, 2));
    recorder.discard();
    env.reset();
    ASSERT_TRUE(drive(env, recorder, 1000, 2));
    EXPECT_EQ(recorder.saved_episodes(), 1);
  }
  set = rl::load_demos(path, 94);
  ASSERT_EQ(set.episodes.size(), 2u);
  EXPECT_EQ(set.episodes[0].steps(), first_length);
  EXPECT_EQ(set.episodes[1].seed, 2u);
  EXPECT_EQ(set.episodes[1].episode, 4u);  // after the joined-late 1 and its successors
  EXPECT_EQ(set.episodes[1].dones.back(), 1);
}

TEST(DemoRecorder, SuccessesOnlyDropsOtherOutcomes) {
  const test::ScratchDir dir;
  const std::string path = dir.file("demos.usvdemo");
  const ScenarioSpec s = test::scenario("phase1");
  BatchEnv env(s, EnvConfig{});
  DemoRecorder recorder(path, s.name, env.obs_dim(), true);
  // full push straight ahead from the fixed start: never the goal within the step limit here
  const float action[2] = {0.0f, 0.0f};
  for (int k = 0; k < s.episode.max_steps; ++k) {
    recorder.begin_step(env, action[0], action[1]);
    env.step(action);
    recorder.end_step(env, 0);
  }
  EXPECT_EQ(recorder.dropped_episodes(), 1);  // lost at the step limit
  EXPECT_EQ(recorder.saved_episodes(), 0);
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(DemoRecorder, RefusesAFileOfAnotherScenario) {
  const test::ScratchDir dir;
  const std::string path = dir.file("demos.json");
  const ScenarioSpec s = test::scenario("phase1");
  {
    BatchEnv env(s, EnvConfig{});
    DemoRecorder recorder(path, s.name, env.obs_dim());
    ASSERT_TRUE(drive(env, recorder, 1000, 0));
  }
  try {
    DemoRecorder other(path, "phase2", 94);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scenario: the file holds demonstrations of phase1"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(DemoRecorder(path, "phase1", 10), InputError);  // another observation size
}

}  // namespace
}  // namespace usv::viewer

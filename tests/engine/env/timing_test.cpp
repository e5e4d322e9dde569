// Tests engine/src/env/env_timing.cpp, the [timing] table and the command delay of the step
// (docs/environment.md#timing): each part of the observation is the fresh one of its delay ago,
// drawn delays are reproducible for any thread count, and bad timing input is refused by key.
#include "support/scenes.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace usv {
namespace {

constexpr int kWorlds = 8;
constexpr int kSteps = 40;

// The observations of every step of `scenario` under a fixed turning action, (steps + 1) x
// worlds x obs_dim, and the episode step of each.
struct Observed {
  std::vector<std::vector<float>> obs;
  std::vector<std::vector<int>> steps;
  std::uint64_t hash = 0;
};

Observed observe_run(const ScenarioSpec& scenario, EnvConfig config = {}) {
  config.num_worlds = kWorlds;
  config.seed = 5;
  BatchEnv env(scenario, config);
  Observed r;
  std::vector<float> actions(2 * kWorlds);
  for (int t = 0; t <= kSteps; ++t) {
    r.obs.emplace_back(env.observations(),
                       env.observations() + static_cast<std::size_t>(kWorlds) * env.obs_dim());
    r.steps.emplace_back(env.episode_steps(), env.episode_steps() + kWorlds);
    for (int w = 0; w < kWorlds; ++w) {
      actions[2 * w] = 0.8f;
      actions[2 * w + 1] = (t / 10 + w) % 2 == 0 ? 0.6f : -0.4f;
    }
    env.step(actions.data());
  }
  r.hash = env.state_hash();
  return r;
}

// Entries [first, first + count) of world w at time t of `delayed` equal those of `fresh`
// `lag` steps earlier within the episode (its first observation before that).
void expect_lagged(const Observed& fresh, const Observed& delayed, int obs_dim, int first,
                   int count, int lag) {
  for (int t = 0; t <= kSteps; ++t) {
    for (int w = 0; w < kWorlds; ++w) {
      const int back = std::min(lag, delayed.steps[t][w]);
      const float* want = fresh.obs[t - back].data() + w * obs_dim + first;
      const float* got = delayed.obs[t].data() + w * obs_dim + first;
      for (int i = 0; i < count; ++i) {
        ASSERT_EQ(got[i], want[i]) << "step " << t << " world " << w << " entry " << first + i;
      }
    }
  }
}

TEST(Timing, TheRangesAreTheFreshOnesOfTheirDelayAgo) {
  const ScenarioSpec plain = test::scenario("phase2");
  const ScenarioSpec late = test::scenario("phase2", {"timing.lidar_delay_s = 0.2"});
  const EnvSpec spec = describe(plain);
  const Observed fresh = observe_run(plain), delayed = observe_run(late);
  // the boat moves as it did (the delay is only in what it observes)
  EXPECT_EQ(fresh.obs.back().size(), delayed.obs.back().size());
  expect_lagged(fresh, delayed, spec.obs_dim, kObsLidar, spec.obs_dim - kObsLidar, 2);
  expect_lagged(fresh, delayed, spec.obs_dim, 0, kObsLidar, 0);
  // and it is a delay: some step's ranges differ from the fresh ones
  EXPECT_NE(fresh.obs[kSteps], delayed.obs[kSteps]);
}

TEST(Timing, ThePoseIsThePoseOfItsDelayAgo) {
  const ScenarioSpec plain = test::scenario("phase2");
  const EnvSpec spec = describe(plain);
  const Observed fresh = observe_run(plain);
  const Observed whole = observe_run(test::scenario("phase2", {"timing.pose_delay_s = 0.1"}));
  expect_lagged(fresh, whole, spec.obs_dim, 0, kObsLidar, 1);
  expect_lagged(fresh, whole, spec.obs_dim, kObsLidar, spec.obs_dim - kObsLidar, 0);
  // half a period: the surge reading lies between the two samples it is interpolated from
  const Observed half = observe_run(test::scenario("phase2", {"timing.pose_delay_s = 0.05"}));
  int between = 0;
  for (int t = 2; t <= kSteps; ++t) {
    for (int w = 0; w < kWorlds; ++w) {
      if (half.steps[t][w] < 1) continue;
      const float now = fresh.obs[t][w * spec.obs_dim + kObsSurge];
      const float before = fresh.obs[t - 1][w * spec.obs_dim + kObsSurge];
      const float got = half.obs[t][w * spec.obs_dim + kObsSurge];
      EXPECT_GE(got, std::min(now, before) - 1e-6f);
      EXPECT_LE(got, std::max(now, before) + 1e-6f);
      between += got != now && got != before;
    }
  }
  EXPECT_GT(between, kSteps * kWorlds / 2);
}

TEST(Timing, TheTargetChannelHasADelayOfItsOwn) {
  const ScenarioSpec plain = test::scenario("traffic/random");
  const EnvSpec spec = describe(plain);
  ASSERT_GT(spec.targets, 0);
  const Observed fresh = observe_run(plain);
  const Observed late =
      observe_run(test::scenario("traffic/random", {"timing.targets_delay_s = 0.3"}));
  expect_lagged(fresh, late, spec.obs_dim, spec.target_offset, spec.obs_dim - spec.target_offset,
                3);
  expect_lagged(fresh, late, spec.obs_dim, 0, spec.target_offset, 0);
}

TEST(Timing, AWorldsSensingDelayIsTheScenariosForTheWholeObservation) {
  const ScenarioSpec plain = test::scenario("traffic/random");
  EnvConfig config;
  config.world_observation_delay.assign(kWorlds, 0.2);
  const Observed swept = observe_run(plain, config);
  const Observed written = observe_run(test::scenario(
      "traffic/random",
      {"timing.lidar_delay_s = 0.2", "timing.pose_delay_s = 0.2", "timing.targets_delay_s = 0.2"}));
  EXPECT_EQ(swept.obs, written.obs);
  config.world_observation_delay.assign(kWorlds, -1);
  EXPECT_EQ(observe_run(plain, config).obs, observe_run(plain).obs);
  config.world_observation_delay.assign(kWorlds, 2.5);
  EXPECT_THROW(observe_run(plain, config), InputError);
}

TEST(Timing, DrawnDelaysAreTheSameForAnyThreadCount) {
  const ScenarioSpec s = test::scenario(
      "phase2", {"timing.lidar_delay_s = [0.0, 0.4]", "timing.pose_delay_s = [0.0, 0.2]"});
  EnvConfig one, two;
  two.num_threads = 2;
  const Observed a = observe_run(s, one), b = observe_run(s, two);
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.obs, b.obs);
  // the worlds drew different delays: not every world lags like world 0
  const Observed fixed = observe_run(test::scenario("phase2", {"timing.lidar_delay_s = 0.2"}));
  EXPECT_NE(a.obs, fixed.obs);
}

// A command that changes acts only after the delay; one that stays the same is unaffected.
TEST(Timing, TheCommandDelayHoldsThePreviousCommand) {
  const std::vector<std::string> underway = {"episode.start_underway = true"};
  std::vector<std::string> held = underway;
  held.push_back("timing.command_delay_s = 0.04");
  const auto after = [](const ScenarioSpec& s, float push, float turn) {
    EnvConfig config;
    config.num_worlds = 4;
    BatchEnv env(s, config);
    std::vector<float> actions(8);
    for (int w = 0; w < 4; ++w) actions[2 * w] = push, actions[2 * w + 1] = turn;
    for (int t = 0; t < 3; ++t) env.step(actions.data());
    return std::vector<float>(env.state().hull_r.begin(), env.state().hull_r.begin() + 4);
  };
  const ScenarioSpec now = test::scenario("phase2", underway),
                     late = test::scenario("phase2", held);
  EXPECT_EQ(late.step.command_delay_substeps, 2);
  // an underway start holds full push and a centred helm: the same command, the same boat
  EXPECT_EQ(after(now, 1.0f, 0.0f), after(late, 1.0f, 0.0f));
  // a new turn starts later: after three periods the boat turns more slowly
  const std::vector<float> prompt = after(now, 1.0f, 1.0f), delayed = after(late, 1.0f, 1.0f);
  for (int w = 0; w < 4; ++w) {
    EXPECT_GT(prompt[w], delayed[w]);
    EXPECT_GT(delayed[w], 0.0f);
  }
}

TEST(TimingFile, BadTimingIsRefusedByKey) {
  const auto message = [](const std::string& name, const std::string& line) {
    try {
      test::scenario(name, {line});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("phase2", "timing.lidar_delay_s = -0.1").find("timing.lidar_delay_s"),
            std::string::npos);
  EXPECT_NE(message("phase2", "timing.pose_delay_s = 3.0").find("timing.pose_delay_s"),
            std::string::npos);
  EXPECT_NE(message("phase2", "timing.lidar_delay_s = [0.3, 0.1]").find("timing.lidar_delay_s"),
            std::string::npos);
  EXPECT_NE(message("phase2", "timing.targets_delay_s = 0.1").find("needs the target channel"),
            std::string::npos);
  EXPECT_NE(message("phase2", "timing.command_delay_s = 0.095").find("timing.command_delay_s"),
            std::string::npos);
  EXPECT_NE(message("phase2", "timing.bogus = 1").find("timing.bogus: unknown key"),
            std::string::npos);
  EXPECT_EQ(message("phase2", "timing.command_delay_s = 0.025"), "accepted");
}

}  // namespace
}  // namespace usv

// Tests the [vessel_variation] table and its factors in the dynamics (engine/src/dynamics/step.cpp,
// engine/src/env/env_sensors.cpp; docs/environment.md#vessel-variation): each factor moves the
// boat the way its physics says, and the draws are per world and episode, the same for any
// thread count.
#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace usv {
namespace {

// Phase 1 in calm, still water, then `overrides`.
ScenarioSpec calm_phase1(const std::vector<std::string>& overrides = {}) {
  std::vector<std::string> lines = {"water.level = \"calm\"", "water.current_speed_mps = 0",
                                    "water.wind_speed_mps = 0"};
  lines.insert(lines.end(), overrides.begin(), overrides.end());
  return load_scenario_file(resolve_scenario_path("phase1"), lines);
}

// Surge speed and yaw rate of world 0 after `steps` steps of (push, turn) from rest.
struct Motion {
  float u, r;
};

Motion after(const ScenarioSpec& s, int steps, float push, float turn) {
  EnvConfig config;
  config.num_worlds = 1;
  BatchEnv env(s, config);
  const float action[2] = {push, turn};
  for (int t = 0; t < steps; ++t) env.step(action);
  return {env.state().hull_u[0], env.state().hull_r[0]};
}

TEST(VesselVariation, EachFactorMovesTheBoatAsItsPhysicsSays) {
  const ScenarioSpec plain = calm_phase1();
  const Motion cruise = after(plain, 60, 1, 0), turning = after(plain, 20, 1, 1);
  const Motion early = after(plain, 5, 1, 0);
  // more thrust or less damping: faster; more damping: slower
  EXPECT_GT(after(calm_phase1({"vessel_variation.thrust_scale = 1.3"}), 60, 1, 0).u,
            cruise.u * 1.05f);
  EXPECT_GT(after(calm_phase1({"vessel_variation.damping_scale = 0.7"}), 60, 1, 0).u,
            cruise.u * 1.05f);
  EXPECT_LT(after(calm_phase1({"vessel_variation.damping_scale = 1.3"}), 60, 1, 0).u,
            cruise.u * 0.95f);
  // a heavier boat gathers way more slowly
  EXPECT_LT(after(calm_phase1({"vessel_variation.mass_scale = 1.5"}), 5, 1, 0).u, early.u * 0.9f);
  // a larger nozzle deflection turns it faster
  EXPECT_GT(after(calm_phase1({"vessel_variation.nozzle_scale = 1.3"}), 20, 1, 1).r,
            turning.r * 1.02f);
  // the factors at 1 are the file's vessel, bit for bit
  const std::vector<std::string> ones = {
      "vessel_variation.thrust_scale = 1", "vessel_variation.damping_scale = [1, 1]",
      "vessel_variation.mass_scale = 1.0", "vessel_variation.nozzle_scale = 1",
      "vessel_variation.lag_scale = 1"};
  const Motion same = after(calm_phase1(ones), 60, 1, 0);
  EXPECT_EQ(same.u, cruise.u);
  EXPECT_EQ(same.r, cruise.r);
}

// Surge speed of world 0 after cruising at full push and then `glide` steps with the jets cut.
float after_cut(const ScenarioSpec& s, int glide) {
  EnvConfig config;
  config.num_worlds = 1;
  BatchEnv env(s, config);
  const float full[2] = {1, 0}, cut[2] = {0, 0};
  for (int t = 0; t < 60; ++t) env.step(full);
  for (int t = 0; t < glide; ++t) env.step(cut);
  return env.state().hull_u[0];
}

TEST(VesselVariation, SlowerJetsKeepPushingLongerAfterTheCut) {
  // the lag factor scales the impeller's spin-down: slower jets leave the boat faster after the
  // cut, quicker jets slower; the cruise before it nearly the same (a longer command lag only
  // delays the thrust by milliseconds)
  const ScenarioSpec plain = calm_phase1();
  const float base = after_cut(plain, 10);
  EXPECT_GT(after_cut(calm_phase1({"vessel_variation.lag_scale = 1.5"}), 10), base * 1.02f);
  EXPECT_LT(after_cut(calm_phase1({"vessel_variation.lag_scale = 0.5"}), 10), base * 0.98f);
  const float cruise = after_cut(plain, 0);
  EXPECT_NEAR(after_cut(calm_phase1({"vessel_variation.lag_scale = 1.5"}), 0), cruise,
              0.01f * cruise);
}

TEST(VesselVariation, DrawnPerWorldAndEpisodeTheSameForAnyThreadCount) {
  const ScenarioSpec s = calm_phase1(
      {"vessel_variation.thrust_scale = [0.8, 1.2]", "vessel_variation.mass_scale = [0.9, 1.1]",
       "vessel_variation.lag_scale = [0.5, 2]", "episode.max_steps = 5"});
  const auto run = [&s](int threads) {
    EnvConfig config;
    config.num_worlds = 32;
    config.num_threads = threads;
    config.seed = 4;
    BatchEnv env(s, config);
    std::vector<float> first(env.state().vessel_thrust_scale.begin(),
                             env.state().vessel_thrust_scale.end());
    const std::vector<float> actions(64, 0.5f);
    for (int t = 0; t < 5; ++t) env.step(actions.data());  // every world begins a new episode
    std::vector<float> second(env.state().vessel_thrust_scale.begin(),
                              env.state().vessel_thrust_scale.end());
    return std::make_pair(first, std::make_pair(second, env.state_hash()));
  };
  const auto one = run(1), two = run(2);
  EXPECT_EQ(one, two);
  const std::vector<float>& first = one.first;
  for (const float f : first) {
    EXPECT_GE(f, 0.8f);
    EXPECT_LE(f, 1.2f);
  }
  EXPECT_NE(*std::min_element(first.begin(), first.end()),
            *std::max_element(first.begin(), first.end()));
  EXPECT_NE(first, one.second.first);  // a new episode, a new vessel
}

TEST(VesselVariationFile, FactorsOutsideTheirRangeAreRefusedByKey) {
  const auto message = [](const std::string& line) {
    try {
      calm_phase1({line});
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("vessel_variation.mass_scale = 0.1").find("vessel_variation.mass_scale"),
            std::string::npos);
  EXPECT_NE(
      message("vessel_variation.thrust_scale = [1.2, 0.8]").find("vessel_variation.thrust_scale"),
      std::string::npos);
  EXPECT_NE(message("vessel_variation.drag_scale = 1").find("unknown key"), std::string::npos);
  // a sweep's per-world spread is checked before anything is built from it
  EnvConfig config;
  config.num_worlds = 2;
  config.world_vessel_spread = {0.1, 0.9};
  try {
    BatchEnv env(calm_phase1(), config);
    FAIL() << "accepted";
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find("world_vessel_spread: 0.900000 of world 1"),
              std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace usv

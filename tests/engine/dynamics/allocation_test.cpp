// Tests that engine/src/dynamics/step.cpp and engine/src/env/batch_env.cpp allocate nothing per
// step (docs/style.md#no-allocation-in-a-step): every global operator new is replaced by a
// counting one.
#include "support/counting_allocator.hpp"
#include "support/scenes.hpp"

#include "usv/chart_scenario.hpp"

#include <gtest/gtest.h>

namespace usv {
namespace {

TEST(Allocation, CountingSeesAlignedState) {
  const long before = test::allocation_count();
  const State s = make_state(10, 1);
  EXPECT_GT(test::allocation_count() - before, 10);  // every field is an aligned allocation
}

TEST(Allocation, StepAllocatesNothing) {
  for (const int level : {0, 3}) {
    const Model m = test::usv100_model(level);
    State s = test::started_state(m, 1000, 1);
    const auto actions = test::uniform_actions(1000, 0.5f, 0.3f);
    step_dynamics(m, s, actions.data(), 2);  // first parallel region starts the thread pool
    const long before = test::allocation_count();
    for (int i = 0; i < 50; ++i) step_dynamics(m, s, actions.data(), 2);
    EXPECT_EQ(test::allocation_count() - before, 0) << "level " << level;
  }
}

TEST(Allocation, EnvStepAllocatesOnlyAtHullContacts) {
  // open-sea: a generator redraws every world's layout, water and noise at each reset; harbour:
  // a chart scene, its drums woken as boats pass
  for (const char* name : {"phase2", "test", "open-sea", "harbour"}) {
    ScenarioSpec s =
        std::string(name) == "harbour"
            ? chart_scenario(test::scenario("phase2"),
                             load_chart_file(std::string(USV_SCENARIO_DIR) + "/maps/harbour.toml"))
            : test::scenario(name);
    s.lidar.noise_variance = 0.5;
    EnvConfig c;
    c.num_worlds = 200;
    c.num_threads = 2;
    BatchEnv env(s, c);
    std::vector<float> actions(400);
    for (int w = 0; w < 200; ++w) actions[2 * w] = 0.9f, actions[2 * w + 1] = (w % 5 - 2) * 0.4f;
    for (int i = 0; i < 30; ++i) env.step(actions.data());  // warm: resets, contacts, scratch
    const long before = test::allocation_count();
    int hull_contacts = 0;
    for (int i = 0; i < 100; ++i) {  // many resets and collisions
      env.step(actions.data());
      for (int w = 0; w < 200; ++w) {
        hull_contacts +=
            env.terminated()[w] && env.episode_records()[w].outcome == Outcome::kCollision;
      }
    }
    // FCL's libccd glue allocates 2-3 small objects per narrowphase call (6-7 for a chart's
    // convex prisms), and the step calls it only where footprints meet: at most once per
    // collision (which ends the episode)
    const long per_call = std::string(name) == "harbour" ? 7 : 3;
    EXPECT_LE(test::allocation_count() - before, per_call * hull_contacts) << name;
    EXPECT_GT(hull_contacts, 0) << name;
  }
}

}  // namespace
}  // namespace usv

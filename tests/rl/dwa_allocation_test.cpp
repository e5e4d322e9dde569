// Tests that rl/src/planners/dwa.cpp allocates nothing per act once its scratch has grown to the
// batch (docs/style.md#no-allocation-in-a-step): every global operator new is replaced by a
// counting one.
#include "support/counting_allocator.hpp"
#include "support/scenes.hpp"
#include "usvrl/planners/dwa.hpp"

#include <gtest/gtest.h>

namespace usv::rl {
namespace {

TEST(DwaAllocation, ActAllocatesNothingOnceGrown) {
  EnvConfig config;
  config.num_worlds = 20;
  config.num_threads = 2;
  BatchEnv env(test::scenario("phase2"), config);
  DwaPlanner planner(env.scenario(), DwaSettings{}, 2);
  std::vector<int> worlds(20);
  for (int w = 0; w < 20; ++w) worlds[w] = w;
  std::vector<float> actions(40);
  planner.act(env, worlds.data(), 20, actions.data());  // grows the scratch, starts the threads
  long during_acts = 0;
  for (int step = 0; step < 5; ++step) {
    const long before = test::allocation_count();
    planner.act(env, worlds.data(), 20 - 3 * step, actions.data());  // fewer worlds: no growth
    during_acts += test::allocation_count() - before;
    env.step(actions.data());  // (FCL may allocate on a hull contact: not counted)
  }
  EXPECT_EQ(during_acts, 0);
}

}  // namespace
}  // namespace usv::rl

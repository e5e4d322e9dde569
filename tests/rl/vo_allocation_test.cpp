// Tests that rl/src/planners/vo.cpp allocates nothing per act once its scratch has grown to the
// env (no allocation inside a step, docs/architecture.md), on traffic: every global operator new is
// replaced by a counting one.
#include "support/counting_allocator.hpp"
#include "support/scenes.hpp"
#include "usvrl/planners/vo.hpp"

#include <gtest/gtest.h>

namespace usv::rl {
namespace {

TEST(VoAllocation, ActAllocatesNothingOnceGrown) {
  EnvConfig config;
  config.num_worlds = 20;
  config.num_threads = 2;
  BatchEnv env(test::scenario("traffic/random"), config);
  env.reset();
  VoPlanner planner(env.scenario(), VoSettings{}, 2);
  std::vector<int> worlds(20);
  for (int w = 0; w < 20; ++w) worlds[w] = w;
  std::vector<float> actions(40);
  planner.act(env, worlds.data(), 20, actions.data());  // grows the scratch, starts the threads
  long during_acts = 0;
  for (int step = 0; step < 30; ++step) {
    const long before = test::allocation_count();
    planner.act(env, worlds.data(), 20 - step % 7, actions.data());
    during_acts += test::allocation_count() - before;
    env.step(actions.data());
  }
  EXPECT_EQ(during_acts, 0);
}

}  // namespace
}  // namespace usv::rl

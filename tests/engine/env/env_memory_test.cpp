// Tests engine/src/env/env_memory.cpp and the demo generator's sizing: a world's bytes follow
// its scenario, cover what a batch allocates, and a batch or a demo set that the machine cannot
// hold is refused before anything is allocated.
#include "support/scenes.hpp"
#include "usvrl/demos/demos.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <climits>
#include <gtest/gtest.h>

#include <cstdint>
#include <malloc.h>
#include <string>

namespace {

std::uint64_t world_bytes(const std::string& scenario) {
  return usv::env_world_bytes(usv::test::scenario(scenario), usv::EnvConfig{});
}

TEST(EnvMemory, AWorldsBytesFollowItsScenario) {
  const usv::ScenarioSpec phase2 = usv::test::scenario("phase2");
  const auto obs_dim = static_cast<std::uint64_t>(usv::describe(phase2).obs_dim);
  // at least the State, two observation rows and the pooled ranges
  EXPECT_GT(world_bytes("phase2"), usv::state_world_bytes() + 3 * obs_dim * sizeof(float));
  // a generator's obstacle slots, a chart's near list and drawn obstacles, traffic's vessels
  EXPECT_GT(world_bytes("open-sea"), world_bytes("phase1"));
  EXPECT_GT(world_bytes("harbour"), world_bytes("phase2"));
  EXPECT_GT(world_bytes("traffic/random"), world_bytes("phase2"));
}

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitizedHeap = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitizedHeap = true;
#else
constexpr bool kSanitizedHeap = false;
#endif
#else
constexpr bool kSanitizedHeap = false;
#endif

// In use on the heap (glibc: arenas and mmapped blocks), what a batch's buffers are.
std::uint64_t heap_in_use() {
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
}

// The estimate against the heap a batch of worlds holds once built and reset, per world (the
// difference of two batch sizes, so that the model and the scratch cancel out).
TEST(EnvMemory, TheEstimateCoversWhatABatchHolds) {
  if (kSanitizedHeap) GTEST_SKIP() << "AddressSanitizer's allocator is not glibc's: mallinfo2 is 0";
  for (const char* name : {"phase2", "open-sea", "harbour", "traffic/random"}) {
    const usv::ScenarioSpec scenario = usv::test::scenario(name);
    const auto held = [&](int worlds) {
      usv::EnvConfig config;
      config.num_worlds = worlds;
      const std::uint64_t before = heap_in_use();
      const usv::BatchEnv env(scenario, config);
      return heap_in_use() - before;
    };
    const double measured = (static_cast<double>(held(2048)) - held(1024)) / 1024;
    const double estimate = static_cast<double>(world_bytes(name));
    // 2 % below: what glibc's bookkeeping adds per block beyond the bytes asked for (measured
    // here: phase2 and harbour hold 0.5 % more than the buffers' bytes)
    EXPECT_GE(estimate, 0.98 * measured) << name;
    EXPECT_LE(estimate, 1.25 * measured) << name;
  }
}

TEST(EnvMemory, ABatchTheMachineCannotHoldIsRefusedBeforeAllocating) {
  usv::EnvConfig config;
  config.num_worlds = INT_MAX;
  const usv::ScenarioSpec phase2 = usv::test::scenario("phase2");
  try {
    const usv::BatchEnv env(phase2, config);
    FAIL() << "accepted";
  } catch (const usv::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(
                  "env: num_worlds 2147483647: 2147483647 worlds of phase2 need about ", 0),
              0u)
        << e.what();
  }
  try {
    usv::require_env_memory(phase2, config, "--worlds");
    FAIL() << "accepted";
  } catch (const usv::InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--worlds 2147483647: ", 0), 0u) << e.what();
  }
}

TEST(EnvMemory, ExpertDemosAreSizedBeforeTheyRun) {
  const usv::ScenarioSpec phase1 = usv::test::scenario("phase1");
  const std::uint64_t kept = usv::rl::require_demo_memory(phase1, 10, "", "--episodes");
  const std::uint64_t binary = usv::rl::require_demo_memory(phase1, 10, "d.usvdemo", "--episodes");
  const std::uint64_t json = usv::rl::require_demo_memory(phase1, 10, "d.json", "--episodes");
  // 200 steps of 94 + 2 + 1 floats and a done byte each, at most
  EXPECT_GE(kept, 10u * 200 * (97 * 4 + 1));
  EXPECT_GT(binary, kept);
  EXPECT_GT(json, binary);
  if (usv::available_memory().bytes > (std::uint64_t{100} << 30)) GTEST_SKIP() << "it fits";
  EXPECT_THROW(usv::rl::generate_expert_demos(phase1, 1000000, 1), usv::InputError);
}

}  // namespace

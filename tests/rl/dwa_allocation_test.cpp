// Tests that rl/src/dwa.cpp allocates nothing per act once its scratch has grown to the batch
// (style.md 8.2 item 9): every global operator new is replaced by a counting one.
#include "support/scenes.hpp"
#include "usvrl/dwa.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};

void* counted(std::size_t size, std::size_t alignment) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  const std::size_t rounded = (size + alignment - 1) / alignment * alignment;
  if (void* p = std::aligned_alloc(alignment, rounded == 0 ? alignment : rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

// Replacements of the global allocation functions; GCC cannot see that they pair up.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) { return counted(size, alignof(std::max_align_t)); }
void* operator new[](std::size_t size) { return counted(size, alignof(std::max_align_t)); }
void* operator new(std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return counted(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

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
    const long before = g_allocations.load();
    planner.act(env, worlds.data(), 20 - 3 * step, actions.data());  // fewer worlds: no growth
    during_acts += g_allocations.load() - before;
    env.step(actions.data());  // (FCL may allocate on a hull contact: not counted)
  }
  EXPECT_EQ(during_acts, 0);
}

}  // namespace
}  // namespace usv::rl

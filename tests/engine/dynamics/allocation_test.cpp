// Tests that engine/src/dynamics/step.cpp and engine/src/env/batch_env.cpp allocate nothing per
// step (style.md 8.2 item 9): every global operator new is replaced by a counting one.
#include "support/scenes.hpp"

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

namespace usv {
namespace {

TEST(Allocation, CountingSeesAlignedState) {
  const long before = g_allocations.load();
  const State s = make_state(10, 1);
  EXPECT_GT(g_allocations.load() - before, 10);  // every field is an aligned allocation
}

TEST(Allocation, StepAllocatesNothing) {
  for (const int level : {0, 3}) {
    const Model m = test::usv100_model(level);
    State s = test::started_state(m, 1000, 1);
    const auto actions = test::uniform_actions(1000, 0.5f, 0.3f);
    step_dynamics(m, s, actions.data(), 2);  // first parallel region starts the thread pool
    const long before = g_allocations.load();
    for (int i = 0; i < 50; ++i) step_dynamics(m, s, actions.data(), 2);
    EXPECT_EQ(g_allocations.load() - before, 0) << "level " << level;
  }
}

TEST(Allocation, EnvStepAllocatesOnlyAtHullContacts) {
  for (const char* name : {"phase2", "test"}) {
    ScenarioSpec s = test::scenario(name);
    s.lidar.noise_variance = 0.5;
    EnvConfig c;
    c.num_worlds = 200;
    c.num_threads = 2;
    BatchEnv env(s, c);
    std::vector<float> actions(400);
    for (int w = 0; w < 200; ++w) actions[2 * w] = 0.9f, actions[2 * w + 1] = (w % 5 - 2) * 0.4f;
    for (int i = 0; i < 30; ++i) env.step(actions.data());  // warm: resets, contacts, scratch
    const long before = g_allocations.load();
    int hull_contacts = 0;
    for (int i = 0; i < 100; ++i) {  // many resets and collisions
      env.step(actions.data());
      for (int w = 0; w < 200; ++w) {
        hull_contacts +=
            env.terminated()[w] && env.episode_records()[w].outcome == Outcome::kCollision;
      }
    }
    // FCL's libccd glue allocates 2-3 small objects per narrowphase call, and the step calls it
    // only where footprints meet: at most once per collision (which ends the episode)
    EXPECT_LE(g_allocations.load() - before, 3L * hull_contacts) << name;
    EXPECT_GT(hull_contacts, 0) << name;
  }
}

}  // namespace
}  // namespace usv

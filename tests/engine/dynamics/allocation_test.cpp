// Tests that engine/src/dynamics/step.cpp allocates nothing per step (style.md 8.2 item 9).
#include "support/scenes.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace usv {
namespace {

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

}  // namespace
}  // namespace usv

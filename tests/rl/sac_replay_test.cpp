// Tests rl/src/sac/sac_replay.cpp: the ring overwrites its oldest transitions, and minibatches are
// uniform draws of stored columns, the same for the same key.
#include "usvrl/sac/sac.hpp"

#include <gtest/gtest.h>

namespace usv::rl {
namespace {

void add_numbered(ReplayBuffer& buffer, int i) {
  const float obs[3] = {float(i), 0, 0}, next[3] = {float(i) + 0.5f, 0, 0};
  const float action[2] = {0.1f * i, -0.1f * i};
  buffer.add(obs, action, 10.0f * i, next, i % 2 == 0);
}

TEST(ReplayBuffer, WrapsAroundOverwritingTheOldest) {
  ReplayBuffer buffer(3, 2, 5);
  for (int i = 0; i < 4; ++i) add_numbered(buffer, i);
  EXPECT_EQ(buffer.size, 4);
  EXPECT_EQ(buffer.next, 4);
  for (int i = 4; i < 7; ++i) add_numbered(buffer, i);
  EXPECT_EQ(buffer.size, 5);
  EXPECT_EQ(buffer.next, 2);
  // columns 0 and 1 now hold transitions 5 and 6; 2, 3, 4 still hold 2, 3, 4
  const int expected[5] = {5, 6, 2, 3, 4};
  for (int c = 0; c < 5; ++c) {
    const int i = expected[c];
    EXPECT_EQ(buffer.observations(0, c), float(i));
    EXPECT_EQ(buffer.next_observations(0, c), float(i) + 0.5f);
    EXPECT_FLOAT_EQ(buffer.actions(1, c), -0.1f * i);
    EXPECT_EQ(buffer.rewards[c], 10.0f * i);
    EXPECT_EQ(buffer.terminal[c], i % 2 == 0 ? 1.0f : 0.0f);
  }
}

TEST(ReplayBuffer, SamplesGatherStoredColumnsReproducibly) {
  ReplayBuffer buffer(3, 2, 8);
  for (int i = 0; i < 6; ++i) add_numbered(buffer, i);
  ReplaySample a(3, 2, 200), b(3, 2, 200), c(3, 2, 200);
  sample_replay(buffer, 7, 11, a);
  sample_replay(buffer, 7, 11, b);
  sample_replay(buffer, 7, 12, c);
  EXPECT_EQ(a.indices, b.indices);
  EXPECT_NE(a.indices, c.indices);
  int seen[6] = {};
  for (int k = 0; k < 200; ++k) {
    const long long i = a.indices[k];
    ASSERT_GE(i, 0);
    ASSERT_LT(i, 6);  // only filled columns
    ++seen[i];
    EXPECT_EQ(a.observations(0, k), float(i));
    EXPECT_EQ(a.next_observations(0, k), float(i) + 0.5f);
    EXPECT_EQ(a.rewards[k], 10.0f * i);
    EXPECT_FLOAT_EQ(a.actions(0, k), 0.1f * i);
    EXPECT_EQ(a.terminal[k], i % 2 == 0 ? 1.0f : 0.0f);
  }
  for (const int n : seen) EXPECT_GT(n, 10);  // about 33 each
}

}  // namespace
}  // namespace usv::rl

// Tests rl/src/eval/statistics.cpp against published values.
#include "usvrl/eval/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace usv::rl {
namespace {

TEST(Statistics, WilsonIntervalMatchesPublishedValues) {
  // Newcombe (1998), Table I: 0 / 10 -> [0, 0.2775]; 81 / 263 -> [0.2553, 0.3662]
  Interval i = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(i.low, 0.0);
  EXPECT_NEAR(i.high, 0.2775, 1e-4);
  i = wilson_interval(81, 263);
  EXPECT_NEAR(i.low, 0.2553, 1e-4);
  EXPECT_NEAR(i.high, 0.3662, 1e-4);
  i = wilson_interval(10, 10);  // never above 1, and not degenerate at the edge
  EXPECT_DOUBLE_EQ(i.high, 1.0);
  EXPECT_NEAR(i.low, 0.7225, 1e-4);
  EXPECT_TRUE(std::isnan(wilson_interval(0, 0).low));
}

TEST(Statistics, StudentQuantilesAndMeanInterval) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(30), 2.042);
  EXPECT_NEAR(student_t_975(60), 2.0003, 2e-4);
  EXPECT_NEAR(student_t_975(120), 1.9799, 2e-4);
  EXPECT_NEAR(student_t_975(100000), 1.95999, 1e-4);
  const MeanInterval m = mean_interval({1.0, 2.0, 3.0});
  EXPECT_EQ(m.n, 3);
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.ci.high - m.mean, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(m.mean - m.ci.low, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_TRUE(std::isnan(mean_interval({5.0}).ci.low));
  EXPECT_TRUE(std::isnan(mean_interval({}).mean));
}

}  // namespace
}  // namespace usv::rl

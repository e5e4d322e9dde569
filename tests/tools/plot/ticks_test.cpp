// Tests tools/plot ticks: steps of 1, 2 or 5 times a power of ten, and their labels.
#include "usvplot/ticks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace usv::plot {
namespace {

TEST(NiceTicks, UnitRange) {
  EXPECT_DOUBLE_EQ(nice_step(0, 1, 6), 0.2);
  const std::vector<double> ticks = nice_ticks(0, 1, 6);
  ASSERT_EQ(ticks.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ticks[i], 0.2 * i, 1e-12);
  EXPECT_DOUBLE_EQ(nice_step(0, 1, 11), 0.1);
}

TEST(NiceTicks, EnvironmentSteps) {
  // A 200,000-step run with matplotlib's 5 % margins.
  const std::vector<double> ticks = nice_ticks(-10000, 210000, 8);
  EXPECT_EQ(ticks, (std::vector<double>{0, 50000, 100000, 150000, 200000}));
  EXPECT_EQ(format_ticks(ticks, 50000),
            (std::vector<std::string>{"0", "50k", "100k", "150k", "200k"}));
}

TEST(NiceTicks, ZeroIsExactAndNegativeLabelsUseAMinusSign) {
  const std::vector<double> ticks = nice_ticks(-0.3, 0.3, 7);
  EXPECT_EQ(ticks.size(), 7u);
  EXPECT_EQ(ticks[3], 0.0);
  EXPECT_FALSE(std::signbit(ticks[3]));
  const std::vector<std::string> labels = format_ticks(ticks, 0.1);
  EXPECT_EQ(labels[3], "0.0");
  EXPECT_EQ(labels[0], "\u22120.3");
  EXPECT_EQ(labels[6], "0.3");
}

TEST(NiceTicks, Millions) {
  EXPECT_EQ(format_ticks({0, 500000, 1000000, 1500000}, 500000),
            (std::vector<std::string>{"0", "0.5M", "1.0M", "1.5M"}));
  EXPECT_EQ(format_ticks({-40, -20, 0, 20}, 20),
            (std::vector<std::string>{"\u221240", "\u221220", "0", "20"}));
}

TEST(NiceTicks, EveryStepIsOneTwoOrFiveTimesAPowerOfTen) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-6, 7);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    const double scale = std::pow(10.0, exponent(rng));
    double lo = unit(rng) * scale;
    double hi = unit(rng) * scale;
    if (lo > hi) std::swap(lo, hi);
    if (!(hi - lo > 1e-9 * scale)) continue;
    const int max_ticks = 3 + trial % 8;
    const double step = nice_step(lo, hi, max_ticks);
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-12));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                std::abs(mantissa - 5) < 1e-9)
        << "step " << step << " for [" << lo << ", " << hi << "]";
    const std::vector<double> ticks = nice_ticks(lo, hi, max_ticks);
    ASSERT_LE(static_cast<int>(ticks.size()), max_ticks);
    // The step is the finest that fits: room for 6 ticks always gets at least 2.
    if (max_ticks >= 6) {
      EXPECT_GE(ticks.size(), 2u) << lo << " " << hi << " " << max_ticks;
    }
    for (const double t : ticks) {
      EXPECT_GE(t, lo - 1e-9 * step);
      EXPECT_LE(t, hi + 1e-9 * step);
      EXPECT_NEAR(t / step, std::round(t / step), 1e-6);
    }
  }
}

TEST(NiceTicks, RefusesAnEmptyRange) {
  EXPECT_THROW(nice_step(1, 1, 5), std::invalid_argument);
  EXPECT_THROW(nice_step(0, NAN, 5), std::invalid_argument);
}

}  // namespace
}  // namespace usv::plot

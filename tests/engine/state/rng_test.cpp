// Tests engine/include/usv/rng.hpp: Philox-4x32-10 known answers and stream independence.
#include "usv/rng.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace usv {
namespace {

TEST(Philox, MatchesRandom123KnownAnswers) {
  // Random123 kat_vectors: philox4x32 10 rounds, counter 0 and key 0.
  const RngBlock zero = philox4x32(0, 0, 0, 0, 0);
  EXPECT_EQ(zero.word[0], 0x6627e8d5u);
  EXPECT_EQ(zero.word[1], 0xe169c58du);
  EXPECT_EQ(zero.word[2], 0xbc57ac4cu);
  EXPECT_EQ(zero.word[3], 0x9b00dbd8u);
  // counter all ones, key all ones
  const RngBlock ones =
      philox4x32(0xffffffffffffffffull, 0xffffffffu, 0xffffffffu, 0xffffffffu, 0xffffffffu);
  EXPECT_EQ(ones.word[0], 0x408f276du);
  EXPECT_EQ(ones.word[1], 0x41c83b0eu);
  EXPECT_EQ(ones.word[2], 0xa20bc7c6u);
  EXPECT_EQ(ones.word[3], 0x6d5451fdu);
}

TEST(Rng, SameKeySameSequenceOtherKeyOtherSequence) {
  Rng a(7, 3, 1, 0, RngStream::kWaves), b(7, 3, 1, 0, RngStream::kWaves);
  Rng other_world(7, 4, 1, 0, RngStream::kWaves), other_stream(7, 3, 1, 0, RngStream::kGoal);
  std::set<std::uint32_t> seen;
  for (int i = 0; i < 100; ++i) {
    const std::uint32_t x = a.next_u32();
    EXPECT_EQ(x, b.next_u32());
    EXPECT_NE(x, other_world.next_u32());
    EXPECT_NE(x, other_stream.next_u32());
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 100u);
}

TEST(Rng, UniformAndNormalMoments) {
  Rng rng(1, 0, 0, 0, RngStream::kSensorNoise);
  const int n = 200000;
  double sum = 0, sum_sq = 0, normal_sum = 0, normal_sq = 0;
  for (int i = 0; i < n; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sum_sq += u * u;
    const double z = rng.normal();
    normal_sum += z;
    normal_sq += z * z;
  }
  // 5-sigma bounds on the sample moments
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sum_sq / n - 0.25, 1.0 / 12, 0.003);
  EXPECT_NEAR(normal_sum / n, 0.0, 5 / std::sqrt(n));
  EXPECT_NEAR(normal_sq / n, 1.0, 5 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace usv

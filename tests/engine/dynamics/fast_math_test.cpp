// Tests engine/include/usv/fast_math.hpp: accuracy, and lanes equal to the scalar path bit for bit.
#include "usv/fast_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace usv {
namespace {

TEST(FastMath, SincosIsAccurate) {
  for (double x = -200; x <= 200; x += 0.0137) {
    Real s, c;
    math::sincos<Real>(static_cast<Real>(x), s, c);
    const double xr = static_cast<Real>(x);
    ASSERT_NEAR(s, std::sin(xr), 2e-6 + 1e-7 * std::fabs(xr)) << x;
    ASSERT_NEAR(c, std::cos(xr), 2e-6 + 1e-7 * std::fabs(xr)) << x;
  }
}

TEST(FastMath, LanesEqualScalarBitForBit) {
  Lanes x;
  for (int l = 0; l < kLanes; ++l) x[l] = static_cast<Real>(-37.3 + 5.1 * l);
  Lanes s, c;
  math::sincos<Lanes>(x, s, c);
  const Lanes wrapped = math::wrap_angle<Lanes>(x);
  for (int l = 0; l < kLanes; ++l) {
    Real ss, cc;
    math::sincos<Real>(x[l], ss, cc);
    // lane values copied out: clang takes no address of a vector element
    const Real sl = s[l], cl = c[l], wl = wrapped[l];
    EXPECT_EQ(std::memcmp(&ss, &sl, sizeof(Real)), 0);
    EXPECT_EQ(std::memcmp(&cc, &cl, sizeof(Real)), 0);
    const Real w = math::wrap_angle<Real>(x[l]);
    EXPECT_EQ(std::memcmp(&w, &wl, sizeof(Real)), 0);
  }
}

TEST(FastMath, SincFromSquareAndWrap) {
  for (double z = 0.01; z <= kPi; z += 0.01) {
    EXPECT_NEAR(math::sinc_from_square<Real>(static_cast<Real>(z * z)), std::sin(z) / z, 1.5e-3);
  }
  EXPECT_NEAR(math::wrap_angle<Real>(Real(3 * kPi / 2)), -kPi / 2, 1e-6);
  EXPECT_NEAR(math::wrap_angle<Real>(Real(-7.0)), -7.0 + 2 * kPi, 1e-6);
}

}  // namespace
}  // namespace usv

#pragma once
/// @file fast_math.hpp
/// Branch-free maths written once for a scalar Real and for Lanes (kLanes worlds in lockstep).
/// Built only from +, -, *, / and selects, so every lane, and the scalar path, computes bitwise
/// the same result (std::sin would not: libmvec and libm differ, and neither is ours to pin).
/// Public so that libusvpolicy pools a point cloud with the engine's own arithmetic.

#include "usv/real.hpp"

#include <cstdint>
#include <type_traits>

namespace usv {

/// Worlds advanced together by one vector instruction stream (16 floats: one AVX-512 register,
/// two AVX2 registers).
inline constexpr int kLanes = 16;

using Lanes = Real __attribute__((vector_size(kLanes * sizeof(Real))));
#if defined(USV_DOUBLE)
using LaneInts = std::int64_t __attribute__((vector_size(kLanes * sizeof(std::int64_t))));
#else
using LaneInts = std::int32_t __attribute__((vector_size(kLanes * sizeof(std::int32_t))));
#endif

namespace math {

template <class T>
constexpr bool kIsLanes = std::is_same_v<T, Lanes>;

/// Round to nearest (ties to even) for |x| < 2^22 by the 1.5 * 2^mantissa trick.
template <class T>
inline T round_nearest(T x) {
  constexpr Real kMagic = sizeof(Real) == 4 ? Real(12582912.0) : Real(6755399441055744.0);
  return (x + kMagic) - kMagic;
}

/// sin and cos of x, |x| < ~1e4. Cody-Waite reduction by pi/2, then the Cephes single-precision
/// minimax polynomials on [-pi/4, pi/4]; absolute error ~1e-7 near 0, growing with |x| as the
/// float argument itself loses bits.
template <class T>
inline void sincos(T x, T& s, T& c) {
  const T q = round_nearest<T>(x * Real(0.636619772367581343));
  const T r = (x - q * Real(1.5707963705062866)) - q * Real(-4.37113900018624283e-8);
  const T r2 = r * r;
  const T sp =
      r + r * r2 *
              (Real(-1.6666654611e-1) + r2 * (Real(8.3321608736e-3) + r2 * Real(-1.9515295891e-4)));
  const T cp = Real(1) - Real(0.5) * r2 +
               r2 * r2 *
                   (Real(4.166664568298827e-2) +
                    r2 * (Real(-1.388731625493765e-3) + r2 * Real(2.443315711809948e-5)));
  if constexpr (kIsLanes<T>) {
    const LaneInts quadrant = __builtin_convertvector(q, LaneInts);
    const LaneInts odd = (quadrant & 1) != 0;
    const T s0 = odd ? cp : sp;
    const T c0 = odd ? sp : cp;
    s = (quadrant & 2) != 0 ? -s0 : s0;
    c = ((quadrant + 1) & 2) != 0 ? -c0 : c0;
  } else {
    const auto quadrant = static_cast<std::int64_t>(q);
    const bool odd = (quadrant & 1) != 0;
    const T s0 = odd ? cp : sp;
    const T c0 = odd ? sp : cp;
    s = (quadrant & 2) != 0 ? -s0 : s0;
    c = ((quadrant + 1) & 2) != 0 ? -c0 : c0;
  }
}

/// sin(z)/z from z^2, Taylor series to z^10: error below 1.5e-3 for |z| <= pi (the model keeps
/// wave components inside that range, compile_waves).
template <class T>
inline T sinc_from_square(T z2) {
  return Real(1) + z2 * (Real(-1.0 / 6.0) +
                         z2 * (Real(1.0 / 120.0) +
                               z2 * (Real(-1.0 / 5040.0) +
                                     z2 * (Real(1.0 / 362880.0) + z2 * Real(-1.0 / 39916800.0)))));
}

template <class T>
inline T abs(T x) {
  return x < Real(0) ? -x : x;
}

template <class T>
inline T clamp(T x, Real lo, Real hi) {
  const T low = x < lo ? T{} + lo : x;
  return low > hi ? T{} + hi : low;
}

/// atan2 to ~1e-5 rad: octant reduction and a degree-11 odd minimax polynomial for atan on [0, 1].
inline Real atan2(Real y, Real x) {
  const Real ax = x < 0 ? -x : x, ay = y < 0 ? -y : y;
  const Real big = ax > ay ? ax : ay, small = ax > ay ? ay : ax;
  if (big == 0) return 0;
  const Real t = small / big, t2 = t * t;
  Real a =
      t *
      (Real(0.99997726) +
       t2 * (Real(-0.33262347) +
             t2 * (Real(0.19354346) +
                   t2 * (Real(-0.11643287) + t2 * (Real(0.05265332) + t2 * Real(-0.01172120))))));
  if (ay > ax) a = Real(0.5 * kPi) - a;
  if (x < 0) a = Real(kPi) - a;
  return y < 0 ? -a : a;
}

/// Angle wrapped to (-pi, pi].
template <class T>
inline T wrap_angle(T a) {
  return a - Real(2.0 * kPi) * round_nearest<T>(a * Real(1.0 / (2.0 * kPi)));
}

}  // namespace math
}  // namespace usv

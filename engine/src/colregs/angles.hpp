#pragma once
// Angle and length helpers of the COLREG module (usv/colregs.hpp), private to engine/src/colregs/.

#include "usv/real.hpp"

#include <cmath>

namespace usv::colregs::detail {

inline constexpr double kTwoPi = 2 * kPi;

// [0, 2 pi). The second test catches a tiny negative angle, which rounds up to 2 pi.
inline double wrap_two_pi(double a) {
  double w = a - kTwoPi * std::floor(a / kTwoPi);
  if (w >= kTwoPi) w -= kTwoPi;
  return w;
}

// [-pi, pi).
inline double wrap_pi(double a) { return wrap_two_pi(a + kPi) - kPi; }

// The plain root of x^2 + y^2: std::hypot guards against overflow that no range here reaches,
// at several times the cost, and the env calls these for every vessel of every world each step.
inline double norm(double x, double y) { return std::sqrt(x * x + y * y); }

// Degrees, for comparing with the thresholds as the sources write them.
inline double degrees(double a) { return a / kDegree; }

}  // namespace usv::colregs::detail

#pragma once
/// @file real.hpp
/// The engine's floating-point type and physical constants.

namespace usv {

#if defined(USV_DOUBLE)
using Real = double;
#else
/// Scalar of every State array. float by default: 8 AVX2 lanes per vector and ample precision
/// for a 1 m boat in arenas up to a few km (docs/physics.md#integration-and-precision). Build with
/// -DUSV_DOUBLE=ON for double.
using Real = float;
#endif

inline constexpr double kGravity = 9.81;  // [m/s^2]
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegree = kPi / 180;  // [rad/deg]
inline constexpr double kAirDensity = 1.225;  // [kg/m^3]

}  // namespace usv

#pragma once
// Calm-water hull forces: surge resistance, linear manoeuvring derivatives and strip-wise
// cross-flow drag (docs/physics.md#hull-forces-simplified-strip-theory).

#include "usv/fast_math.hpp"
#include "usv/model.hpp"

namespace usv {

/// Surge resistance law fitted to the braking trials: X = -(d1 phi(u) + d2 u|u|), where
/// phi(u) = u above the tail speed u* and u|u|/u* below it. The weak low-speed tail is what
/// reproduces the ~1.1 m intercept of the paper's glide distances (Table 1;
/// docs/maneuvering.md#braking-mechanisms).
template <class T>
inline T surge_damping(const Model& m, T u) {
  const T au = math::abs(u);
  const T linear = au >= m.surge_tail_speed ? u : u * au / m.surge_tail_speed;
  return -(m.surge_linear * linear + m.surge_quadratic * u * au);
}

/// Sway force and yaw moment: the linear MMG derivatives, plus Hoerner cross-flow drag
/// 0.5 rho T C_D |v_j| v_j dx on every strip moving sideways at v + x_j r (PVS crossFlowDrag,
/// with midpoint strips).
template <class T>
inline void sway_yaw_damping(const Model& m, T v, T r, T& y, T& n) {
  T cross_y = T{} + Real(0), cross_n = T{} + Real(0);
  for (int j = 0; j < m.num_strips; ++j) {
    const T vj = v + m.strip_x[j] * r;
    const T fj = -m.crossflow_per_strip * math::abs(vj) * vj;
    cross_y += fj;
    cross_n += m.strip_x[j] * fj;
  }
  y = cross_y - m.sway_linear * v - m.sway_yaw * r;
  n = cross_n - m.yaw_sway * v - m.yaw_linear * r;
}

}  // namespace usv

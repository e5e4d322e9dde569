#pragma once
/// @file target_channel.hpp
/// The target channel's arithmetic (docs/traffic.md#target-channel), header-only so that the env
/// and libusvpolicy build the same floats from the same vessels: which targets are listed, and
/// each one's entries. Not an API of its own (namespace detail).

#include "usv/colregs.hpp"
#include "usv/env_spec.hpp"
#include "usv/fast_math.hpp"

#include <algorithm>
#include <cmath>

namespace usv::detail {

/// Indices into `ships` [n] of those within `range` [m] of `own`, nearest first (ties in the
/// given order), into `order` [n]; returns how many. `distance` [n] is scratch.
inline int nearest_targets(const colregs::Ship& own, const colregs::Ship* ships, int n,
                           double range, int* order, Real* distance) {
  int listed = 0;
  for (int k = 0; k < n; ++k) {  // by insertion: a handful of vessels
    const Real dx = static_cast<Real>(ships[k].x - own.x);
    const Real dy = static_cast<Real>(ships[k].y - own.y);
    const Real d = std::sqrt(dx * dx + dy * dy);
    if (d > range) continue;
    distance[k] = d;
    int j = listed++;
    for (; j > 0 && distance[order[j - 1]] > d; --j) order[j] = order[j - 1];
    order[j] = k;
  }
  return listed;
}

/// One target's kTargetFeatures entries as `own`, heading with sine s and cosine c, observes it:
/// present, body-frame relative position and velocity, DCPA, and TCPA clipped to [0, horizon].
inline void target_entries(const colregs::Ship& own, Real s, Real c, const colregs::Ship& target,
                           const TargetScale& scale, double horizon, float* e) {
  const double dx = target.x - own.x, dy = target.y - own.y;
  const double dvx = target.vx - own.vx, dvy = target.vy - own.vy;
  const colregs::Cpa cpa = colregs::closest_approach(own, target);
  e[0] = 1.0f;
  e[1] = static_cast<float>(c * dx + s * dy) * scale.range;
  e[2] = static_cast<float>(-s * dx + c * dy) * scale.range;
  e[3] = static_cast<float>(c * dvx + s * dvy) * scale.velocity;
  e[4] = static_cast<float>(-s * dvx + c * dvy) * scale.velocity;
  e[5] = static_cast<float>(cpa.dcpa) * scale.range;
  e[6] = static_cast<float>(std::clamp(cpa.tcpa, 0.0, horizon)) * scale.time;
}

}  // namespace usv::detail

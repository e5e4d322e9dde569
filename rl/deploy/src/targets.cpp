// usv_policy_observe_targets: the boat's AIS/ARPA targets to a traffic policy's target channel,
// by the engine's own arithmetic (engine/include/usv/target_channel.hpp), so that what a boat
// observes is bitwise what the env observed in training for the same vessels, without noise.
#include "handle.hpp"
#include "usv_policy.h"

#include "usv/target_channel.hpp"

#include <algorithm>
#include <cmath>

extern "C" int usv_policy_num_targets(const usv_policy* p) {
  if (p == nullptr) return 0;
  const usv::deploy::Contract& c = p->image.contract;
  if (!c.present) return 0;
  return (p->image.net.obs_dim - 4 - c.rings * c.sectors) / usv::deploy::kTargetFeatures;
}

extern "C" double usv_policy_target_range(const usv_policy* p) {
  return p == nullptr ? 0 : p->image.contract.target_range;
}

extern "C" int usv_policy_observe_targets(usv_policy* p, const usv_policy_navigation* nav,
                                          double vx, double vy, const usv_policy_target* targets,
                                          std::size_t count, float* observation) {
  if (p == nullptr) return -1;
  const usv::deploy::Contract& c = p->image.contract;
  if (!c.present || c.targets == 0) {
    return p->fail(
        "usv_policy_observe_targets: the policy file carries no target channel settings (a "
        "policy without a channel, or a version-2 file: save it again with this build's usv)");
  }
  if (nav == nullptr || observation == nullptr || (targets == nullptr && count > 0)) {
    return p->fail("usv_policy_observe_targets: NULL argument");
  }
  if (count > kMaxTargets) {
    return p->fail("usv_policy_observe_targets: more than 1024 vessels in one call");
  }
  using usv::Real;
  // the engine's float pose (BatchEnv's hull state is float), its ground velocity in double
  const usv::colregs::Ship own{static_cast<double>(static_cast<Real>(nav->x)),
                               static_cast<double>(static_cast<Real>(nav->y)),
                               static_cast<double>(static_cast<Real>(nav->heading)), vx, vy};
  usv::colregs::Ship* ships = p->ships.data();
  for (std::size_t k = 0; k < count; ++k) {
    const usv_policy_target& t = targets[k];
    if (!std::isfinite(t.x) || !std::isfinite(t.y) || !std::isfinite(t.vx) ||
        !std::isfinite(t.vy)) {
      return p->fail("usv_policy_observe_targets: a target with a non-finite field");
    }
    ships[k] = usv::colregs::Ship{static_cast<Real>(t.x), static_cast<Real>(t.y), 0,
                                  static_cast<Real>(t.vx), static_cast<Real>(t.vy)};
  }
  const int listed = usv::detail::nearest_targets(
      own, ships, static_cast<int>(count), c.target_range, p->order.data(), p->distance.data());
  const usv::TargetScale scale{c.target_scale[0], c.target_scale[1], c.target_scale[2]};
  Real s, cs;
  usv::math::sincos<Real>(static_cast<Real>(nav->heading), s, cs);
  float* channel = observation + 4 + c.rings * c.sectors;
  std::fill(channel, channel + c.targets * usv::deploy::kTargetFeatures, 0.0f);
  for (int j = 0; j < std::min(listed, c.targets); ++j) {
    usv::detail::target_entries(own, s, cs, ships[p->order[j]], scale, c.tcpa_horizon,
                                channel + j * usv::deploy::kTargetFeatures);
  }
  p->error[0] = '\0';
  return 0;
}

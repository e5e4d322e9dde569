#pragma once
// The opaque handle of usv_policy.h: the loaded file and every buffer acting and observing use,
// sized at load so that no call after it allocates.

#include "policy_image.hpp"

#include "usv/colregs.hpp"
#include "usv/real.hpp"

#include <cstddef>
#include <vector>

/// Vessels one usv_policy_observe_targets call takes at most: a harbour's AIS list.
inline constexpr std::size_t kMaxTargets = 1024;

struct usv_policy {
  usv::deploy::Image image;
  std::vector<float> scratch_a, scratch_b;  // (widest x kBlock) activations of one block
  std::vector<float> raw;                   // (action_dim x kBlock) actor outputs of one block
  std::vector<float> features;              // (rings x sectors) [m] pooled ranges
  // usv_policy_observe_targets: the vessels of one call, their order and ranges
  std::vector<usv::colregs::Ship> ships;  // (kMaxTargets)
  std::vector<int> order;                 // (kMaxTargets)
  std::vector<usv::Real> distance;        // (kMaxTargets) [m]
  char error[512] = {};                   // usv_policy_last_error

  /// Records `message` for usv_policy_last_error; returns -1, the failing calls' result.
  int fail(const char* message);
};

#pragma once
// The opaque handle of usv_policy.h: the loaded file and every buffer acting and observing use,
// sized at load so that no call after it allocates.

#include "policy_image.hpp"

#include <vector>

struct usv_policy {
  usv::deploy::Image image;
  std::vector<float> scratch_a, scratch_b;  // (widest x kBlock) activations of one block
  std::vector<float> raw;                   // (action_dim x kBlock) actor outputs of one block
  std::vector<float> features;              // (rings x sectors) [m] pooled ranges
  char error[512] = {};                     // usv_policy_last_error

  /// Records `message` for usv_policy_last_error; returns -1, the failing calls' result.
  int fail(const char* message);
};

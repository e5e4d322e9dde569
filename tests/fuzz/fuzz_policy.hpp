#pragma once
// The small policy the harnesses' seeds and scenes start from: obs_dim -> 3 -> 2 with constant
// weights, the normaliser on and the env's action mapping (push = (a0 + 1) / 2, turn = a1).

#include "usvrl/policy/policy_file.hpp"

#include <string>

namespace usv::fuzz {

inline rl::Policy small_policy(int obs_dim) {
  rl::Policy p;
  p.spec = rl::MlpSpec{{obs_dim, 3, 2}, rl::OutputActivation::kTanh};
  for (int l = 0; l < 2; ++l) {
    rl::PolicyLayer layer;
    layer.weight.setConstant(p.spec.sizes[l + 1], p.spec.sizes[l], 0.25f * (l + 1));
    layer.bias.setConstant(p.spec.sizes[l + 1], -0.125f);
    p.layers.push_back(layer);
  }
  p.normalizer.enabled = true;
  p.normalizer.mean.setConstant(obs_dim, 0.5f);
  p.normalizer.inv_std.setConstant(obs_dim, 2.0f);
  p.log_std.setConstant(2, -1.0f);
  p.action_scale = Eigen::VectorXf::Constant(2, 1.0f);
  p.action_scale[0] = 0.5f;
  p.action_offset = Eigen::VectorXf::Zero(2);
  p.action_offset[0] = 0.5f;
  p.scenario = "phase1";
  p.observation_layout = "fuzz seed";
  return p;
}

}  // namespace usv::fuzz

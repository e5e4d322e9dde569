// SAC's deployable actor (rl/include/usvrl/sac/sac_trainer.hpp,
// docs/policy-format.md#what-the-policy-computes): the mean rows of the actor's head with a tanh
// output, so the USVPOL1 file's deterministic action is the squashed mean.
#include "usvrl/sac/sac_trainer.hpp"

#include <cmath>

namespace usv::rl {

Policy sac_policy_from_model(const SacModel& model, const SacSpec& spec,
                             const std::string& scenario_name, const std::string& layout) {
  const Mlp<float>& actor = model.actor;
  const int m = model.action_dim, last = actor.layers() - 1;
  Policy p;
  p.spec = actor.spec();
  p.spec.sizes.back() = m;
  p.spec.output = OutputActivation::kTanh;
  for (int l = 0; l < actor.layers(); ++l) {
    if (l < last) {
      p.layers.push_back(PolicyLayer{actor.weight(l), actor.bias(l)});
    } else {
      // rows 0 .. m-1 are the mean; the log-std rows are not part of the deterministic action
      p.layers.push_back(PolicyLayer{actor.weight(l).topRows(m), actor.bias(l).head(m)});
    }
  }
  const int d = actor.inputs();
  p.normalizer.enabled = false;
  p.normalizer.mean = Eigen::VectorXf::Zero(d);
  p.normalizer.inv_std = Eigen::VectorXf::Ones(d);
  p.log_std.resize(m);
  const double half_range = 0.5 * (spec.log_std_max - spec.log_std_min);
  for (int k = 0; k < m; ++k) {
    // the head's log-std where the last hidden layer is zero: for information only
    p.log_std[k] = static_cast<float>(spec.log_std_min +
                                      half_range * (std::tanh(actor.bias(last)[m + k]) + 1.0));
  }
  p.action_scale.resize(m);
  p.action_offset.resize(m);
  for (int k = 0; k < m; ++k) {
    p.action_scale[k] = kPolicyActionScale[k];
    p.action_offset[k] = kPolicyActionOffset[k];
  }
  p.scenario = scenario_name;
  p.observation_layout =
      !layout.empty() ? layout
                      : "d,theta,u,r,lidar[" + std::to_string(d - 4) +
                            "]: goal distance, goal bearing, surge speed, yaw rate, then the lidar "
                            "sector ranges (docs/environment.md#observation)";
  return p;
}

}  // namespace usv::rl

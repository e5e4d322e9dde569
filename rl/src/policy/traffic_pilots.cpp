// Policy files as traffic pilots: the policy's deterministic action on each vessel's own
// observation, reading the prefix it knows where the scenario adds a target channel.
#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/error.hpp"
#include "usv/traffic_pilot.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

namespace usv::rl {
namespace {

class PolicyPilot final : public TrafficPilot {
 public:
  PolicyPilot(Policy policy, int threads) : policy_(std::move(policy)), threads_(threads) {}

  void act(const float* observations, int rows, int stride, float* actions) override {
    const int d = policy_.obs_dim();
    if (d == stride) return policy_.act(observations, rows, actions, threads_);
    const auto n = static_cast<std::size_t>(rows);
    if (prefix_.size() < n * d) prefix_.resize(n * d);
    for (std::size_t i = 0; i < n; ++i) {
      std::copy_n(observations + i * stride, d, prefix_.data() + i * d);
    }
    policy_.act(prefix_.data(), rows, actions, threads_);
  }

 private:
  Policy policy_;
  int threads_;
  std::vector<float> prefix_;
};

bool same(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

template <class T>
std::string differs(const char* field, T policy, T env) {
  std::ostringstream out;
  out << field << ": " << policy << ", the scenario's " << env;
  return out.str();
}

}  // namespace

std::string observation_mismatch(int policy_obs_dim, const BatchEnv& env) {
  const EnvSpec& spec = env.spec();
  if (policy_obs_dim == env.obs_dim() || (spec.targets > 0 && policy_obs_dim == spec.target_offset))
    return "";
  const int targets = (policy_obs_dim - spec.target_offset) / kTargetFeatures;
  const std::string hint =
      spec.targets == 0 && policy_obs_dim > env.obs_dim() &&
              (policy_obs_dim - env.obs_dim()) % kTargetFeatures == 0
          ? " (the policy reads a target channel of " + std::to_string(targets) +
                " vessels: add --set 'observation.targets.count = " + std::to_string(targets) + "')"
          : "";
  return "obs_dim: " + std::to_string(policy_obs_dim) + " does not match scenario '" +
         env.scenario().name + "' observation size " + std::to_string(env.obs_dim()) + hint;
}

std::string contract_mismatch(const ObservationContract& p, const ObservationContract& e) {
  if (!p.present || !e.present) return "";
  if (p.ring_elevations.size() != e.ring_elevations.size()) {
    return differs("contract.num_rings", p.ring_elevations.size(), e.ring_elevations.size());
  }
  for (std::size_t i = 0; i < p.ring_elevations.size(); ++i) {
    if (!same(p.ring_elevations[i], e.ring_elevations[i])) {
      return differs("contract.ring_elevations", p.ring_elevations[i], e.ring_elevations[i]);
    }
  }
  if (p.sectors != e.sectors) return differs("contract.sectors", p.sectors, e.sectors);
  if (p.beams != e.beams) return differs("contract.beams", p.beams, e.beams);
  if (!same(p.fan, e.fan)) return differs("contract.fan", p.fan, e.fan);
  if (!same(p.max_range, e.max_range))
    return differs("contract.max_range", p.max_range, e.max_range);
  if (!same(p.action_period, e.action_period)) {
    return differs("contract.action_period", p.action_period, e.action_period);
  }
  const float ps[] = {p.scale.goal_distance, p.scale.goal_bearing, p.scale.surge, p.scale.yaw_rate,
                      p.scale.range};
  const float es[] = {e.scale.goal_distance, e.scale.goal_bearing, e.scale.surge, e.scale.yaw_rate,
                      e.scale.range};
  const char* names[] = {"contract.scale.goal_distance", "contract.scale.goal_bearing",
                         "contract.scale.surge", "contract.scale.yaw_rate", "contract.scale.range"};
  for (int i = 0; i < 5; ++i) {
    if (!same(ps[i], es[i])) return differs(names[i], ps[i], es[i]);
  }
  return "";
}

void attach_traffic_pilots(BatchEnv& env, int threads) {
  const ScenarioSpec& scenario = env.scenario();
  if (!scenario.traffic) return;
  const ObservationContract own = observation_contract(scenario);
  for (std::size_t e = 0; e < scenario.traffic->vessels.size(); ++e) {
    const TrafficVesselSpec& v = scenario.traffic->vessels[e];
    if (v.motion != TrafficMotion::kPolicy) continue;
    Policy policy;
    try {
      policy = load_policy(v.policy);
    } catch (const InputError& error) {
      throw InputError(v.policy_where + ": " + error.what());
    }
    std::string why = observation_mismatch(policy.obs_dim(), env);
    if (why.empty()) why = contract_mismatch(policy.contract, own);
    if (!why.empty()) {
      throw InputError(v.policy_where + ": " + v.policy +
                       " is a policy of another contract: " + why);
    }
    env.set_traffic_pilot(static_cast<int>(e),
                          std::make_shared<PolicyPilot>(std::move(policy), threads));
  }
}

}  // namespace usv::rl

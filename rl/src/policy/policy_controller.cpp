// A policy file as a Controller: gathers the asked worlds' observations and runs Policy::act.
#include "usvrl/policy/controller.hpp"
#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/error.hpp"

#include <algorithm>

namespace usv::rl {

PolicyController::PolicyController(const Policy& policy, int threads, std::string source)
    : policy_(policy), threads_(threads), source_(std::move(source)) {}

void PolicyController::check(const BatchEnv& env) const {
  const std::string why = observation_mismatch(policy_.obs_dim(), env);
  if (!why.empty()) throw InputError(source_ + ": " + why);
}

void PolicyController::act(const BatchEnv& env, const int* worlds, int count, float* actions) {
  const auto stride = static_cast<std::size_t>(env.obs_dim());
  const auto d = static_cast<std::size_t>(policy_.obs_dim());
  if (observations_.size() < count * d) observations_.resize(count * d);
  for (int i = 0; i < count; ++i) {
    std::copy_n(env.observations() + worlds[i] * stride, d, observations_.data() + i * d);
  }
  policy_.act(observations_.data(), count, actions, threads_);
}

}  // namespace usv::rl

// The PPO profiles, the actor-critic and its update's flop count (usvrl/ppo/ppo.hpp).
#include "usvrl/ppo/ppo.hpp"

#include "usv/rng.hpp"

#include <cmath>

namespace usv::rl {

namespace {

std::vector<int> critic_layers(int obs_dim, const std::vector<int>& hidden) {
  std::vector<int> layers{obs_dim};
  layers.insert(layers.end(), hidden.begin(), hidden.end());
  layers.push_back(1);
  return layers;
}

}  // namespace

PpoSpec paper_profile() { return PpoSpec{}; }

PpoSpec modern_profile() {
  PpoSpec s;
  s.profile = "modern";
  s.epochs = 10;
  s.minibatches = 32;
  s.gae_lambda = 0.95;
  s.actor_learning_rate = 3e-4;
  s.critic_learning_rate = 3e-4;
  s.normalize_returns = false;
  s.normalize_advantages = true;
  s.max_grad_norm = 0.5;
  s.target_kl = 0.0;
  s.bootstrap_truncation = true;
  s.bootstrap_cut = true;
  s.normalize_observations = true;
  s.entropy_coefficient = 0.0;
  return s;
}

ActorCritic::ActorCritic(int obs_dim, int action_dim, const PpoSpec& spec, double initial_std,
                         std::uint64_t seed)
    : actor(MlpSpec{{obs_dim, 512, 256, action_dim}, OutputActivation::kTanh}),
      critic(MlpSpec{critic_layers(obs_dim, spec.critic_hidden), OutputActivation::kLinear}),
      log_std(Vector::Constant(action_dim, static_cast<float>(std::log(initial_std)))),
      actor_optimiser(actor.parameters().size(),
                      AdamSpec{spec.actor_learning_rate, 0.9, 0.999, 1e-8, spec.max_grad_norm}),
      critic_optimiser(critic.parameters().size(),
                       AdamSpec{spec.critic_learning_rate, 0.9, 0.999, 1e-8, spec.max_grad_norm}),
      log_std_optimiser(action_dim, AdamSpec{spec.actor_learning_rate, 0.9, 0.999, 1e-8, 0.0}) {
  obs_norm.reset(obs_dim, spec.normalize_observations);
  Rng rng(seed, 0, 0, 0, RngStream::kPolicy);
  actor.initialise([&rng] { return rng.uniform(); }, 0.01f);
  critic.initialise([&rng] { return rng.uniform(); }, 1.0f);
}

double ppo_update_flops(const ActorCritic& m, int samples, int epochs) {
  const auto macs = [](const MlpSpec& spec) {
    double forward = 0, input_gradients = 0;
    for (std::size_t l = 1; l < spec.sizes.size(); ++l) {
      const double layer = static_cast<double>(spec.sizes[l]) * spec.sizes[l - 1];
      forward += layer;
      if (l > 1) input_gradients += layer;
    }
    return 2 * forward + input_gradients;  // forward, weight gradients, input gradients
  };
  return 2.0 * (macs(m.actor.spec()) + macs(m.critic.spec())) * samples * epochs;
}

}  // namespace usv::rl

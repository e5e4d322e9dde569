#include "support/training_shares.hpp"

#include "support/learner_throughput.hpp"
#include "usvrl/demos/demos.hpp"
#include "usvrl/ppo/trainer.hpp"

#include "usv/scenario.hpp"

#include <filesystem>
#include <vector>

namespace usv::bench {

TrainingShares measure_training_shares(const std::string& scenario_name,
                                       const std::string& profile_name, int worlds, int threads,
                                       int updates) {
  const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(scenario_name));
  const rl::LearnerProfile profile = rl::load_profile_file(rl::resolve_profile_path(profile_name));
  rl::TrainSpec spec = rl::train_spec_of(profile);
  spec.worlds = worlds;
  spec.threads = threads;
  spec.seed = 1;
  const long long per_update = static_cast<long long>(worlds) * profile.rollout_steps;
  spec.total_steps = per_update * (updates + 1);
  rl::DemoSet demos;
  if (profile.demos) {
    demos = rl::generate_expert_demos(scenario, 50, 1);
    spec.demos = &demos;
  }
  rl::Trainer trainer(scenario, spec);
  TrainingShares r;
  double first_wall = 0, last_wall = 0, flops = 0;
  rl::UpdateTimes sum;
  trainer.run([&](const rl::UpdateMetrics& m) {
    if (trainer.updates() == 1) {
      first_wall = m.wall_seconds;
      return;
    }
    last_wall = m.wall_seconds;
    sum.env_seconds += m.times.env_seconds;
    sum.inference_seconds += m.times.inference_seconds;
    sum.label_seconds += m.times.label_seconds;
    sum.update_seconds += m.times.update_seconds;
    flops += rl::ppo_update_flops(trainer.model(), static_cast<int>(per_update), m.ppo.epochs_run);
  });
  const double wall = last_wall - first_wall;
  r.scenario = scenario_name;
  r.profile = profile_name;
  r.worlds = worlds;
  r.threads = threads;
  r.rollout_steps = profile.rollout_steps;
  r.epochs = spec.ppo.epochs;
  r.minibatches = spec.ppo.minibatch_size > 0
                      ? static_cast<int>(std::max(1LL, per_update / spec.ppo.minibatch_size))
                      : spec.ppo.minibatches;
  r.updates = updates;
  r.demos = profile.demos.has_value();
  r.steps_per_s = static_cast<double>(per_update) * updates / wall;
  r.env_share = sum.env_seconds / wall;
  r.inference_share = sum.inference_seconds / wall;
  r.label_share = sum.label_seconds / wall;
  r.update_share = sum.update_seconds / wall;
  r.update_gflops = flops / sum.update_seconds / 1e9;
  r.gemm_ceiling_gflops = gemm_ceiling_gflops(threads);
  r.bf16_ceiling_gflops = bf16_ceiling_gflops(threads);
  // the rollout's forward passes of actor and critic: 2 FLOP per weight
  double rollout_flops = 0;
  for (const rl::Mlp<float>* net : {&trainer.model().actor, &trainer.model().critic}) {
    const std::vector<int>& sizes = net->spec().sizes;
    for (std::size_t l = 1; l < sizes.size(); ++l) rollout_flops += 2.0 * sizes[l - 1] * sizes[l];
  }
  r.flops_per_step = flops / (static_cast<double>(per_update) * updates) + rollout_flops;
  return r;
}

}  // namespace usv::bench

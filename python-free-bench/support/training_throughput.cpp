#include "support/training_throughput.hpp"

#include "usvrl/demos/demos.hpp"

#include "usv/error.hpp"

#include <chrono>

namespace usv::bench {

TrainingThroughput measure_training(const std::string& scenario_name, const std::string& algo,
                                    int threads, long long steps) {
  if (algo != "ppo" && algo != "ppo-demo") {
    throw InputError("training algo '" + algo + "': expected ppo or ppo-demo");
  }
  const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(scenario_name));
  rl::TrainSpec spec;
  spec.ppo = rl::modern_profile();
  spec.worlds = 30;
  spec.rollout_steps = 100;
  spec.total_steps = steps;
  spec.threads = threads;
  rl::DemoSet demos;
  if (algo == "ppo-demo") {
    demos = rl::generate_expert_demos(scenario, 50, 1);
    spec.demos = &demos;
    spec.demo_fraction = 0.25;
    spec.demo_mode = rl::DemoMode::kBc;
  }
  const auto t0 = std::chrono::steady_clock::now();
  rl::Trainer trainer(scenario, spec);
  trainer.run([](const rl::UpdateMetrics&) {});
  TrainingThroughput r;
  r.scenario = scenario_name;
  r.algo = algo;
  r.threads = threads;
  r.worlds = spec.worlds;
  r.steps = trainer.steps();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.steps_per_s = r.steps / r.seconds;
  return r;
}

}  // namespace usv::bench

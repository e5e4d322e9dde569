#pragma once
// End-to-end training throughput: environment steps per second of a whole Trainer (rollouts,
// returns, updates) on a scenario, with or without demonstrations.

#include "usvrl/ppo/trainer.hpp"

#include <string>

namespace usv::bench {

struct TrainingThroughput {
  std::string scenario, algo;
  int threads = 0, worlds = 0;
  long long steps = 0;
  double seconds = 0;
  double steps_per_s = 0;
};

/// Trains `steps` environment steps of the modern profile on `scenario` (30 worlds x 100 steps
/// per update); `algo` is "ppo" or "ppo-demo" (bc mode, 50 expert episodes, rho 0.25).
TrainingThroughput measure_training(const std::string& scenario, const std::string& algo,
                                    int threads, long long steps);

}  // namespace usv::bench

#pragma once
// Environment throughput measurement shared by `usv bench env` and bench_env.

#include "usv/env.hpp"

namespace usv::bench {

struct EnvThroughput {
  double steps_per_s = 0;  // median env-steps per second (one world, one action, everything)
  double best_steps_per_s = 0;
  double episodes_per_s = 0;  // episodes ended per second (resets)
};

/// Steps a BatchEnv of `scenario` with seeded random actions for at least `min_seconds` per
/// repeat after a warm-up; median and best over `repeats`.
EnvThroughput measure_env(const ScenarioSpec& scenario, const EnvConfig& config,
                          double min_seconds = 0.5, int repeats = 3);

/// The same with exactly `steps` steps per repeat (after 5 warm-up steps).
EnvThroughput measure_env_steps(const ScenarioSpec& scenario, const EnvConfig& config,
                                long long steps, int repeats = 1);

}  // namespace usv::bench

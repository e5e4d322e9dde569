#pragma once
// Dynamics throughput measurement shared by `usv bench dynamics` and bench_dynamics.

#include "usv/model.hpp"

#include <string>

namespace usv::bench {

struct DynamicsThroughput {
  int worlds = 0;
  int threads = 0;
  int level = 0;
  double world_steps_per_s = 0;  // median over repeats; one world-step = one action period
  double best_world_steps_per_s = 0;
  long long steps_per_repeat = 0;
  int repeats = 0;
};

/// Steps `worlds` worlds of `model` with seeded random actions for at least `min_seconds` per
/// repeat (after a warm-up) and reports the median and best rates over `repeats`.
DynamicsThroughput measure_dynamics(const Model& model, int level, int worlds, int threads,
                                    double min_seconds = 0.3, int repeats = 3);

/// One line naming the CPU model, core count and compiler, for benchmark records.
std::string machine_description();

}  // namespace usv::bench

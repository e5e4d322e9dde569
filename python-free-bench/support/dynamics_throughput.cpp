#include "support/dynamics_throughput.hpp"

#include "support/timed_repeats.hpp"

#include "usv/dynamics.hpp"
#include "usv/rng.hpp"
#include "usv/state.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

namespace usv::bench {

DynamicsThroughput measure_dynamics(const Model& model, int level, int worlds, int threads,
                                    double min_seconds, int repeats) {
  State state = make_state(worlds, 2025);
  for (int w = 0; w < worlds; ++w) {
    WorldStart start;
    start.u = 0.8f;
    start.push = 0.6f;
    reset_world(model, state, w, start);
  }
  // Seeded random actions, precomputed so that drawing them is not timed.
  constexpr int kActionSets = 8;
  std::vector<Real> actions(static_cast<std::size_t>(kActionSets) * worlds * 2);
  for (int a = 0; a < kActionSets; ++a) {
    for (int w = 0; w < worlds; ++w) {
      Rng rng(2025, static_cast<std::uint32_t>(w), 0, static_cast<std::uint32_t>(a),
              RngStream::kPolicy);
      actions[(static_cast<std::size_t>(a) * worlds + w) * 2] = static_cast<Real>(rng.uniform());
      actions[(static_cast<std::size_t>(a) * worlds + w) * 2 + 1] =
          static_cast<Real>(rng.uniform(-1.0, 1.0));
    }
  }
  long long step = 0;
  const auto run = [&](long long steps) {
    for (long long i = 0; i < steps; ++i, ++step) {
      const Real* set = actions.data() + static_cast<std::size_t>(step % kActionSets) * worlds * 2;
      step_dynamics(model, state, set, threads);
    }
  };
  const Repeats timed = timed_repeats(run, min_seconds, 0, repeats);
  const long long steps = timed.steps;
  std::vector<double> rates;
  for (const double seconds : timed.seconds) {
    rates.push_back(static_cast<double>(steps) * worlds / seconds);
  }
  std::sort(rates.begin(), rates.end());
  DynamicsThroughput result;
  result.worlds = worlds;
  result.threads = threads;
  result.level = level;
  result.world_steps_per_s = rates[rates.size() / 2];
  result.best_world_steps_per_s = rates.back();
  result.steps_per_repeat = steps;
  result.repeats = repeats;
  return result;
}

std::string machine_description() {
  std::string cpu = "unknown CPU";
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  return cpu + ", " + std::to_string(std::thread::hardware_concurrency()) + " hardware threads, " +
         "GCC " + __VERSION__;
}

}  // namespace usv::bench

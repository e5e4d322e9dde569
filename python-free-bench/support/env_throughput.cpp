#include "support/env_throughput.hpp"

#include "support/timed_repeats.hpp"
#include "usvrl/policy/traffic_pilots.hpp"

#include "usv/rng.hpp"

#include <algorithm>
#include <vector>

namespace usv::bench {

namespace {

EnvThroughput measure(const ScenarioSpec& scenario, const EnvConfig& config, double min_seconds,
                      long long fixed_steps, int repeats) {
  BatchEnv env(scenario, config);
  rl::attach_traffic_pilots(env, config.num_threads);
  const int worlds = config.num_worlds;
  // seeded random actions, precomputed so that drawing them is not timed
  constexpr int kActionSets = 8;
  std::vector<float> actions(static_cast<std::size_t>(kActionSets) * worlds * 2);
  for (int a = 0; a < kActionSets; ++a) {
    for (int w = 0; w < worlds; ++w) {
      Rng rng(config.seed, static_cast<std::uint32_t>(w), 0, static_cast<std::uint32_t>(a),
              RngStream::kPolicy);
      const std::size_t i = (static_cast<std::size_t>(a) * worlds + w) * 2;
      actions[i] = static_cast<float>(rng.uniform(0.3, 1.0));
      actions[i + 1] = static_cast<float>(rng.uniform(-1.0, 1.0));
    }
  }
  long long step = 0, episodes = 0;
  const auto run = [&](long long steps) {
    for (long long i = 0; i < steps; ++i, ++step) {
      env.step(actions.data() + static_cast<std::size_t>(step % kActionSets) * worlds * 2);
      for (int w = 0; w < worlds; ++w) episodes += env.terminated()[w] | env.truncated()[w];
    }
  };
  episodes = 0;
  const Repeats timed = timed_repeats(
      [&](long long steps) {
        episodes = 0;
        run(steps);
      },
      min_seconds, fixed_steps, repeats);
  std::vector<double> rates;
  double episode_rate = 0;
  for (const double seconds : timed.seconds) {
    rates.push_back(static_cast<double>(timed.steps) * worlds / seconds);
  }
  // episodes counts the last repeat
  episode_rate = episodes / timed.seconds.back();
  std::sort(rates.begin(), rates.end());
  return EnvThroughput{rates[rates.size() / 2], rates.back(), episode_rate};
}

}  // namespace

EnvThroughput measure_env(const ScenarioSpec& scenario, const EnvConfig& config, double min_seconds,
                          int repeats) {
  return measure(scenario, config, min_seconds, 0, repeats);
}

EnvThroughput measure_env_steps(const ScenarioSpec& scenario, const EnvConfig& config,
                                long long steps, int repeats) {
  return measure(scenario, config, 0, steps, repeats);
}

}  // namespace usv::bench

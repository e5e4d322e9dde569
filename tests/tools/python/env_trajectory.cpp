// The C++ side of the Python module's trajectory test (test_trajectory.py): steps a BatchEnv
// with seeded actions and writes everything a step returns, so Python can replay the same
// actions through usv.VectorEnv and compare bit for bit.
//   env_trajectory SCENARIO WORLDS SEED THREADS STEPS OUT
// OUT (little-endian): i32 worlds, obs_dim, steps; f32 obs[W x D] after reset(); per step:
// f32 actions[W x 2], obs[W x D], final_obs[W x D], reward[W], u8 terminated[W], truncated[W],
// f32 episode return[W], i32 episode length[W], u8 outcome[W]; then u64 hash_state.
#include "usv/env.hpp"
#include "usv/memory.hpp"
#include "usv/rng.hpp"
#include "usv/state.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>
#include <vector>

namespace {

template <class T>
void put(std::FILE* f, const T* data, std::size_t n) {
  if (std::fwrite(data, sizeof(T), n, f) != n) {
    std::perror("env_trajectory: write");
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 7) {
    std::fprintf(stderr, "usage: env_trajectory SCENARIO WORLDS SEED THREADS STEPS OUT\n");
    return 2;
  }
  usv::EnvConfig config;
  config.num_worlds = std::atoi(argv[2]);
  config.seed = std::strtoull(argv[3], nullptr, 10);
  config.num_threads = std::atoi(argv[4]);
  const int steps = std::atoi(argv[5]);
  usv::BatchEnv env(usv::load_scenario_file(usv::resolve_scenario_path(argv[1])), config);
  const int W = env.num_worlds(), D = env.obs_dim();
  std::FILE* f = std::fopen(argv[6], "wb");
  if (!f) {
    std::perror(argv[6]);
    return 1;
  }
  const std::int32_t header[3] = {W, D, steps};
  put(f, header, 3);
  const auto wd = static_cast<std::size_t>(W) * D;
  env.reset();  // as usv.VectorEnv.reset() and `usv eval` begin
  put(f, env.observations(), wd);
  std::vector<float> actions(2 * static_cast<std::size_t>(W));
  std::vector<float> returns(W);
  std::vector<std::int32_t> lengths(W);
  std::vector<std::uint8_t> outcomes(W);
  for (int t = 0; t < steps; ++t) {
    for (int w = 0; w < W; ++w) {
      usv::Rng rng(config.seed, static_cast<std::uint32_t>(w), 0, static_cast<std::uint32_t>(t),
                   usv::RngStream::kPolicy);
      actions[2 * w] = static_cast<float>(rng.uniform(0.2, 1.0));
      actions[2 * w + 1] = static_cast<float>(rng.uniform(-1.0, 1.0));
    }
    // refused actions (the world keeps its last command) travel through Python the same way
    if (t % 7 == 3) actions[2 * (t % W)] = std::numeric_limits<float>::quiet_NaN();
    env.step(actions.data());
    for (int w = 0; w < W; ++w) {
      const usv::EpisodeRecord& r = env.episode_records()[w];
      returns[w] = r.episode_return;
      lengths[w] = r.length;
      outcomes[w] = static_cast<std::uint8_t>(r.outcome);
    }
    put(f, actions.data(), actions.size());
    put(f, env.observations(), wd);
    put(f, env.final_observations(), wd);
    put(f, env.rewards(), W);
    put(f, env.terminated(), W);
    put(f, env.truncated(), W);
    put(f, returns.data(), W);
    put(f, lengths.data(), W);
    put(f, outcomes.data(), W);
  }
  const std::uint64_t hash = usv::hash_state(env.state());
  put(f, &hash, 1);
  return std::fclose(f) == 0 ? 0 : 1;
} catch (const std::bad_alloc&) {
  usv::report_out_of_memory("env_trajectory");
  return 1;
}

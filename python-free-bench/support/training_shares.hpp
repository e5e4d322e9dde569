#pragma once
// Training at scale, end to end (`usv bench train`): a short Trainer run of a profile on a
// scenario with its env steps per second and where the time of its updates went, beside the
// GEMM ceiling of the same threads measured in the same run (docs/benchmarks.md#training-at-scale).

#include "usvrl/ppo/profile_file.hpp"

#include <string>

namespace usv::bench {

struct TrainingShares {
  std::string scenario, profile;
  int worlds = 0, threads = 0, rollout_steps = 0, epochs = 0, minibatches = 0, updates = 0;
  bool demos = false;          // the profile's [demos] schedule ran with expert demonstrations
  double steps_per_s = 0;      // env steps of the timed updates over their wall time
  double env_share = 0;        // stepping the worlds
  double inference_share = 0;  // the rollout's actor and critic passes
  double label_share = 0;      // the expert's labels (docs/learner.md#expert-labels)
  double update_share = 0;     // returns, demonstrations and the PPO epochs
  double update_gflops = 0;    // of the update's forward and backward passes
  double gemm_ceiling_gflops = 0;
  double bf16_ceiling_gflops = 0;  // 0 without AVX-512 BF16 (learner_throughput.hpp)
  // [FLOP] per env step: the rollout's actor and critic passes and its share of the update
  double flops_per_step = 0;
  // The roofline: env-steps/s if the learner's FLOPs ran at each ceiling and nothing else took time
  double roofline_steps_per_s() const { return gemm_ceiling_gflops * 1e9 / flops_per_step; }
  double bf16_roofline_steps_per_s() const { return bf16_ceiling_gflops * 1e9 / flops_per_step; }
};

/// Trains `updates` + 1 updates of `profile` on `scenario` with `worlds` worlds and `threads`
/// threads (seed 1), and times the last `updates` (the first warms caches and buffers). A
/// profile with [demos] trains in its demo mode on 50 expert episodes, generated untimed.
TrainingShares measure_training_shares(const std::string& scenario, const std::string& profile,
                                       int worlds, int threads, int updates);

}  // namespace usv::bench

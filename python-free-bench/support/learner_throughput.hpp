#pragma once
// Learner throughput: one PPO update on phase-2-sized data, beside the GEMM ceiling of the same
// machine and threads measured in the same run.

#include <string>

namespace usv::bench {

struct LearnerThroughput {
  std::string profile;
  int threads = 0;
  int samples = 0;
  int epochs = 0;
  double update_s = 0;             // one update (median of repeats)
  double gflops = 0;               // of the update's forward and backward passes
  double gemm_ceiling_gflops = 0;  // Eigen float GEMM 512 x 512 x 3000 on the same threads
  double bf16_ceiling_gflops = 0;  // the bf16 kernel's of the same shape; 0 without AVX-512 BF16
  double samples_per_s = 0;        // samples x epochs / update_s
};

/// Eigen float GEMM 512 x 512 x 3000 on `threads` threads, in GFLOP/s: what the learner's
/// products could reach (leaves Eigen single-threaded, the learner's setting).
double gemm_ceiling_gflops(int threads);

/// The same product by the bf16 kernel (support/bf16_gemm.hpp: bf16 inputs, float32 sums), its
/// columns split over `threads` threads, packing untimed; 0 where the CPU lacks AVX-512 BF16.
double bf16_ceiling_gflops(int threads);

/// `profile` is "paper" (80 full-batch epochs) or "modern" (10 epochs x 32 minibatches).
LearnerThroughput measure_learner(const std::string& profile, int threads, int samples,
                                  int repeats = 1);

}  // namespace usv::bench

#pragma once
// The learner's GEMMs (rl/include/usvrl/nn/mlp.hpp) and their timing for bench_gemm: per layer,
// forward W * X, weight gradient delta * X^T (accumulated, +=) and input gradient W^T * delta
// (layers above the first only, as Mlp::backward), on Eigen, a dlopen'd cblas_sgemm, a library's
// cblas_sbgemm and the AVX-512 BF16 kernel of bf16_gemm.hpp, all column-major.

#include "support/cblas_library.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace usv::bench {

enum class GemmProduct { kForward, kWeightGradient, kInputGradient };

struct GemmShape {
  std::string network;  // "actor" or "critic"
  int layer = 0;
  GemmProduct product = GemmProduct::kForward;
  int m = 0, n = 0, k = 0;  // C[m x n] = op(A)[m x k] * op(B)[k x n]
  int samples = 0;          // the batch (columns of X)
  double flops() const { return 2.0 * m * n * k; }
};

const char* product_name(GemmProduct product);  // "fwd", "wgrad", "igrad"

/// Every product of forward and backward of an MLP of `sizes` over `samples` columns.
std::vector<GemmShape> mlp_shapes(const std::string& network, const std::vector<int>& sizes,
                                  int samples);

/// The operands of one shape in the learner's storage: A, B as stored (W, X, delta) and C.
struct GemmOperands {
  explicit GemmOperands(const GemmShape& shape);  // uniform [-1, 1], fixed seed
  GemmShape shape;
  bool trans_a = false, trans_b = false, accumulate = false;
  Eigen::MatrixXf a, b, c;
};

/// One product on Eigen float with the learner's expressions and Eigen's current thread count.
void eigen_gemm(GemmOperands& x);
/// The same product through a cblas_sgemm.
void cblas_gemm(CblasSgemm sgemm, GemmOperands& x);

/// max |C - reference| / max |reference| of one product from a zeroed C; `run` computes it.
template <class Run>
double max_relative_error(GemmOperands& x, const Eigen::MatrixXf& reference, Run&& run) {
  x.c.setZero();
  run(x);
  return (x.c - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

/// Seconds per call of `run()`: after one warm-up call, calls timed one by one for about
/// `seconds`, their lower quartile (on a shared machine the preempted calls fill the top).
double seconds_per_call(const std::function<void()>& run, double seconds);

/// The bf16 kernel on one shape: packing (conversion to bf16) and the kernel, timed apart.
struct Bf16Timing {
  double convert_s = 0, kernel_s = 0;  // per call
  double max_relative_error = 0;
};
Bf16Timing time_bf16_kernel(GemmOperands& x, const Eigen::MatrixXf& reference, double seconds);
/// cblas_sbgemm on one shape, the conversion of both inputs included in convert_s.
Bf16Timing time_sbgemm(CblasSbgemm sbgemm, GemmOperands& x, const Eigen::MatrixXf& reference,
                       double seconds);

}  // namespace usv::bench

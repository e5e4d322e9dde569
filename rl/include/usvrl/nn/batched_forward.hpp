#pragma once
/// @file batched_forward.hpp
/// Inference over thousands of columns (one per world) on several threads: the columns go
/// through the network in fixed blocks of kColumns (the last one also takes the remainder), each
/// block on one thread, so every column's result is the same for any thread count; with Eigen
/// single-threaded it is bitwise forward()'s (Mlp::infer runs the same products).

#include "usvrl/nn/mlp.hpp"

#include <Eigen/Dense>
#include <omp.h>

#include <algorithm>
#include <vector>

namespace usv::rl {

class BatchedForward {
 public:
  static constexpr int kColumns = 256;  // columns per block: wide enough for GEMM efficiency

  /// output = net(input), [outputs x input.cols()], on `threads` threads.
  template <class Input>
  void run(const Mlp<float>& net, const Input& input, Eigen::MatrixXf& output, int threads) {
    const int n = static_cast<int>(input.cols());
    output.resize(net.outputs(), n);
    // the remainder joins the last block: a block of one column would take Eigen's
    // matrix-vector path, whose sums run in another order than the matrix product's
    const int blocks = std::max(1, n / kColumns);
    const int team = std::max(1, std::min(threads, blocks));
    if (static_cast<int>(workspaces_.size()) < team) workspaces_.resize(team);
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
    for (int b = 0; b < blocks; ++b) {
      Workspace& w = workspaces_[omp_get_thread_num()];
      const int first = b * kColumns, width = b + 1 < blocks ? kColumns : n - first;
      net.infer(input.middleCols(first, width), w.output, w.scratch);
      output.middleCols(first, width) = w.output;
    }
  }

 private:
  struct Workspace {
    Eigen::MatrixXf output, scratch[2];
  };
  std::vector<Workspace> workspaces_;
};

}  // namespace usv::rl

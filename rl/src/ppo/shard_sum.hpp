#pragma once
// The sum over shards of a minibatch's gradients and loss sums (ppo_update.cpp): this rank's
// subtree, then the ranks' subtrees added in the same tree (usvrl/dist/tree_sum.hpp), in buffers
// kept from minibatch to minibatch. Across ranks it is a reduce-scatter and an allgather done by
// hand: rank q receives every rank's q-th slice of the gradient (MPI_Alltoall), adds the slices
// in the tree order and gathers the summed slices back (MPI_Allgather), 2 (R - 1) / R gradient
// sizes per rank as a ring allreduce moves, but with a summation order that is ours. Two ranks
// gather whole partials instead: the same bytes in one collective. Ranks that all run on one
// machine skip the transport: each writes its partial into a shared window and adds every
// rank's block in place (usvrl/dist/shared_blocks.hpp). Every way, every gradient entry is the
// same tree sum, so the bits do not depend on R.

#include "usvrl/dist/shared_blocks.hpp"
#include "usvrl/ppo/ppo.hpp"

#include <array>
#include <memory>
#include <vector>

namespace usv::rl {

/// A node's share of one minibatch: gradients [actor | critic | log_std] and the term sums.
struct Partial {
  Vector gradients;
  std::array<double, 5> sums{};  // policy_loss, kl, clipped, value_error, demo_nll
  double max_ratio_error = 0;    // a max over shards, not a sum
};

class ShardSum {
 public:
  /// `local` shards of placement's, each partial of `floats` gradient entries.
  ShardSum(const ShardPlacement& placement, int local, Eigen::Index floats);
  /// Local shard j's partial, to be filled before sum().
  Partial& leaf(int j) { return leaves_[j]; }
  /// The sum over all shards, the same on every rank.
  const Partial& sum();

 private:
  ShardPlacement placement_;
  int local_;
  std::vector<Partial> leaves_, scratch_;
  Partial mine_, total_;
  using Sums = std::array<double, 6>;  // Partial's sums and max_ratio_error
  static constexpr Eigen::Index kSumFloats = sizeof(Sums) / sizeof(float);
  bool gather_ = false;
  Eigen::Index slice_ = 0;  // gradient entries per rank's slice (the last one zero-padded)
  Eigen::Index block_ = 0;  // floats per message block: a slice, then the sums' bytes
  std::vector<float> send_, received_;
  std::vector<Vector> slices_, slice_scratch_;  // every rank's partial of this rank's slice
  Vector slice_total_, gathered_;
  std::vector<Sums> rank_sums_, sums_scratch_;  // of every rank
  // one machine: the ranks' partials in shared memory, two alternating copies
  std::unique_ptr<dist::SharedBlocks> shared_;
  int exchange_ = 0;  // exchanges so far: the copy in use is exchange_ % 2
  std::vector<Vector> rank_scratch_;
  const Partial& sum_shared();
  // total_'s loss sums from rank_sums_, in the tree over ranks
  void combine_rank_sums();
  // node [lo, hi) of the tree over ranks' blocks of this exchange into `out`
  void add_rank_blocks(int lo, int hi, std::size_t level, Vector& out);
};

}  // namespace usv::rl

#pragma once
// The sum over shards of a minibatch's gradients and loss sums (ppo_update.cpp): this rank's
// subtree, then every rank's subtree gathered and added in the same tree
// (usvrl/dist/tree_sum.hpp), in buffers kept from minibatch to minibatch.

#include "usvrl/ppo/ppo.hpp"

#include <array>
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
  std::vector<Partial> leaves_, ranks_, scratch_;
  Partial mine_, total_;
  std::vector<char> send_, received_;
};

}  // namespace usv::rl

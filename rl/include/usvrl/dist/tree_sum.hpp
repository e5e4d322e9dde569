#pragma once
/// @file tree_sum.hpp
/// The fixed order in which per-shard partial sums are added (docs/distributed.md): a binary tree
/// over shards [0, S) whose node [lo, hi) splits at lo + p, p the largest power of two below
/// hi - lo. Every aligned block of 2^k shards is then a node, so a rank owning such a block adds
/// its own subtree, the ranks exchange one partial each, and every rank adds those partials in the
/// same tree: the sum is bitwise the same for R = 1 and for any R whose S / R is a power of two.

#include <stdexcept>
#include <string>

namespace usv::rl::dist {

/// Where node [lo, hi) (hi - lo >= 2) splits.
inline int tree_split(int lo, int hi) {
  int p = 1;
  while (2 * p < hi - lo) p *= 2;
  return lo + p;
}

/// Sum of shards [lo, hi) in the tree. `known(lo, hi)` returns a pointer to node [lo, hi)'s
/// value when the caller already holds it (a shard's own partial, or a rank's subtree), else
/// null; `add(a, b)` does a += b. Shards [lo, hi) must be covered by known nodes.
template <class Value, class Known, class Add>
Value tree_sum(int lo, int hi, const Known& known, const Add& add) {
  if (const Value* v = known(lo, hi)) return *v;
  if (hi - lo < 2) throw std::logic_error("tree_sum: shard " + std::to_string(lo) + " missing");
  const int mid = tree_split(lo, hi);
  Value sum = tree_sum<Value>(lo, mid, known, add);
  add(sum, tree_sum<Value>(mid, hi, known, add));
  return sum;
}

/// Empty when `ranks` processes can share `shards` shards with bitwise the same sums as one
/// process; else why not.
inline std::string shard_layout_error(int shards, int ranks) {
  if (shards < 1) return "shards must be at least 1";
  if (shards % ranks != 0) {
    return std::to_string(ranks) + " ranks cannot share " + std::to_string(shards) +
           " shards equally (the rank count must divide the PPO profile's shards)";
  }
  const int block = shards / ranks;
  if (ranks > 1 && (block & (block - 1)) != 0) {
    return "shards / ranks = " + std::to_string(block) +
           " is not a power of two, so a rank's shards are not one subtree of the fixed summation "
           "order (docs/distributed.md)";
  }
  return {};
}

}  // namespace usv::rl::dist

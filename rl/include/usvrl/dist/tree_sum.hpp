#pragma once
/// @file tree_sum.hpp
/// The fixed order in which per-shard partial sums are added (docs/distributed.md): a binary tree
/// over shards [0, S) whose node [lo, hi) splits at lo + p, p the largest power of two below
/// hi - lo. Every aligned block of 2^k shards is then a node, so a rank owning such a block adds
/// its own subtree, the ranks exchange one partial each, and every rank adds those partials in the
/// same tree: the sum is bitwise the same for R = 1 and for any R whose S / R is a power of two.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace usv::rl::dist {

/// Where node [lo, hi) (hi - lo >= 2) splits.
inline int tree_split(int lo, int hi) {
  int p = 1;
  while (2 * p < hi - lo) p *= 2;
  return lo + p;
}

/// Sum of shards [lo, hi) in the tree into `out`. `known(lo, hi)` returns a pointer to node
/// [lo, hi)'s value when the caller already holds it (a shard's own partial, or a rank's subtree),
/// else null; `add(a, b)` does a += b. Shards [lo, hi) must be covered by known nodes. `scratch`
/// holds one value per tree level below [lo, hi) (tree_depth), reused from call to call so that
/// large values are not reallocated.
template <class Value, class Known, class Add>
void tree_sum(int lo, int hi, const Known& known, const Add& add, std::vector<Value>& scratch,
              Value& out, std::size_t level = 0) {
  if (const Value* v = known(lo, hi)) {
    out = *v;
    return;
  }
  if (hi - lo < 2) throw std::logic_error("tree_sum: shard " + std::to_string(lo) + " missing");
  if (level >= scratch.size()) throw std::logic_error("tree_sum: scratch shallower than the tree");
  const int mid = tree_split(lo, hi);
  tree_sum(lo, mid, known, add, scratch, out, level + 1);
  tree_sum(mid, hi, known, add, scratch, scratch[level], level + 1);
  add(out, scratch[level]);
}

/// Levels of the tree over `shards` shards: the scratch size tree_sum needs.
inline std::size_t tree_depth(int shards) {
  std::size_t depth = 0;
  while ((1 << depth) < shards) ++depth;
  return depth + 1;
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

// Sums over shards in the fixed tree (shard_sum.hpp).
#include "shard_sum.hpp"

#include "usvrl/dist/tree_sum.hpp"

#include <algorithm>
#include <cstring>

namespace usv::rl {
namespace {

void add(Partial& a, const Partial& b) {
  a.gradients += b.gradients;
  for (std::size_t i = 0; i < a.sums.size(); ++i) a.sums[i] += b.sums[i];
  a.max_ratio_error = std::max(a.max_ratio_error, b.max_ratio_error);
}

constexpr std::size_t kDoubles = 6;  // the sums and the max

}  // namespace

ShardSum::ShardSum(const ShardPlacement& placement, int local, Eigen::Index floats)
    : placement_(placement), local_(local) {
  const auto sized = [floats] {
    Partial p;
    p.gradients = Vector::Zero(floats);
    return p;
  };
  leaves_.assign(static_cast<std::size_t>(local), sized());
  scratch_.assign(dist::tree_depth(placement.total), sized());
  mine_ = sized();
  total_ = sized();
  const int ranks = placement.comm != nullptr ? placement.comm->size() : 1;
  if (ranks > 1) {
    ranks_.assign(static_cast<std::size_t>(ranks), sized());
    const std::size_t bytes = static_cast<std::size_t>(floats) * sizeof(float) +
                              kDoubles * sizeof(double);
    send_.resize(bytes);
    received_.resize(bytes * ranks);
  }
}

const Partial& ShardSum::sum() {
  const int first = placement_.first;
  const auto own = [&](int lo, int hi) -> const Partial* {
    return hi == lo + 1 && lo >= first && lo < first + local_ ? &leaves_[lo - first] : nullptr;
  };
  if (ranks_.empty()) {
    dist::tree_sum(first, first + local_, own, add, scratch_, total_);
    return total_;
  }
  dist::tree_sum(first, first + local_, own, add, scratch_, mine_);
  const std::size_t floats = static_cast<std::size_t>(mine_.gradients.size()) * sizeof(float);
  const std::size_t bytes = send_.size();
  std::memcpy(send_.data(), mine_.gradients.data(), floats);
  std::memcpy(send_.data() + floats, mine_.sums.data(), 5 * sizeof(double));
  std::memcpy(send_.data() + floats + 5 * sizeof(double), &mine_.max_ratio_error, sizeof(double));
  placement_.comm->allgather_bytes(send_.data(), bytes, received_.data());
  for (std::size_t r = 0; r < ranks_.size(); ++r) {
    const char* at = received_.data() + r * bytes;
    std::memcpy(ranks_[r].gradients.data(), at, floats);
    std::memcpy(ranks_[r].sums.data(), at + floats, 5 * sizeof(double));
    std::memcpy(&ranks_[r].max_ratio_error, at + floats + 5 * sizeof(double), sizeof(double));
  }
  const auto block = [&](int lo, int hi) -> const Partial* {
    return hi - lo == local_ && lo % local_ == 0 ? &ranks_[lo / local_] : nullptr;
  };
  dist::tree_sum(0, placement_.total, block, add, scratch_, total_);
  return total_;
}

}  // namespace usv::rl

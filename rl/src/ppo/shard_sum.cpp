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
    slice_ = (floats + ranks - 1) / ranks;
    slices_.assign(static_cast<std::size_t>(ranks), Vector::Zero(slice_));
    slice_scratch_.assign(dist::tree_depth(placement.total), Vector::Zero(slice_));
    padded_ = Vector::Zero(slice_ * ranks);
    gathered_ = Vector::Zero(slice_ * ranks);
    received_ = Vector::Zero(slice_ * ranks);
    slice_total_ = Vector::Zero(slice_);
    rank_sums_.resize(static_cast<std::size_t>(ranks));
    sums_scratch_.resize(dist::tree_depth(placement.total));
  }
}

const Partial& ShardSum::sum() {
  const int first = placement_.first;
  const auto own = [&](int lo, int hi) -> const Partial* {
    return hi == lo + 1 && lo >= first && lo < first + local_ ? &leaves_[lo - first] : nullptr;
  };
  if (slices_.empty()) {
    dist::tree_sum(first, first + local_, own, add, scratch_, total_);
    return total_;
  }
  dist::tree_sum(first, first + local_, own, add, scratch_, mine_);
  const dist::Communicator& comm = *placement_.comm;
  const Eigen::Index floats = mine_.gradients.size();
  // a rank's shards are the aligned block [r local, (r + 1) local): a node of the tree
  const auto block = [this](int lo, int hi) { return hi - lo == local_ && lo % local_ == 0; };
  padded_.head(floats) = mine_.gradients;
  comm.alltoall_bytes(padded_.data(), static_cast<std::size_t>(slice_) * sizeof(float),
                      received_.data());
  for (std::size_t r = 0; r < slices_.size(); ++r) {
    slices_[r] = received_.segment(static_cast<Eigen::Index>(r) * slice_, slice_);
  }
  const auto add_vector = [](Vector& a, const Vector& b) { a += b; };
  dist::tree_sum(
      0, placement_.total,
      [&](int lo, int hi) -> const Vector* { return block(lo, hi) ? &slices_[lo / local_] : nullptr; },
      add_vector, slice_scratch_, slice_total_);
  comm.allgather(slice_total_.data(), static_cast<std::size_t>(slice_), gathered_.data());
  total_.gradients = gathered_.head(floats);
  // the loss sums (and the ratio's max) of every rank, added in the same tree on every rank
  std::array<double, kDoubles> own_sums{};
  std::copy(mine_.sums.begin(), mine_.sums.end(), own_sums.begin());
  own_sums[5] = mine_.max_ratio_error;
  comm.allgather(&own_sums, 1, rank_sums_.data());
  const auto add_sums = [](std::array<double, kDoubles>& a, const std::array<double, kDoubles>& b) {
    for (std::size_t i = 0; i + 1 < kDoubles; ++i) a[i] += b[i];
    a[5] = std::max(a[5], b[5]);
  };
  std::array<double, kDoubles> sums{};
  dist::tree_sum(
      0, placement_.total,
      [&](int lo, int hi) -> const std::array<double, kDoubles>* {
        return block(lo, hi) ? &rank_sums_[lo / local_] : nullptr;
      },
      add_sums, sums_scratch_, sums);
  std::copy(sums.begin(), sums.begin() + 5, total_.sums.begin());
  total_.max_ratio_error = sums[5];
  return total_;
}

}  // namespace usv::rl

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
    // two ranks: gathering whole partials moves as many bytes as the reduce-scatter, in one
    // collective instead of two
    gather_ = ranks == 2;
    slice_ = gather_ ? floats : (floats + ranks - 1) / ranks;
    block_ = slice_ + kSumFloats;
    send_.assign(static_cast<std::size_t>(gather_ ? block_ : block_ * ranks), 0.0f);
    received_.assign(static_cast<std::size_t>(block_ * ranks), 0.0f);
    gathered_ = Vector::Zero(slice_ * ranks);
    slices_.assign(static_cast<std::size_t>(ranks), Vector::Zero(slice_));
    slice_scratch_.assign(dist::tree_depth(placement.total), Vector::Zero(slice_));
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
  const std::size_t ranks = slices_.size();
  // the loss sums and the ratio's max ride along every block as raw bytes
  Sums own_sums{};
  std::copy(mine_.sums.begin(), mine_.sums.end(), own_sums.begin());
  own_sums[5] = mine_.max_ratio_error;
  if (gather_) {
    std::copy(mine_.gradients.data(), mine_.gradients.data() + floats, send_.data());
    std::memcpy(send_.data() + slice_, own_sums.data(), sizeof(Sums));
    comm.allgather(send_.data(), send_.size(), received_.data());
  } else {
    // block q: this rank's partial of slice q (the last slice zero-padded), then the sums
    for (std::size_t q = 0; q < ranks; ++q) {
      float* at = send_.data() + q * block_;
      const Eigen::Index begin = static_cast<Eigen::Index>(q) * slice_;
      const Eigen::Index count = std::clamp<Eigen::Index>(floats - begin, 0, slice_);
      std::fill(at, at + slice_, 0.0f);
      std::copy(mine_.gradients.data() + begin, mine_.gradients.data() + begin + count, at);
      std::memcpy(at + slice_, own_sums.data(), sizeof(Sums));
    }
    comm.alltoall_bytes(send_.data(), static_cast<std::size_t>(block_) * sizeof(float),
                        received_.data());
  }
  for (std::size_t r = 0; r < ranks; ++r) {
    const float* at = received_.data() + r * block_;
    slices_[r] = Eigen::Map<const Vector>(at, slice_);
    std::memcpy(rank_sums_[r].data(), at + slice_, sizeof(Sums));
  }
  // a rank's shards are the aligned block [r local, (r + 1) local): a node of the tree
  const auto rank_of = [this](int lo, int hi) {
    return hi - lo == local_ && lo % local_ == 0 ? lo / local_ : -1;
  };
  const auto add_vector = [](Vector& a, const Vector& b) { a += b; };
  dist::tree_sum(
      0, placement_.total,
      [&](int lo, int hi) -> const Vector* {
        const int r = rank_of(lo, hi);
        return r >= 0 ? &slices_[r] : nullptr;
      },
      add_vector, slice_scratch_, slice_total_);
  if (gather_) {
    total_.gradients = slice_total_;
  } else {
    comm.allgather(slice_total_.data(), static_cast<std::size_t>(slice_), gathered_.data());
    total_.gradients = gathered_.head(floats);
  }
  const auto add_sums = [](Sums& a, const Sums& b) {
    for (std::size_t i = 0; i + 1 < a.size(); ++i) a[i] += b[i];
    a[5] = std::max(a[5], b[5]);
  };
  Sums sums{};
  dist::tree_sum(
      0, placement_.total,
      [&](int lo, int hi) -> const Sums* {
        const int r = rank_of(lo, hi);
        return r >= 0 ? &rank_sums_[r] : nullptr;
      },
      add_sums, sums_scratch_, sums);
  std::copy(sums.begin(), sums.begin() + 5, total_.sums.begin());
  total_.max_ratio_error = sums[5];
  return total_;
}

}  // namespace usv::rl

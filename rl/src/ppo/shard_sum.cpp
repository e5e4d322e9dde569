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
    shared_ = dist::make_shared_blocks(
        *placement.comm, static_cast<std::size_t>(floats + kSumFloats) * sizeof(float), 2);
  }
  if (ranks > 1) {
    rank_sums_.resize(static_cast<std::size_t>(ranks));
    sums_scratch_.resize(dist::tree_depth(placement.total));
  }
  if (shared_) {
    rank_scratch_.assign(dist::tree_depth(placement.total), Vector::Zero(floats));
  } else if (ranks > 1) {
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
  }
}

const Partial& ShardSum::sum() {
  const int first = placement_.first;
  const auto own = [&](int lo, int hi) -> const Partial* {
    return hi == lo + 1 && lo >= first && lo < first + local_ ? &leaves_[lo - first] : nullptr;
  };
  if (shared_) return sum_shared();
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
  combine_rank_sums();
  return total_;
}

void ShardSum::combine_rank_sums() {
  const auto add_sums = [](Sums& a, const Sums& b) {
    for (std::size_t i = 0; i + 1 < a.size(); ++i) a[i] += b[i];
    a[5] = std::max(a[5], b[5]);
  };
  Sums sums{};
  dist::tree_sum(
      0, placement_.total,
      [&](int lo, int hi) -> const Sums* {
        const bool rank_node = hi - lo == local_ && lo % local_ == 0;
        return rank_node ? &rank_sums_[lo / local_] : nullptr;
      },
      add_sums, sums_scratch_, sums);
  std::copy(sums.begin(), sums.begin() + 5, total_.sums.begin());
  total_.max_ratio_error = sums[5];
}

const Partial& ShardSum::sum_shared() {
  const int first = placement_.first;
  const auto own = [&](int lo, int hi) -> const Partial* {
    return hi == lo + 1 && lo >= first && lo < first + local_ ? &leaves_[lo - first] : nullptr;
  };
  const Partial& subtree = local_ == 1 ? leaves_[0] : mine_;
  if (local_ > 1) dist::tree_sum(first, first + local_, own, add, scratch_, mine_);
  const Eigen::Index floats = subtree.gradients.size();
  const int copy = exchange_++ % 2;
  float* block = reinterpret_cast<float*>(shared_->mine(copy));
  Eigen::Map<Vector>(block, floats) = subtree.gradients;
  Sums own_sums{};
  std::copy(subtree.sums.begin(), subtree.sums.end(), own_sums.begin());
  own_sums[5] = subtree.max_ratio_error;
  std::memcpy(block + floats, own_sums.data(), sizeof(Sums));
  shared_->publish();
  add_rank_blocks(0, placement_.total, 0, total_.gradients);
  // the sums in the same tree, as in sum()
  const int ranks = placement_.comm->size();
  for (int r = 0; r < ranks; ++r) {
    const float* at = reinterpret_cast<const float*>(shared_->of(r, copy));
    std::memcpy(rank_sums_[r].data(), at + floats, sizeof(Sums));
  }
  combine_rank_sums();
  return total_;
}

void ShardSum::add_rank_blocks(int lo, int hi, std::size_t level, Vector& out) {
  const Eigen::Index floats = out.size();
  const int copy = (exchange_ - 1) % 2;
  const auto block = [&](int a, int b) -> const float* {
    const bool rank_node = b - a == local_ && a % local_ == 0;
    return rank_node ? reinterpret_cast<const float*>(shared_->of(a / local_, copy)) : nullptr;
  };
  if (const float* v = block(lo, hi)) {
    out = Eigen::Map<const Vector>(v, floats);
    return;
  }
  // a += b element by element, read straight from the other rank's block: the same bits as
  // tree_sum over copies of the blocks
  const int mid = dist::tree_split(lo, hi);
  add_rank_blocks(lo, mid, level + 1, out);
  if (const float* v = block(mid, hi)) {
    out += Eigen::Map<const Vector>(v, floats);
  } else {
    add_rank_blocks(mid, hi, level + 1, rank_scratch_[level]);
    out += rank_scratch_[level];
  }
}

}  // namespace usv::rl

#pragma once
// Durations of one stage of the node, counted in 1 µs bins up to 20 ms (the rest in one
// overflow bin with the maximum kept), so quantiles cost no allocation in the callback.

#include <algorithm>
#include <array>
#include <cstdint>

namespace usv::ros_node {

class LatencyHistogram {
 public:
  static constexpr int kBins = 20000;  // [µs]

  void add(double microseconds) {
    const double us = std::max(0.0, microseconds);
    const int bin = us >= kBins ? kBins : static_cast<int>(us);
    ++counts_[static_cast<std::size_t>(bin)];
    ++total_;
    max_ = std::max(max_, us);
  }
  std::int64_t count() const { return total_; }
  double max() const { return max_; }
  /// The q-quantile [µs] (a bin's upper edge; the maximum past the last bin), 0 when empty.
  double quantile(double q) const {
    if (total_ == 0) return 0;
    const auto rank = static_cast<std::int64_t>(q * static_cast<double>(total_ - 1));
    std::int64_t seen = 0;
    for (int bin = 0; bin < kBins; ++bin) {
      seen += counts_[static_cast<std::size_t>(bin)];
      if (seen > rank) return bin + 1.0;
    }
    return max_;
  }

 private:
  std::array<std::int64_t, kBins + 1> counts_{};
  std::int64_t total_ = 0;
  double max_ = 0;
};

}  // namespace usv::ros_node

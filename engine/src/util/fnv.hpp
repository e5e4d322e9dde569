#pragma once
// FNV-1a over raw bytes: the state hashes of the determinism tests.

#include <cstddef>
#include <cstdint>

namespace usv::detail {

inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

inline void fnv1a(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

}  // namespace usv::detail

#pragma once
/// @file fnv.hpp
/// FNV-1a, 64 bits (G. Fowler, L. C. Noll, K.-P. Vo; IETF draft-eastlake-fnv): the checksum
/// that ends every binary file the project writes (policies, checkpoints, demonstrations) and
/// the hash of the determinism tests. One definition for the engine, rl, libusvpolicy and the
/// tests.

#include <cstddef>
#include <cstdint>

namespace usv {

/// The starting value. Not the published offset basis 14695981039346656037: this one lost its
/// last digit when the first file format was written, and every file since carries checksums
/// from it, so it stays (docs/policy-format.md#checksum).
inline constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;
inline constexpr std::uint64_t kFnvPrime = 1099511628211ull;

/// Continues the hash `h` over `bytes` bytes at `data`.
inline void fnv1a_add(std::uint64_t& h, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= kFnvPrime;
  }
}

/// The hash of `bytes` bytes at `data`.
inline std::uint64_t fnv1a(const void* data, std::size_t bytes) {
  std::uint64_t h = kFnvOffset;
  fnv1a_add(h, data, bytes);
  return h;
}

}  // namespace usv

#pragma once
// A bf16 GEMM with float32 accumulation on AVX-512 BF16 (vdpbf16ps), for bench_gemm: float
// inputs are rounded to bf16 (round to nearest even) while packing, so float32 master weights
// stay as they are. bf16_gemm.cpp is compiled with -mavx512bf16 -mavx512f; call nothing here
// unless bf16_gemm_supported() is true. The interface is raw pointers only, so no inline function
// of a shared header is instantiated with AVX-512 code in that translation unit.
//
// Layout (column-major, as Eigen and cblas ColMajor): C[m x n] = op(A)[m x k] * op(B)[k x n],
// op(X) = X or X^T. A is packed into panels of 32 rows, B into panels of 12 columns; each packed
// element is a 32-bit pair (k even in the low half, k odd in the high half), k padded to even.

#include <cstddef>
#include <cstdint>

namespace usv::bench {

/// True when the CPU executes what bf16_gemm.cpp was compiled for (inline: bf16_gemm.cpp never
/// calls it, so no AVX-512 copy of it exists).
inline bool bf16_gemm_supported() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512bf16");
}

/// 32-bit words the packed A (m x k) and packed B (k x n) need.
std::size_t bf16_packed_a_words(int m, int k);
std::size_t bf16_packed_b_words(int k, int n);

/// Rounds op(A) to bf16 into `packed` (bf16_packed_a_words(m, k) words). `transposed`: A is
/// stored as [k x m] with leading dimension lda and op(A) = A^T.
void bf16_pack_a(const float* a, int lda, bool transposed, int m, int k, std::uint32_t* packed);
/// The same for op(B) [k x n]; `transposed`: B is stored as [n x k].
void bf16_pack_b(const float* b, int ldb, bool transposed, int k, int n, std::uint32_t* packed);

/// C = packed A * packed B (accumulate = false) or C += it (accumulate = true); C is [m x n] with
/// leading dimension ldc. One thread.
void bf16_gemm_packed(const std::uint32_t* packed_a, const std::uint32_t* packed_b, int m, int n,
                      int k, float* c, int ldc, bool accumulate);

/// Rounds `count` floats to bf16 in the same order (the input of a library's cblas_sbgemm).
void bf16_convert(const float* from, std::uint16_t* to, std::size_t count);

}  // namespace usv::bench

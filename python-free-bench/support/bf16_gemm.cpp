// Compiled with -mavx512bf16 -mavx512f -mavx512bw (python-free-bench/CMakeLists.txt): runs only
// where bf16_gemm_supported(). A GotoBLAS-style loop nest over one 32 x 12 register tile: 24
// float32 accumulators, each vdpbf16ps adding two k terms of 16 rows (Intel SDM, VDPBF16PS).
#include "support/bf16_gemm.hpp"

#include <immintrin.h>

namespace usv::bench {
namespace {

constexpr int kMr = 32;        // rows of a packed A panel: two zmm of 16 floats
constexpr int kNr = 12;        // columns of a packed B panel: 2 x 12 = 24 accumulators
constexpr int kKcPairs = 256;  // k pairs per block: a 32 KB A slice stays in L1
constexpr int kNcPanels = 20;  // B panels per block: 240 columns x 256 pairs = 240 KB in L2

int pairs(int k) { return (k + 1) / 2; }
int panels(int extent, int width) { return (extent + width - 1) / width; }
// not std::min: no inline template of a shared header gets an AVX-512 copy here (bf16_gemm.hpp)
int min_int(int a, int b) { return a < b ? a : b; }
__mmask16 first_lanes(int count) {
  return static_cast<__mmask16>(count >= 16 ? 0xFFFF : (1u << (count > 0 ? count : 0)) - 1u);
}

// 16 words {bf16(lo[i]) | bf16(hi[i]) << 16}: vcvtne2ps2bf16 puts lo in words 0-15 and hi in
// 16-31; the permutation interleaves them into k pairs.
__m512i pair_words(__m512 lo, __m512 hi) {
  const __m512i interleave =
      _mm512_set_epi16(31, 15, 30, 14, 29, 13, 28, 12, 27, 11, 26, 10, 25, 9, 24, 8, 23, 7, 22, 6,
                       21, 5, 20, 4, 19, 3, 18, 2, 17, 1, 16, 0);
  return _mm512_permutexvar_epi16(interleave, (__m512i)_mm512_cvtne2ps_pbh(hi, lo));
}

// dst[p * width + i] = pair(src[i + 2p ld], src[i + (2p + 1) ld]): op(X)'s panel index i runs
// along memory, k along the leading dimension.
void pack_across_columns(const float* src, int ld, int extent, int k, int width,
                         std::uint32_t* dst) {
  const int kp = pairs(k);
  for (int i0 = 0; i0 < extent; i0 += width) {
    std::uint32_t* panel = dst + static_cast<std::size_t>(i0 / width) * kp * width;
    for (int p = 0; p < kp; ++p) {
      for (int c0 = 0; c0 < width; c0 += 16) {
        const __mmask16 load = first_lanes(min_int(extent - i0, width) - c0);
        const float* lo = src + i0 + c0 + static_cast<std::size_t>(2 * p) * ld;
        const __m512 hi_values =
            2 * p + 1 < k ? _mm512_maskz_loadu_ps(load, lo + ld) : _mm512_setzero_ps();
        _mm512_mask_storeu_epi32(panel + p * width + c0, first_lanes(width - c0),
                                 pair_words(_mm512_maskz_loadu_ps(load, lo), hi_values));
      }
    }
  }
}

// dst[p * width + i] = pair(src[2p + i ld], src[2p + 1 + i ld]): k runs along memory, so 32
// floats give 16 ready pairs, scattered down the panel.
void pack_along_columns(const float* src, int ld, int extent, int k, int width,
                        std::uint32_t* dst) {
  const int kp = pairs(k);
  const __m512i down_the_panel =
      _mm512_mullo_epi32(_mm512_set_epi32(15, 14, 13, 12, 11, 10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0),
                         _mm512_set1_epi32(width));
  for (int i0 = 0; i0 < extent; i0 += width) {
    std::uint32_t* panel = dst + static_cast<std::size_t>(i0 / width) * kp * width;
    for (int i = 0; i < width; ++i) {
      if (i0 + i >= extent) {
        for (int p = 0; p < kp; ++p) panel[p * width + i] = 0;
        continue;
      }
      const float* column = src + static_cast<std::size_t>(i0 + i) * ld;
      for (int p0 = 0; p0 < kp; p0 += 16) {
        const __m512 lo = _mm512_maskz_loadu_ps(first_lanes(k - 2 * p0), column + 2 * p0);
        const __m512 hi = _mm512_maskz_loadu_ps(first_lanes(k - 2 * p0 - 16), column + 2 * p0 + 16);
        const __m512i words = (__m512i)_mm512_cvtne2ps_pbh(hi, lo);
        _mm512_mask_i32scatter_epi32(panel + p0 * width + i, first_lanes(kp - p0), down_the_panel,
                                     words, 4);
      }
    }
  }
}

// C[rows x cols] (+)= A panel slice * B panel slice over kc pairs.
void tile(const std::uint32_t* a, const std::uint32_t* b, int kc, float* c, int ldc, int rows,
          int cols, bool accumulate) {
  __m512 sum[2][kNr];
  for (int j = 0; j < kNr; ++j) sum[0][j] = sum[1][j] = _mm512_setzero_ps();
  for (int p = 0; p < kc; ++p) {
    const __m512bh a0 = (__m512bh)_mm512_loadu_si512(a + p * kMr);
    const __m512bh a1 = (__m512bh)_mm512_loadu_si512(a + p * kMr + 16);
#pragma GCC unroll 12
    for (int j = 0; j < kNr; ++j) {
      const __m512bh bj = (__m512bh)_mm512_set1_epi32(static_cast<int>(b[p * kNr + j]));
      sum[0][j] = _mm512_dpbf16_ps(sum[0][j], a0, bj);
      sum[1][j] = _mm512_dpbf16_ps(sum[1][j], a1, bj);
    }
  }
  for (int h = 0; h < 2; ++h) {
    const __mmask16 valid = first_lanes(rows - 16 * h);
    if (valid == 0) break;
    for (int j = 0; j < cols; ++j) {
      float* out = c + 16 * h + static_cast<std::size_t>(j) * ldc;
      const __m512 value =
          accumulate ? _mm512_add_ps(_mm512_maskz_loadu_ps(valid, out), sum[h][j]) : sum[h][j];
      _mm512_mask_storeu_ps(out, valid, value);
    }
  }
}

}  // namespace

std::size_t bf16_packed_a_words(int m, int k) {
  return static_cast<std::size_t>(panels(m, kMr)) * kMr * pairs(k);
}
std::size_t bf16_packed_b_words(int k, int n) {
  return static_cast<std::size_t>(panels(n, kNr)) * kNr * pairs(k);
}

void bf16_pack_a(const float* a, int lda, bool transposed, int m, int k, std::uint32_t* packed) {
  if (transposed) {
    pack_along_columns(a, lda, m, k, kMr, packed);
  } else {
    pack_across_columns(a, lda, m, k, kMr, packed);
  }
}

void bf16_pack_b(const float* b, int ldb, bool transposed, int k, int n, std::uint32_t* packed) {
  if (transposed) {
    pack_across_columns(b, ldb, n, k, kNr, packed);
  } else {
    pack_along_columns(b, ldb, n, k, kNr, packed);
  }
}

void bf16_gemm_packed(const std::uint32_t* packed_a, const std::uint32_t* packed_b, int m, int n,
                      int k, float* c, int ldc, bool accumulate) {
  const int kp = pairs(k), m_panels = panels(m, kMr), n_panels = panels(n, kNr);
  for (int jc = 0; jc < n_panels; jc += kNcPanels) {
    for (int pc = 0; pc < kp; pc += kKcPairs) {
      const int kc = min_int(kKcPairs, kp - pc);
      for (int ip = 0; ip < m_panels; ++ip) {
        const std::uint32_t* a = packed_a + (static_cast<std::size_t>(ip) * kp + pc) * kMr;
        for (int jp = jc; jp < min_int(jc + kNcPanels, n_panels); ++jp) {
          const std::uint32_t* b = packed_b + (static_cast<std::size_t>(jp) * kp + pc) * kNr;
          float* out = c + ip * kMr + static_cast<std::size_t>(jp) * kNr * ldc;
          tile(a, b, kc, out, ldc, m - ip * kMr, min_int(kNr, n - jp * kNr), accumulate || pc > 0);
        }
      }
    }
  }
}

void bf16_convert(const float* from, std::uint16_t* to, std::size_t count) {
  for (std::size_t i = 0; i < count; i += 32) {
    const int left = static_cast<int>(count - i < 32 ? count - i : 32);
    const __m512 lo = _mm512_maskz_loadu_ps(first_lanes(left), from + i);
    const __m512 hi = _mm512_maskz_loadu_ps(first_lanes(left - 16), from + i + 16);
    _mm512_mask_storeu_epi16(to + i, left >= 32 ? ~0u : (1u << left) - 1u,
                             (__m512i)_mm512_cvtne2ps_pbh(hi, lo));
  }
}

}  // namespace usv::bench

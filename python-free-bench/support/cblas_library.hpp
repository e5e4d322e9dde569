#pragma once
// A BLAS library loaded at run time (dlopen RTLD_LOCAL, dlsym), so that bench_gemm compares
// OpenBLAS and BLIS, which export the same cblas symbols, in one process, and the project never
// links against either. A library that is not installed is absent, not an error.

#include <cstdint>
#include <string>

namespace usv::bench {

// cblas enum values (CBLAS_ORDER, CBLAS_TRANSPOSE of cblas.h), as int
inline constexpr int kCblasColMajor = 102;
inline constexpr int kCblasNoTrans = 111;
inline constexpr int kCblasTrans = 112;

using CblasSgemm = void (*)(int order, int trans_a, int trans_b, int m, int n, int k, float alpha,
                            const float* a, int lda, const float* b, int ldb, float beta, float* c,
                            int ldc);
// OpenBLAS's bf16 GEMM (built with BUILD_BFLOAT16): bf16 inputs, float32 C
using CblasSbgemm = void (*)(int order, int trans_a, int trans_b, int m, int n, int k, float alpha,
                             const std::uint16_t* a, int lda, const std::uint16_t* b, int ldb,
                             float beta, float* c, int ldc);

class CblasLibrary {
 public:
  /// OpenBLAS as libopenblas.so.0, or BLIS as libblis.so.4 (Debian 12's sonames).
  static CblasLibrary openblas();
  static CblasLibrary blis();

  CblasLibrary(const CblasLibrary&) = delete;
  CblasLibrary& operator=(const CblasLibrary&) = delete;
  CblasLibrary(CblasLibrary&& other) noexcept;
  CblasLibrary& operator=(CblasLibrary&&) = delete;
  ~CblasLibrary();

  bool present() const { return sgemm_ != nullptr; }
  const std::string& name() const { return name_; }
  /// The version and the kernels the library chose for this CPU, or why it is absent.
  const std::string& description() const { return description_; }
  CblasSgemm sgemm() const { return sgemm_; }
  /// nullptr unless the library exports cblas_sbgemm.
  CblasSbgemm sbgemm() const { return sbgemm_; }
  void set_threads(int threads) const;

 private:
  CblasLibrary(std::string name, const char* soname);
  void* symbol(const char* name) const;

  std::string name_, description_;
  void* handle_ = nullptr;
  CblasSgemm sgemm_ = nullptr;
  CblasSbgemm sbgemm_ = nullptr;
  void (*set_openblas_threads_)(int) = nullptr;
  void (*set_blis_threads_)(std::int64_t) = nullptr;  // dim_t
};

}  // namespace usv::bench

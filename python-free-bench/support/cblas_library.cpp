#include "support/cblas_library.hpp"

#include <dlfcn.h>
#include <utility>

namespace usv::bench {

CblasLibrary::CblasLibrary(std::string name, const char* soname) : name_(std::move(name)) {
  handle_ = dlopen(soname, RTLD_NOW | RTLD_LOCAL);
  if (handle_ == nullptr) {
    const char* why = dlerror();
    description_ = std::string("absent (") + (why != nullptr ? why : soname) + ")";
    return;
  }
  sgemm_ = reinterpret_cast<CblasSgemm>(symbol("cblas_sgemm"));
  if (sgemm_ == nullptr) description_ = std::string("absent (") + soname + ": no cblas_sgemm)";
}

CblasLibrary::CblasLibrary(CblasLibrary&& other) noexcept
    : name_(std::move(other.name_)),
      description_(std::move(other.description_)),
      handle_(std::exchange(other.handle_, nullptr)),
      sgemm_(std::exchange(other.sgemm_, nullptr)),
      sbgemm_(std::exchange(other.sbgemm_, nullptr)),
      set_openblas_threads_(std::exchange(other.set_openblas_threads_, nullptr)),
      set_blis_threads_(std::exchange(other.set_blis_threads_, nullptr)) {}

CblasLibrary::~CblasLibrary() {
  // never dlclose: a BLAS's worker threads may still be parked in its code
}

void* CblasLibrary::symbol(const char* name) const {
  return handle_ != nullptr ? dlsym(handle_, name) : nullptr;
}

CblasLibrary CblasLibrary::openblas() {
  CblasLibrary lib("OpenBLAS", "libopenblas.so.0");
  if (!lib.present()) return lib;
  lib.set_openblas_threads_ =
      reinterpret_cast<void (*)(int)>(lib.symbol("openblas_set_num_threads"));
  lib.sbgemm_ = reinterpret_cast<CblasSbgemm>(lib.symbol("cblas_sbgemm"));
  const auto config = reinterpret_cast<const char* (*)()>(lib.symbol("openblas_get_config"));
  const auto core = reinterpret_cast<const char* (*)()>(lib.symbol("openblas_get_corename"));
  lib.description_ = std::string("libopenblas.so.0, ") + (config ? config() : "unknown build") +
                     ", kernels " + (core ? core() : "unknown") +
                     (lib.sbgemm_ ? ", exports cblas_sbgemm" : ", cblas_sbgemm not exported");
  return lib;
}

CblasLibrary CblasLibrary::blis() {
  CblasLibrary lib("BLIS", "libblis.so.4");
  if (!lib.present()) return lib;
  lib.set_blis_threads_ =
      reinterpret_cast<void (*)(std::int64_t)>(lib.symbol("bli_thread_set_num_threads"));
  const auto init = reinterpret_cast<void (*)()>(lib.symbol("bli_init"));
  if (init != nullptr) init();  // the sub-configuration is chosen here (BLIS_ARCH_TYPE)
  const auto version = reinterpret_cast<const char* (*)()>(lib.symbol("bli_info_get_version_str"));
  const auto arch_id = reinterpret_cast<int (*)()>(lib.symbol("bli_arch_query_id"));
  const auto arch_name = reinterpret_cast<const char* (*)(int)>(lib.symbol("bli_arch_string"));
  lib.description_ = std::string("libblis.so.4, BLIS ") + (version ? version() : "unknown") +
                     ", sub-configuration " +
                     (arch_id && arch_name ? arch_name(arch_id()) : "unknown");
  return lib;
}

void CblasLibrary::set_threads(int threads) const {
  if (set_openblas_threads_ != nullptr) set_openblas_threads_(threads);
  if (set_blis_threads_ != nullptr) set_blis_threads_(threads);
}

}  // namespace usv::bench

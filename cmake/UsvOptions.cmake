# Build options (docs/architecture.md#build). Every option is prefixed USV_.
option(USV_BUILD_TESTS "Build the GoogleTest suites" ON)
option(USV_BUILD_TOOLS "Build the usv command-line program" ON)
option(USV_BUILD_BENCH "Build python-free-bench" ON)
option(USV_BUILD_PYTHON "Build the Python module when pybind11 and NumPy are found" ON)
option(USV_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(USV_NATIVE_ISA "Compile for the build machine's instruction set (-march=native)" ON)
option(USV_DOUBLE "Use double instead of float for the engine's Real type" OFF)
option(USV_MPI "Train, evaluate and sweep over MPI ranks when MPI is found (docs/distributed.md)" ON)
option(USV_ROS "Build the ROS 1 policy node and usv sil when Debian's ROS packages are found (docs/deployment.md#ros-node)" ON)
option(USV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(USV_FUZZ "Also build the libFuzzer harnesses (clang, with USV_SANITIZE)" OFF)
option(USV_PCH "Precompile GoogleTest and the standard headers of the test suites" ON)
option(USV_UNITY "Compile each target's files eight to a translation unit (docs/architecture.md#build)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# A template used by several files of a target (CLI11, JSON, GoogleTest, Eigen) is instantiated
# and optimised once per batch instead of once per file.
if(USV_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

# Compile flags shared by every target of the project.
add_library(usv_build_flags INTERFACE)
add_library(usv::build_flags ALIAS usv_build_flags)
# -ffp-contract=off: no fused multiply-add unless written, so results do not depend on the
# compiler's contraction choices (Box2D's determinism rule).
target_compile_options(usv_build_flags INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off
                                                 -fno-math-errno)
if(USV_WARNINGS_AS_ERRORS)
  target_compile_options(usv_build_flags INTERFACE -Werror)
endif()
if(USV_NATIVE_ISA)
  target_compile_options(usv_build_flags INTERFACE -march=native)
endif()
if(USV_DOUBLE)
  target_compile_definitions(usv_build_flags INTERFACE USV_DOUBLE=1)
endif()
if(USV_SANITIZE)
  target_compile_options(usv_build_flags INTERFACE -fsanitize=address,undefined
                                                   -fno-omit-frame-pointer)
  target_link_options(usv_build_flags INTERFACE -fsanitize=address,undefined)
  # any undefined behaviour fails the test that hits it, as an ASan report does
  target_compile_options(usv_build_flags INTERFACE -fno-sanitize-recover=undefined)
  # ASan's instrumentation keeps clang from vectorising the `omp simd` loops, which it reports
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(usv_build_flags INTERFACE -Wno-pass-failed)
  endif()
endif()
# USV_ASSERT (usv/assert.hpp): on in Debug and sanitizer builds, compiled out otherwise.
if(USV_SANITIZE)
  target_compile_definitions(usv_build_flags INTERFACE USV_ASSERTIONS=1)
else()
  target_compile_definitions(usv_build_flags INTERFACE $<$<CONFIG:Debug>:USV_ASSERTIONS=1>)
endif()
if(USV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT USV_SANITIZE)
    message(FATAL_ERROR "USV_FUZZ needs clang and USV_SANITIZE (the asan preset)")
  endif()
  # coverage feedback for libFuzzer in every library; the harnesses link -fsanitize=fuzzer
  target_compile_options(usv_build_flags INTERFACE -fsanitize=fuzzer-no-link)
endif()
# GCC 12 reports a false -Wmaybe-uninitialized inside avx512fintrin.h for Eigen code
# (GCC PR 105593, fixed in GCC 13); silence that one warning only where it fires. Under the
# sanitizers the same false positive comes as -Wuninitialized (Eigen's ptranspose on AVX-512).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13
   AND USV_NATIVE_ISA)
  target_compile_options(usv_build_flags INTERFACE -Wno-maybe-uninitialized)
  if(USV_SANITIZE)
    target_compile_options(usv_build_flags INTERFACE -Wno-uninitialized)
  endif()
endif()

# Default data paths compiled into the tools, so `build/usv` works from any directory.
target_compile_definitions(usv_build_flags INTERFACE
  USV_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
  USV_DEFAULT_VESSEL="${PROJECT_SOURCE_DIR}/scenarios/vessels/usv100.toml")

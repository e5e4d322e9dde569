# python-free-bench: throughput benchmarks (never timed tests). docs/benchmarks.md records them.
add_library(usv_bench_support STATIC support/dynamics_throughput.cpp support/env_throughput.cpp
            support/learner_throughput.cpp support/training_throughput.cpp
            support/training_shares.cpp support/plan_timing.cpp support/bf16_gemm.cpp)
# the bf16 kernel's file is compiled for AVX-512 BF16 and runs only where the CPU has it
# (bf16_gemm_supported): the learner's bf16 ceiling and bench_gemm's candidates
set_source_files_properties(support/bf16_gemm.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-mavx512bw;-mavx512bf16" SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(usv_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(usv_bench_support PUBLIC usv::engine usv::rl PRIVATE usv::build_flags)
# The static scene's index candidates are timed on the engine's private scene code, as the tests
# reach it (docs/benchmarks.md#chart-scenes).
target_sources(usv_bench_support PRIVATE support/scene_index_timing.cpp)
target_link_libraries(usv_bench_support PRIVATE usv_engine_private fcl)

if(USV_BUILD_BENCH)
  add_executable(bench_dynamics bench_dynamics.cpp)
  target_link_libraries(bench_dynamics PRIVATE usv_bench_support usv::build_flags CLI11::CLI11)
  set_target_properties(bench_dynamics PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

if(USV_BUILD_BENCH)
  add_executable(bench_env bench_env.cpp)
  target_link_libraries(bench_env PRIVATE usv_bench_support usv::build_flags CLI11::CLI11)
  set_target_properties(bench_env PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

if(USV_BUILD_BENCH)
  add_executable(bench_learner bench_learner.cpp)
  target_link_libraries(bench_learner PRIVATE usv_bench_support usv::build_flags CLI11::CLI11)
  set_target_properties(bench_learner PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# Deployment latency of libusvpolicy (`usv bench policy`, bench_policy; docs/benchmarks.md).
target_sources(usv_bench_support PRIVATE support/policy_latency.cpp)
target_link_libraries(usv_bench_support PUBLIC usv::usvpolicy)
if(USV_BUILD_BENCH)
  add_executable(bench_policy bench_policy.cpp)
  target_link_libraries(bench_policy PRIVATE usv_bench_support usv::build_flags CLI11::CLI11)
  set_target_properties(bench_policy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# The learner's exchange between MPI ranks (docs/distributed.md); with one process it times copies.
if(USV_BUILD_BENCH)
  add_executable(bench_exchange bench_exchange.cpp)
  target_link_libraries(bench_exchange PRIVATE usv::rl usv::build_flags CLI11::CLI11)
  set_target_properties(bench_exchange PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# GEMM backends at the learner's shapes (docs/benchmarks.md#gemm-backends-for-the-learner):
# OpenBLAS and BLIS are dlopen'd when installed, never linked.
if(USV_BUILD_BENCH)
  add_executable(bench_gemm bench_gemm.cpp support/gemm_timing.cpp support/cblas_library.cpp)
  target_link_libraries(bench_gemm PRIVATE usv_bench_support usv::build_flags CLI11::CLI11
                                           ${CMAKE_DL_LIBS})
  set_target_properties(bench_gemm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# python-free-bench: throughput benchmarks (never timed tests). docs/benchmarks.md records them.
# The static scene's index candidates are timed on the engine's private scene code, as the tests
# reach it (docs/benchmarks.md#chart-scenes); the deployment latency is libusvpolicy's.
add_library(usv_bench_support STATIC
  support/dynamics_throughput.cpp support/env_throughput.cpp support/learner_throughput.cpp
  support/training_throughput.cpp support/training_shares.cpp support/plan_timing.cpp
  support/bf16_gemm.cpp support/scene_index_timing.cpp support/policy_latency.cpp)
# the bf16 kernel's file is compiled for AVX-512 BF16 and runs only where the CPU has it
# (bf16_gemm_supported): the learner's bf16 ceiling and bench_gemm's candidates
set_source_files_properties(support/bf16_gemm.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;-mavx512bw;-mavx512bf16" SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(usv_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(usv_bench_support PUBLIC usv::engine usv::rl usv::usvpolicy
                                        PRIVATE usv::build_flags usv_engine_private fcl)

if(USV_BUILD_BENCH)
  # bench_exchange: the learner's exchange between MPI ranks (docs/distributed.md); with one
  # process it times copies. bench_policy: the deployment latency of libusvpolicy.
  foreach(bench bench_dynamics bench_env bench_learner bench_policy bench_exchange)
    add_executable(${bench} ${bench}.cpp)
    target_link_libraries(${bench} PRIVATE usv_bench_support usv::build_flags CLI11::CLI11)
    set_target_properties(${bench} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  endforeach()
endif()

if(USV_BUILD_BENCH)
  add_executable(bench_gemm bench_gemm.cpp support/gemm_timing.cpp support/cblas_library.cpp)
  target_link_libraries(bench_gemm PRIVATE usv_bench_support usv::build_flags CLI11::CLI11
                                           ${CMAKE_DL_LIBS})
  set_target_properties(bench_gemm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

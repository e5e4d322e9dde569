# GoogleTest suites via CTest. Sources mirror the tree they test (docs/style.md#tests).
include(GoogleTest)

# usv_add_test(<name> SOURCES <files...> [LIBS <targets...>] [LEARNING <gtest filter>]
#               [NEEDS <fixture> <gtest filter>])
# LEARNING names the suite's learning tests and other long optimisation runs (a gtest filter, e.g.
# "Trainer.*Learns*:Calibration.*"): they get the CTest label `learning`, which the asan test
# preset leaves out (docs/reliability.md#sanitizers). NEEDS names the tests that read what a CTest
# fixture made (FIXTURES_REQUIRED), so that CTest runs the fixture first and once.
# With USV_PCH the suites share one precompiled GoogleTest and standard library, which cuts their
# compile time by a sixth (docs/architecture.md#build).
if(USV_PCH)
  add_library(usv_test_pch OBJECT support/precompiled.cpp)
  target_link_libraries(usv_test_pch PRIVATE usv_engine_private usv::build_flags GTest::gtest)
  # Eigen too: two files in five include the learner, and so Eigen and its AVX-512 intrinsics
  target_precompile_headers(usv_test_pch PRIVATE
    <gtest/gtest.h> <Eigen/Dense> <algorithm> <array> <cmath> <cstdint> <filesystem> <fstream> <functional>
    <map> <memory> <sstream> <string> <vector>)
endif()

function(usv_add_test name)
  cmake_parse_arguments(ARG "" "LEARNING" "SOURCES;LIBS;NEEDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE usv_engine_private usv::build_flags GTest::gtest_main
                                        ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(USV_PCH)
    target_precompile_headers(${name} REUSE_FROM usv_test_pch)
  endif()
  set(environment "USV_BINARY_DIR=${PROJECT_BINARY_DIR}")
  if(ARG_LEARNING AND ARG_NEEDS)
    message(FATAL_ERROR "usv_add_test(${name}): LEARNING and NEEDS together are not supported")
  endif()
  if(ARG_LEARNING)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${ARG_LEARNING}"
                         PROPERTIES ENVIRONMENT ${environment})
    # COST: a fresh build tree has no timings yet, and the longest tests must start first or
    # one core idles at the end of the run while the other finishes them
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${ARG_LEARNING}"
                         PROPERTIES ENVIRONMENT ${environment} LABELS learning COST 100)
  elseif(ARG_NEEDS)
    list(GET ARG_NEEDS 0 fixture)
    list(GET ARG_NEEDS 1 filter)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${filter}"
                         PROPERTIES ENVIRONMENT ${environment})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
                         PROPERTIES ENVIRONMENT ${environment} FIXTURES_REQUIRED ${fixture})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT ${environment})
  endif()
endfunction()

usv_add_test(model_test SOURCES
  engine/model/vessel_file_test.cpp
  engine/model/water_test.cpp
  engine/model/compile_model_test.cpp)
usv_add_test(state_test SOURCES
  engine/state/rng_test.cpp
  engine/state/state_test.cpp)
usv_add_test(dynamics_test SOURCES
  engine/dynamics/step_test.cpp
  engine/dynamics/wave_forces_test.cpp
  engine/dynamics/fast_math_test.cpp)
usv_add_test(allocation_test SOURCES engine/dynamics/allocation_test.cpp
             support/counting_allocator.cpp)
usv_add_test(trials_test SOURCES
  engine/trials/braking_test.cpp
  engine/trials/turning_test.cpp
  engine/trials/trial_data_test.cpp
  engine/trials/calibration_test.cpp
  engine/trials/cross_validation_test.cpp
  engine/trials/spin_down_test.cpp
  # the calibration and cross-validation fits are optimisation runs as long as the learning tests
  # (minutes under ASan)
  LEARNING "Calibration.*:CrossValidation.HeldOut*:CrossValidation.Paper*")
usv_add_test(determinism_test SOURCES
  determinism/step_determinism_test.cpp
  determinism/env_determinism_test.cpp)
usv_add_test(colregs_test SOURCES engine/colregs/classify_test.cpp engine/colregs/encounter_test.cpp)
if(USV_BUILD_TOOLS)
  usv_add_test(cli_test SOURCES tools/usv_cli_test.cpp tools/usv_sizes_cli_test.cpp
               LIBS nlohmann_json::nlohmann_json)
  add_dependencies(cli_test usv)
  usv_add_test(train_trace_test SOURCES tools/usv_train_trace_test.cpp)
  add_dependencies(train_trace_test usv)
endif()

# Formatting is part of the suite, so CI checks it on the one test path.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE USV_FORMATTED_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/engine/*.cpp ${PROJECT_SOURCE_DIR}/engine/*.hpp
       ${PROJECT_SOURCE_DIR}/rl/*.cpp ${PROJECT_SOURCE_DIR}/rl/*.hpp
       ${PROJECT_SOURCE_DIR}/tools/*.cpp ${PROJECT_SOURCE_DIR}/tools/*.hpp
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
       ${PROJECT_SOURCE_DIR}/python-free-bench/*.cpp ${PROJECT_SOURCE_DIR}/python-free-bench/*.hpp)
  add_test(NAME clang_format_check
           COMMAND ${CLANG_FORMAT} --dry-run --Werror ${USV_FORMATTED_SOURCES})
endif()

# Docs that cannot drift (docs/reliability.md#documentation): the checker's own cases on inline
# trees, then `docs_check` on this checkout's tracked files and the built usv program.
if(USV_BUILD_TOOLS)
  usv_add_test(docs_check_test SOURCES tools/docs_check/markdown_test.cpp
               tools/docs_check/links_test.cpp tools/docs_check/paths_test.cpp
               tools/docs_check/cli_test.cpp LIBS usv::docs_check)
  find_program(GIT_EXECUTABLE git)
  if(GIT_EXECUTABLE AND EXISTS ${PROJECT_SOURCE_DIR}/.git)
    add_test(NAME docs_check
             COMMAND docs_check --root ${PROJECT_SOURCE_DIR} --usv $<TARGET_FILE:usv>)
  endif()
endif()

usv_add_test(environment_test SOURCES
  engine/sensors/lidar_test.cpp
  engine/sensors/obstacle_memory_test.cpp
  engine/sensors/lidar_faults_test.cpp
  engine/tasks/reward_test.cpp
  engine/env/batch_env_test.cpp
  engine/env/env_spec_test.cpp
  engine/env/divergence_test.cpp
  engine/env/timing_test.cpp
  engine/env/sensors_test.cpp
  engine/env/vessel_variation_test.cpp
  engine/scenario/scenario_file_test.cpp
  engine/collision/shapes_test.cpp)
target_link_libraries(environment_test PRIVATE fcl box2d::box2d)

# the learning tests, and the bitwise checks of whole multi-update runs (10 min under ASan)
set(rl_long_tests "Trainer.*Learns*:Trainer.*Beat*:Trainer.Bitwise*:Trainer.ZeroDemoFraction*")
string(APPEND rl_long_tests ":Checkpoint.HoldsTheLearnerStateBitwise:Checkpoint.ResumedRuns*")
string(APPEND rl_long_tests ":TrainingAtScale.EightThousand*:TrainingAtScale.AMinibatch*:TrainingAtScale.OpenSea*")
string(APPEND rl_long_tests ":Trainer.ExpertLabelsTeach*:Checkpoint.KeepsTheExpertsLabels")
usv_add_test(rl_test SOURCES rl/mlp_test.cpp rl/ppo_test.cpp rl/trainer_test.cpp
  rl/training_at_scale_test.cpp
  rl/demos_test.cpp rl/checkpoint_test.cpp
  rl/profile_file_test.cpp rl/statistics_test.cpp LIBS usv::rl tomlplusplus::tomlplusplus
  LEARNING ${rl_long_tests})

# The deployable actor, its file and its evaluation (docs/policy-format.md).
# (EvaluatePolicy.CountsAddUp... evaluates a grid three times over: minutes under ASan)
usv_add_test(policy_test SOURCES rl/policy_file_test.cpp rl/policy_lidar_test.cpp rl/policy_act_test.cpp rl/evaluate_test.cpp
             rl/json_io_test.cpp LIBS usv::rl
             LEARNING "EvaluatePolicy.CountsAddUp*")
usv_add_test(traffic_test SOURCES engine/traffic/traffic_file_test.cpp
             engine/traffic/traffic_env_test.cpp)
target_sources(environment_test PRIVATE engine/env/first_world_test.cpp
                                        engine/env/world_variants_test.cpp
                                        engine/env/generator_env_test.cpp
                                        engine/scenario/generator_file_test.cpp
                                        engine/tasks/layout_test.cpp
                                        engine/tasks/layout_structures_test.cpp)
if(USV_BUILD_TOOLS)
  usv_add_test(eval_cli_test SOURCES tools/usv_eval_cli_test.cpp
               LIBS usv::rl nlohmann_json::nlohmann_json)
  add_dependencies(eval_cli_test usv)
  usv_add_test(traffic_cli_test SOURCES tools/usv_traffic_cli_test.cpp
               LIBS usv::rl nlohmann_json::nlohmann_json)
  add_dependencies(traffic_cli_test usv)
  # One `usv report --quick` for the tests that read a whole report (the fixture quick_report),
  # then usv sweep and usv report (docs/results.md)
  set(USV_QUICK_REPORT_DIR ${PROJECT_BINARY_DIR}/test-fixtures/quick-report)
  add_test(NAME quick_report
           COMMAND ${CMAKE_COMMAND} -D USV=$<TARGET_FILE:usv> -D OUT=${USV_QUICK_REPORT_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/support/quick_report.cmake)
  set_tests_properties(quick_report PROPERTIES FIXTURES_SETUP quick_report COST 200)
  usv_add_test(report_cli_test SOURCES tools/usv_report_cli_test.cpp
               NEEDS quick_report "UsvReportCli.AQuickReport*")
  target_compile_definitions(report_cli_test PRIVATE
                             USV_QUICK_REPORT_DIR="${USV_QUICK_REPORT_DIR}")
  add_dependencies(report_cli_test usv)
endif()

if(USV_BUILD_TOOLS)
  usv_add_test(plot_test SOURCES tools/plot/ticks_test.cpp tools/plot/chart_test.cpp
    tools/plot/curves_test.cpp tools/plot/plot_cli_test.cpp LIBS usv::plot usv::rl)
  add_dependencies(plot_test usv)
endif()

if(USV_BUILD_TOOLS)
  # The teleop and viewer (docs/teleop.md). teleop_cli_test opens real X windows: on DISPLAY, or
  # on an Xvfb it starts itself (support/virtual_display.hpp).
  usv_add_test(viewer_test SOURCES tools/viewer/key_ramp_test.cpp tools/viewer/key_script_test.cpp
    tools/viewer/demo_recorder_test.cpp tools/viewer/teleop_cli_test.cpp LIBS usv::viewer)
  add_dependencies(viewer_test usv)
endif()

# SAC (docs/learner.md#sac): its pieces, the trainer, the exported policy and the CLI.
usv_add_test(sac_test SOURCES rl/sac_squash_test.cpp rl/sac_update_test.cpp
  rl/sac_replay_test.cpp rl/sac_profile_test.cpp rl/sac_policy_test.cpp rl/sac_trainer_test.cpp
  LIBS usv::rl tomlplusplus::tomlplusplus LEARNING "SacTrainer.Learns*:SacTrainer.Bitwise*")
if(USV_BUILD_TOOLS)
  usv_add_test(sac_cli_test SOURCES tools/usv_sac_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(sac_cli_test usv)
endif()

# The dynamic window baseline (docs/dwa.md); dwa_allocation_test counts the VO planner's too.
usv_add_test(dwa_test SOURCES rl/dwa_test.cpp rl/dwa_file_test.cpp rl/dwa_traffic_test.cpp
             LIBS usv::rl tomlplusplus::tomlplusplus)
usv_add_test(dwa_allocation_test SOURCES rl/dwa_allocation_test.cpp rl/vo_allocation_test.cpp
             support/counting_allocator.cpp LIBS usv::rl)
# The view-limited expert (docs/demos.md#where-demonstrations-come-from).
usv_add_test(expert_seen_test SOURCES rl/expert_seen_test.cpp LIBS usv::rl)
# COLREG figures of an evaluation and the expert among traffic (docs/traffic.md).
# The expert over 300 episodes of the training generator is an evaluation as long as a learning
# test: left out of the sanitizer run.
usv_add_test(traffic_rl_test SOURCES rl/encounters_test.cpp rl/expert_traffic_test.cpp
             rl/traffic_pilots_test.cpp LIBS usv::rl
             LEARNING "ExpertTraffic.ReleasesItsRoles*")
# The velocity-obstacle baseline (docs/vo.md).
usv_add_test(vo_test SOURCES rl/vo_test.cpp rl/vo_file_test.cpp
             LIBS usv::rl tomlplusplus::tomlplusplus)

# libusvpolicy (docs/deployment.md)
usv_add_test(deploy_test SOURCES deploy/policy_library_test.cpp deploy/point_cloud_test.cpp
             deploy/targets_test.cpp deploy/policy_kernel_test.cpp
             support/counting_allocator.cpp LIBS usv::rl usv::usvpolicy)
# the forward-pass kernel the library and rl share, tested on its own
target_include_directories(deploy_test PRIVATE ${PROJECT_SOURCE_DIR}/rl/deploy/src)
if(USV_BUILD_TOOLS)
  # `cmake --install` of this build, then the example C program built out of tree against it
  # through pkg-config and through find_package(usv), run on a trained policy.
  usv_add_test(deploy_install_test SOURCES deploy/out_of_tree_test.cpp LIBS usv::rl)
  target_compile_definitions(deploy_install_test PRIVATE
    USV_DEPLOY_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/deploy/install_and_build.sh"
    USV_DEPLOY_EXAMPLE="${PROJECT_SOURCE_DIR}/docs/examples/policy_client")
  add_dependencies(deploy_install_test usv usvpolicy)
  if(TARGET usv_onnx)
    usv_add_test(onnx_export_test SOURCES deploy/onnx_export_test.cpp LIBS usv::onnx)
    add_dependencies(onnx_export_test usv)
  endif()
endif()
# The ROS node and software in the loop (docs/deployment.md#ros-node), where ROS 1 is found and
# the tools are built (the sanitizer build fuzzes the node's cloud reading instead): each test
# process starts its own master on a free loopback port, and the node as a process.
if(TARGET usv::sil)
  usv_add_test(ros_node_test SOURCES deploy/ros/policy_node_test.cpp LIBS usv::rl usv::sil)
  add_dependencies(ros_node_test usv_policy_node)
  # ROS 1 messages (rl/deploy/ros/CMakeLists.txt): C++17, so not the suites' C++20 header
  set_target_properties(ros_node_test PROPERTIES CXX_STANDARD 17 DISABLE_PRECOMPILE_HEADERS ON)
  if(USV_BUILD_TOOLS)
    usv_add_test(sil_cli_test SOURCES tools/sil/usv_sil_cli_test.cpp LIBS usv::rl
                 nlohmann_json::nlohmann_json)
    add_dependencies(sil_cli_test usv usv_policy_node)
  endif()
endif()

# The Python module's pytest suite (docs/python.md), when the module is built: one CTest test per
# file. pytest exits non-zero, a failure here, for failed tests and for none collected (5).
if(USV_PYTHON_FOUND)
  add_executable(env_trajectory tools/python/env_trajectory.cpp)
  target_link_libraries(env_trajectory PRIVATE usv::engine usv::build_flags)
  foreach(suite vector_env trajectory errors policy examples)
    add_test(NAME python_${suite}
             COMMAND ${USV_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tools/python/test_${suite}.py)
    set_tests_properties(python_${suite} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python;USV_BINARY_DIR=${PROJECT_BINARY_DIR};USV_ENV_TRAJECTORY=$<TARGET_FILE:env_trajectory>")
  endforeach()
endif()

# Distributed and multi-threaded training give the same policy bytes (docs/distributed.md); the
# MPI cases run when MPI is found.
if(USV_BUILD_TOOLS)
  usv_add_test(distributed_test SOURCES tools/usv_distributed_test.cpp
               NEEDS quick_report "Distributed.MpiReport*")
  target_compile_definitions(distributed_test PRIVATE
                             USV_QUICK_REPORT_DIR="${USV_QUICK_REPORT_DIR}")
  add_dependencies(distributed_test usv)
  if(USV_MPI AND MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
    target_compile_definitions(distributed_test PRIVATE USV_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  endif()
endif()

# Reliability (docs/reliability.md): assertions, crash safety, fuzz harnesses of the file readers.
# Chart scenes: the static scene's index, casts and contacts, and worlds on a chart.
usv_add_test(scene_test SOURCES engine/scene/static_scene_test.cpp engine/env/chart_env_test.cpp)
# Charts, the global planner and pure pursuit (docs/chart-format.md; issue 14).
usv_add_test(chart_test SOURCES engine/chart/polygon_test.cpp engine/chart/chart_file_test.cpp
             engine/chart/chart_generator_test.cpp)
usv_add_test(nav_test SOURCES rl/nav/global_planner_test.cpp rl/nav/occupancy_grid_test.cpp
             rl/nav/pure_pursuit_test.cpp rl/nav/switching_test.cpp rl/nav/replanning_test.cpp
             rl/nav/missions_test.cpp rl/nav/mission_runner_test.cpp LIBS usv::rl)
if(USV_BUILD_TOOLS)
  usv_add_test(chart_cli_test SOURCES tools/usv_chart_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
  add_dependencies(chart_cli_test usv)
  usv_add_test(navigate_cli_test SOURCES tools/usv_navigate_cli_test.cpp
               LIBS usv::rl nlohmann_json::nlohmann_json)
  add_dependencies(navigate_cli_test usv)
endif()

usv_add_test(assert_test SOURCES engine/util/assert_test.cpp LIBS usv::rl)

# Sizes the machine cannot hold (docs/reliability.md#sizes-the-machine-cannot-hold), atomic
# writes and their stale temporaries, and the tests' own scratch paths.
usv_add_test(memory_test SOURCES engine/util/memory_test.cpp engine/env/env_memory_test.cpp
             LIBS usv::rl)
usv_add_test(io_test SOURCES engine/io/files_test.cpp)
usv_add_test(support_test SOURCES support/scratch_dir_test.cpp)
target_compile_definitions(support_test PRIVATE USV_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
if(USV_BUILD_TOOLS)
  usv_add_test(crash_safety_test SOURCES tools/crash_safety_test.cpp LIBS usv::rl)
  add_dependencies(crash_safety_test usv)
endif()
add_subdirectory(fuzz)

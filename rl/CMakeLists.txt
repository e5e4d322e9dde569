# The learner. It sees the engine only through engine/include/usv (docs/style.md#layout).
add_library(usv_rl
  src/ppo/returns.cpp src/ppo/ppo_model.cpp src/ppo/ppo_terms.cpp src/ppo/ppo_update.cpp
  src/ppo/shard_sum.cpp src/ppo/trainer.cpp src/ppo/trainer_collect.cpp src/ppo/trainer_demos.cpp
  src/ppo/trainer_labels.cpp src/ppo/ppo_trace.cpp src/ppo/trace_csv.cpp src/ppo/checkpoint.cpp
  src/ppo/profile_file.cpp
  src/eval/statistics.cpp src/eval/encounters.cpp src/eval/evaluate.cpp src/eval/evaluate_ranks.cpp
  src/demos/demos.cpp
  # the expert, and the dynamic window and velocity-obstacle baselines (docs/dwa.md, docs/vo.md)
  src/planners/expert.cpp src/planners/expert_planner.cpp src/planners/expert_seen.cpp
  src/planners/expert_traffic.cpp src/planners/dwa.cpp src/planners/dwa_file.cpp
  src/planners/dwa_traffic.cpp src/planners/lidar_points.cpp src/planners/traffic_targets.cpp
  src/planners/vo.cpp src/planners/vo_cones.cpp src/planners/vo_file.cpp
  src/sac/sac_replay.cpp src/sac/sac_squash.cpp src/sac/sac_update.cpp src/sac/sac_profile.cpp
  src/sac/sac_trainer.cpp src/sac/sac_policy.cpp
  src/train/metrics.cpp src/train/collector.cpp
  src/dist/communicator.cpp src/dist/shared_blocks.cpp
  # policy files and their act; the binary reader is the deployment library's
  src/policy/policy_act.cpp src/policy/policy_file.cpp src/policy/policy_binary.cpp
  src/policy/policy_json.cpp src/policy/observation_contract.cpp src/policy/policy_controller.cpp
  src/policy/traffic_pilots.cpp deploy/src/policy_image.cpp
  # large-scale navigation (Sec. 4.3): the chart's occupancy grid, the global planner, pure pursuit
  src/nav/occupancy_grid.cpp src/nav/global_planner.cpp src/nav/path_smoothing.cpp
  src/nav/pure_pursuit.cpp src/nav/navigation_settings.cpp src/nav/switching.cpp
  src/nav/replanning.cpp src/nav/missions.cpp src/nav/mission_guide.cpp src/nav/mission_runner.cpp
  src/nav/mission_replay.cpp src/nav/navigation_summary.cpp src/nav/encounters.cpp
)
add_library(usv::rl ALIAS usv_rl)
target_include_directories(usv_rl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Eigen and OpenMP are public: usvrl/nn's headers are Eigen code with OpenMP loops.
target_link_libraries(usv_rl PUBLIC usv::engine Eigen3::Eigen OpenMP::OpenMP_CXX
                             PRIVATE usv::build_flags nlohmann_json::nlohmann_json usv::io)
# The deployable actor as a C library (docs/deployment.md); its forward pass is also Policy::act's.
target_include_directories(usv_rl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/deploy/src)
# MPI (docs/distributed.md): only the communicator sees it; without it a run is one process.
if(USV_MPI AND MPI_CXX_FOUND)
  target_link_libraries(usv_rl PRIVATE MPI::MPI_CXX)
  set_source_files_properties(src/dist/communicator.cpp src/dist/shared_blocks.cpp
                              PROPERTIES COMPILE_DEFINITIONS USV_HAVE_MPI=1
                                         SKIP_PRECOMPILE_HEADERS ON SKIP_UNITY_BUILD_INCLUSION ON)
endif()
# Eigen, its AVX-512 intrinsics and the standard library parsed once per build rather than once
# per file: four fifths of what each file of the learner compiles (docs/architecture.md#build)
if(USV_PCH)
  target_precompile_headers(usv_rl PRIVATE <Eigen/Dense> <algorithm> <cmath> <cstdint>
                            <functional> <memory> <string> <vector>)
endif()
add_subdirectory(deploy)

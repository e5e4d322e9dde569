# The learner. It sees the engine only through engine/include/usv (style.md 8.1).
add_library(usv_rl
  src/returns.cpp
  src/ppo_update.cpp
  src/trainer.cpp
  src/checkpoint.cpp
  src/profile_file.cpp
  src/statistics.cpp
  src/demos.cpp
  src/expert.cpp
  src/expert_planner.cpp
  src/sac_replay.cpp
  src/sac_squash.cpp
  src/sac_update.cpp
  src/sac_profile.cpp
  src/sac_trainer.cpp
  src/sac_policy.cpp
)
add_library(usv::rl ALIAS usv_rl)
target_include_directories(usv_rl PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(usv_rl PUBLIC usv::engine Eigen3::Eigen PRIVATE usv::build_flags
                                    nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus)
target_sources(usv_rl PRIVATE src/policy_act.cpp src/policy_file.cpp src/observation_contract.cpp src/policy_controller.cpp
                              src/evaluate.cpp)
# The dynamic window baseline (docs/dwa.md).
target_sources(usv_rl PRIVATE src/dwa.cpp src/dwa_file.cpp)
# The deployable actor as a C library (docs/deployment.md); its forward pass is also Policy::act's.
target_include_directories(usv_rl PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/deploy/src)
add_subdirectory(deploy)

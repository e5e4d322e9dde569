# The learner. It sees the engine only through engine/include/usv (style.md 8.1).
add_library(usv_rl INTERFACE)
add_library(usv::rl ALIAS usv_rl)
target_include_directories(usv_rl INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(usv_rl INTERFACE usv::engine Eigen3::Eigen)

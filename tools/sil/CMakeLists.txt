# Software in the loop (docs/deployment.md#software-in-the-loop): the engine publishing a boat's sensors to
# usv_policy_node and applying its commands; ros_process also backs the ROS tests.
add_library(usv_sil STATIC ros_process.cpp sil_messages.cpp sil_session.cpp sil_run.cpp)
add_library(usv::sil ALIAS usv_sil)
target_include_directories(usv_sil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(usv_sil PUBLIC usv::engine usv::rosbag usv_policy_node_core
                      PRIVATE usv::build_flags)
set_target_properties(usv_sil PROPERTIES CXX_STANDARD 17)  # ROS 1 messages (rl/deploy/ros)

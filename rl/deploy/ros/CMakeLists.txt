# usv_policy_node: libusvpolicy as a ROS 1 node (docs/deployment.md#ros-node), built where
# Debian's ROS packages are (cmake/UsvDependencies.cmake: usv::ros).
add_library(usv_policy_node_core STATIC src/cloud_reader.cpp src/navigation_reader.cpp src/node_settings.cpp
                                        src/policy_node.cpp)
target_include_directories(usv_policy_node_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(usv_policy_node_core PUBLIC usv::usvpolicy usv::ros PRIVATE usv::build_flags)

# ROS 1's generated messages use std::allocator<void>::rebind, which C++20 removed: every file
# that includes them is C++17 (rl/deploy/ros, tools/sil, tests/deploy/ros)
set_target_properties(usv_policy_node_core PROPERTIES CXX_STANDARD 17)

add_executable(usv_policy_node src/node_main.cpp)
# installed, it finds libusvpolicy in the prefix's library folder wherever the prefix is
file(RELATIVE_PATH usv_node_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(usv_policy_node PROPERTIES CXX_STANDARD 17
                      INSTALL_RPATH "$ORIGIN/${usv_node_to_lib}")
target_link_libraries(usv_policy_node PRIVATE usv_policy_node_core usv::build_flags)
set_target_properties(usv_policy_node PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# <prefix>/share/usv/ros is a ROS package named usv (package.xml) holding the launch file, the
# parameter file and a link to the installed node, so that roslaunch finds the node in it once
# the folder is on ROS_PACKAGE_PATH (docs/deployment.md#launch)
install(TARGETS usv_policy_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(usv_ros_share ${CMAKE_INSTALL_DATADIR}/usv/ros)
install(FILES package.xml DESTINATION ${usv_ros_share})
install(FILES launch/usv_policy.launch DESTINATION ${usv_ros_share}/launch)
install(FILES config/usv_policy.yaml DESTINATION ${usv_ros_share}/config)
file(RELATIVE_PATH usv_node_link /${usv_ros_share} /${CMAKE_INSTALL_BINDIR}/usv_policy_node)
install(CODE "
  set(link \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${usv_ros_share}/usv_policy_node\")
  file(REMOVE \"\${link}\")
  file(CREATE_LINK \"${usv_node_link}\" \"\${link}\" SYMBOLIC)")

# Every dependency comes from a Debian 12 package (README: quick start); nothing is downloaded
# at build time.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(tomlplusplus 3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(USV_BUILD_TOOLS OR USV_BUILD_BENCH)
  find_package(CLI11 2 REQUIRED)
endif()
if(USV_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
# Geometry: FCL (with libccd as its narrowphase) for hull contact, Box2D for the reference lidar.
find_package(fcl 0.7 REQUIRED)
find_package(box2d 2.4 REQUIRED)
# Open MPI (Debian 12: openmpi-bin libopenmpi-dev), optional: without it every run is one process.
if(USV_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    message(STATUS "MPI: ${MPI_CXX_LIBRARY_VERSION_STRING}")
  else()
    message(STATUS "MPI: not found, runs are one process (docs/distributed.md)")
  endif()
endif()
# ROS 1 (Debian 12: libroscpp-dev, libmessage-filters-dev, the message packages), optional: the
# policy node and usv sil (docs/deployment.md#ros-node). usv::ros is the node's; usv::rosbag adds
# rosbag_storage for the SIL's recordings. That library's pkg-config file requires pluginlib,
# which Debian ships without one, and its bag.h reaches the pluginlib, class_loader, rcpputils,
# rcutils and ament_index_cpp headers, each installed under a folder of its own name: found here
# by hand.
if(USV_ROS)
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(ROS1 QUIET IMPORTED_TARGET roscpp message_filters sensor_msgs nav_msgs
                      geometry_msgs diagnostic_msgs rosgraph_msgs)
    pkg_check_modules(ROSLZ4 QUIET IMPORTED_TARGET roslz4)
  endif()
  find_library(USV_ROSBAG_STORAGE_LIBRARY rosbag_storage)
  find_library(USV_CONSOLE_BRIDGE_LIBRARY console_bridge)
  set(usv_bag_include_dirs "")
  foreach(header pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp
                 rcpputils/shared_library.hpp rcutils/types.h
                 ament_index_cpp/get_package_prefix.hpp)
    string(REGEX REPLACE "/.*" "" folder "${header}")
    find_path(usv_bag_dir_${folder} ${header} PATH_SUFFIXES ${folder})
    list(APPEND usv_bag_include_dirs ${usv_bag_dir_${folder}})
  endforeach()
  find_program(USV_ROSMASTER rosmaster)
  if(ROS1_FOUND AND ROSLZ4_FOUND AND USV_ROSBAG_STORAGE_LIBRARY AND USV_CONSOLE_BRIDGE_LIBRARY
     AND NOT usv_bag_include_dirs MATCHES "NOTFOUND" AND USV_ROSMASTER)
    add_library(usv_ros INTERFACE)
    add_library(usv::ros ALIAS usv_ros)
    target_link_libraries(usv_ros INTERFACE PkgConfig::ROS1)
    add_library(usv_rosbag INTERFACE)
    add_library(usv::rosbag ALIAS usv_rosbag)
    target_include_directories(usv_rosbag SYSTEM INTERFACE ${usv_bag_include_dirs})
    target_link_libraries(usv_rosbag INTERFACE usv::ros PkgConfig::ROSLZ4
                          ${USV_ROSBAG_STORAGE_LIBRARY} ${USV_CONSOLE_BRIDGE_LIBRARY})
    message(STATUS "ROS 1 ${ROS1_roscpp_VERSION}: usv_policy_node is built, and usv sil with the tools")
  else()
    message(STATUS "ROS 1 not found (libroscpp-dev, librosbag-storage-dev, python3-rosmaster): "
                   "usv_policy_node and usv sil are not built")
  endif()
endif()

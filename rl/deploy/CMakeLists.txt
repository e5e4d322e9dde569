# libusvpolicy: the trained actor as a plain-C shared library for a boat (docs/deployment.md).
# Its forward pass is rl's (src/policy_kernel.hpp); it reads policy files itself and needs
# neither Eigen nor the engine library at run time, only the engine's header-only RNG and maths
# (the public usv/rng.hpp, usv/fast_math.hpp and usv/target_channel.hpp).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(usvpolicy SHARED src/policy_image.cpp src/usv_policy.cpp src/point_cloud.cpp
                             src/targets.cpp)
add_library(usv::usvpolicy ALIAS usvpolicy)
set_target_properties(usvpolicy PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION 0
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
  PUBLIC_HEADER include/usv_policy.h)
target_include_directories(usvpolicy
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/engine/include)
# the project's flags: -ffp-contract=off (the bitwise rule), warnings, and -march=native unless
# USV_NATIVE_ISA is off (the library then runs on the machine that built it: a Jetson builds its own)
target_link_libraries(usvpolicy PRIVATE $<BUILD_INTERFACE:usv::build_flags>)

install(TARGETS usvpolicy EXPORT usvTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        PUBLIC_HEADER DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT usvTargets NAMESPACE usv:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usv)
configure_package_config_file(usvConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/usvConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usv)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/usvConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/usvConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/usvConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/usv)
# @ONLY substitution at install time, so the prefix is the one given to `cmake --install`
install(CODE "
  set(prefix \"\${CMAKE_INSTALL_PREFIX}\")
  set(libdir \"${CMAKE_INSTALL_LIBDIR}\")
  set(includedir \"${CMAKE_INSTALL_INCLUDEDIR}\")
  set(version \"${PROJECT_VERSION}\")
  configure_file(\"${CMAKE_CURRENT_SOURCE_DIR}/usvpolicy.pc.in\"
                 \"${CMAKE_CURRENT_BINARY_DIR}/usvpolicy.pc\" @ONLY)
  file(INSTALL \"${CMAKE_CURRENT_BINARY_DIR}/usvpolicy.pc\"
       DESTINATION \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig\")")

# ONNX export (docs/deployment.md#onnx), built when Debian's libonnx-dev and libprotobuf-dev are
# installed (tools/quickstart.sh installs them); `usv export --onnx` exists only then.
# Only `usv export` and its test use it: not built without the tools (the sanitizer build).
if(USV_BUILD_TOOLS)
  find_package(Protobuf QUIET)
  if(Protobuf_FOUND)
    find_package(ONNX QUIET)
  endif()
endif()
if(ONNX_FOUND)
  add_library(usv_onnx STATIC onnx/onnx_export.cpp)
  add_library(usv::onnx ALIAS usv_onnx)
  target_include_directories(usv_onnx PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/onnx)
  target_link_libraries(usv_onnx PUBLIC usv::rl onnx onnx_proto protobuf::libprotobuf
                                 PRIVATE usv::build_flags usv::io)
  message(STATUS "ONNX ${ONNX_VERSION}: usv export --onnx is built")
else()
  message(STATUS "ONNX not found (libonnx-dev), or no tools: usv export --onnx is not built")
endif()

if(TARGET usv::ros)
  add_subdirectory(ros)
endif()

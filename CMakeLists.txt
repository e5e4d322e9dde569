cmake_minimum_required(VERSION 3.25)
project(usv_engine VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Batched USV simulation and DRL collision avoidance")

include(cmake/UsvOptions.cmake)
include(cmake/UsvDependencies.cmake)

add_subdirectory(engine)
add_subdirectory(rl)

if(PROJECT_IS_TOP_LEVEL)
  # the benchmark support library also backs `usv bench`
  if(USV_BUILD_TOOLS OR USV_BUILD_BENCH)
    add_subdirectory(python-free-bench)
  endif()
  if(USV_BUILD_TOOLS)
    # cairo draws the charts of tools/plot (Debian 12: libcairo2-dev).
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
    add_subdirectory(tools)
  elseif(USV_BUILD_TESTS)
    # without the tools, their two display-free readers alone, which the fuzz harnesses read
    # through (tests/fuzz): tools/plot's CSV reader and tools/viewer's key scripts, no cairo or SDL
    add_subdirectory(tools/plot)
    add_subdirectory(tools/viewer)
  endif()
  # the optional Python module (docs/python.md); sets USV_PYTHON_FOUND for the tests
  if(USV_BUILD_PYTHON)
    add_subdirectory(tools/python)
  endif()
  if(USV_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
  endif()
endif()

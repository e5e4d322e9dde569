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

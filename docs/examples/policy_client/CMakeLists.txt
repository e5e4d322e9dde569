# The example as an outside project would build it: find_package(usv) after
# `cmake --install <usv-engine build> --prefix PREFIX`, configured with
# -DCMAKE_PREFIX_PATH=PREFIX (docs/deployment.md#building-against-the-library).
cmake_minimum_required(VERSION 3.16)
project(policy_client LANGUAGES C)
find_package(usv 0.1 REQUIRED)
add_executable(policy_client policy_client.c)
target_link_libraries(policy_client PRIVATE usv::usvpolicy m)
set_target_properties(policy_client PROPERTIES C_STANDARD 99 BUILD_RPATH_USE_ORIGIN OFF)

# Fuzz harnesses of every file the tools read (docs/reliability.md#fuzzing). Each harness is
# built as a replay program (replay_main.cpp feeds it its committed corpus once, in any build:
# CTest fuzz_replay_<name>) and, with USV_FUZZ (clang, the asan preset), as a libFuzzer program
# that CTest runs for USV_FUZZ_SECONDS from that corpus (fuzz_run_<name>).
set(USV_FUZZ_HARNESSES scenario vessel trial_csv ppo_profile sac_profile dwa_profile demos
                       checkpoint policy chart deploy key_script plot_csv mission_replay)
# usv_policy_node's cloud reading, where ROS 1 is found (rl/deploy/ros)
if(TARGET usv_policy_node_core)
  list(APPEND USV_FUZZ_HARNESSES ros_cloud)
endif()
# what a harness links beside usv::rl: libusvpolicy's C interface, and the display-free readers
# of the tools, which the top-level CMakeLists.txt builds with the tests even without the tools
set(fuzz_libs_deploy usv::usvpolicy)
set(fuzz_libs_key_script usv::viewer_keys)
set(fuzz_libs_plot_csv usv::plot_curves)
set(fuzz_libs_ros_cloud usv_policy_node_core)
set(USV_FUZZ_SECONDS 3 CACHE STRING "Seconds each fuzz_run_<name> test fuzzes")
# A whole checkpoint is 4.3 MB (the 512-256 networks and their Adam states), too large to commit:
# the fixture fuzz_seed_checkpoint has the harness write one into the build tree
# (USV_FUZZ_WRITE_SEEDS), and the checkpoint tests read that folder too.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/generated/checkpoint)
file(MAKE_DIRECTORY ${generated})

add_library(fuzz_replay_main OBJECT replay_main.cpp)
target_link_libraries(fuzz_replay_main PRIVATE usv::engine usv::build_flags)

foreach(name IN LISTS USV_FUZZ_HARNESSES)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  # the harness compiled once, for its replay program and its libFuzzer program alike
  add_library(fuzz_${name}_harness OBJECT ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name}_harness PRIVATE usv::rl usv::build_flags
                                                     ${fuzz_libs_${name}})
  if(name STREQUAL "ros_cloud")
    # ROS 1 messages are C++17 (rl/deploy/ros/CMakeLists.txt)
    set_target_properties(fuzz_${name}_harness PROPERTIES CXX_STANDARD 17)
  endif()
  add_executable(fuzz_${name}_replay $<TARGET_OBJECTS:fuzz_replay_main>
                                     $<TARGET_OBJECTS:fuzz_${name}_harness>)
  target_link_libraries(fuzz_${name}_replay PRIVATE usv::rl usv::build_flags ${fuzz_libs_${name}})
  set(corpora ${corpus})
  set(max_len "")
  if(name STREQUAL "checkpoint")
    set(max_len -max_len=4400000)  # libFuzzer caps inputs at 1 MB unless told
    add_test(NAME fuzz_seed_checkpoint COMMAND fuzz_checkpoint_replay ${corpus})
    set_tests_properties(fuzz_seed_checkpoint PROPERTIES LABELS fuzz FIXTURES_SETUP
                         checkpoint_seed ENVIRONMENT "USV_FUZZ_WRITE_SEEDS=${generated}")
    list(APPEND corpora ${generated})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name}_replay ${corpora})
  set_tests_properties(fuzz_replay_${name} PROPERTIES LABELS fuzz)
  if(USV_FUZZ)
    add_executable(fuzz_${name} $<TARGET_OBJECTS:fuzz_${name}_harness>)
    target_link_libraries(fuzz_${name} PRIVATE usv::rl usv::build_flags ${fuzz_libs_${name}})
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    # new inputs go to a scratch folder in the build tree, never into the committed corpus
    set(scratch ${CMAKE_CURRENT_BINARY_DIR}/new_inputs/${name})
    file(MAKE_DIRECTORY ${scratch})
    add_test(NAME fuzz_run_${name}
             COMMAND fuzz_${name} -max_total_time=${USV_FUZZ_SECONDS} -timeout=20
                     -rss_limit_mb=4096 -print_final_stats=1 ${max_len} ${scratch} ${corpora})
    set_tests_properties(fuzz_run_${name} PROPERTIES LABELS fuzz)
  endif()
  if(name STREQUAL "checkpoint")
    set_tests_properties(fuzz_replay_checkpoint PROPERTIES FIXTURES_REQUIRED checkpoint_seed)
    if(USV_FUZZ)
      set_tests_properties(fuzz_run_checkpoint PROPERTIES FIXTURES_REQUIRED checkpoint_seed)
    endif()
  endif()
endforeach()

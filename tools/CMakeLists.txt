# The `usv` command-line program: one subcommand per file.
add_subdirectory(plot)
add_subdirectory(viewer)
add_subdirectory(docs_check)

add_executable(usv
  usv/main.cpp usv/cli_support.cpp usv/command_runner.cpp usv/method.cpp
  usv/cmd_maneuver.cpp usv/cmd_calibrate.cpp usv/cmd_waves.cpp usv/cmd_scenario.cpp
  usv/layout_sheet.cpp usv/cmd_plot.cpp
  usv/cmd_train.cpp usv/train_run.cpp usv/train_sac.cpp usv/cmd_demos.cpp
  usv/cmd_eval.cpp usv/eval_picture.cpp usv/encounters_json.cpp usv/cmd_policy.cpp
  usv/sweep.cpp usv/cmd_sweep.cpp
  usv/cmd_report.cpp usv/report_document.cpp usv/report_generalization.cpp usv/report_realism.cpp
  usv/report_traffic.cpp usv/report_training.cpp usv/report_methods.cpp
  usv/cmd_teleop.cpp usv/cmd_view.cpp
  usv/cmd_bench.cpp usv/cmd_bench_policy.cpp usv/cmd_bench_train.cpp usv/cmd_bench_plan.cpp
  usv/cmd_bench_chart.cpp
  # usv chart check | generate (docs/chart-format.md), usv navigate (docs/navigation.md)
  usv/cmd_chart.cpp usv/chart_picture.cpp
  usv/cmd_navigate.cpp usv/navigate_report.cpp usv/navigate_picture.cpp
)
target_link_libraries(usv PRIVATE usv::engine usv::io usv::rl usv::plot usv::viewer
                                  usv_bench_support usv::build_flags CLI11::CLI11
                                  nlohmann_json::nlohmann_json)
set_target_properties(usv PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# CLI11, nlohmann/json, Eigen (with its AVX-512 intrinsics) and the standard library parsed once
# for the program's files (docs/architecture.md#build)
if(USV_PCH)
  target_precompile_headers(usv PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Dense>
                            <algorithm> <cmath> <cstdint> <cstdio> <memory> <string> <vector>)
endif()
# usv export --onnx when ONNX is found (docs/deployment.md)
if(TARGET usv_onnx)
  target_sources(usv PRIVATE usv/cmd_export.cpp)
  target_link_libraries(usv PRIVATE usv::onnx)
  target_compile_definitions(usv PRIVATE USV_HAVE_ONNX=1)
endif()
# usv sil and the ROS test support when ROS 1 is found (docs/deployment.md#software-in-the-loop)
if(TARGET usv::rosbag)
  add_subdirectory(sil)
  target_sources(usv PRIVATE usv/cmd_sil.cpp)
  target_link_libraries(usv PRIVATE usv::sil)
  target_compile_definitions(usv PRIVATE USV_HAVE_ROS=1)
  add_dependencies(usv usv_policy_node)
endif()

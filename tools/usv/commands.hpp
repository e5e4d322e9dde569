#pragma once
// Subcommands of the `usv` program. Each add_* registers its options and a callback.

#include <CLI/CLI.hpp>

namespace usv::cli {

void add_maneuver_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_waves_command(CLI::App& app);
void add_scenario_command(CLI::App& app);
void add_train_command(CLI::App& app);
void add_demos_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_policy_command(CLI::App& app);
void add_plot_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_report_command(CLI::App& app);
void add_teleop_command(CLI::App& app);
void add_view_command(CLI::App& app);
void add_chart_command(CLI::App& app);
void add_navigate_command(CLI::App& app);
// built with ONNX only (USV_HAVE_ONNX)
void add_export_command(CLI::App& app);
// built with ROS 1 only (USV_HAVE_ROS)
void add_sil_command(CLI::App& app);

}  // namespace usv::cli

// usv: the command-line program of the engine (docs/cli.md).
#include "commands.hpp"

#include "usv/error.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

int main(int argc, char** argv) {
  CLI::App app{"usv: batched USV simulation and collision-avoidance learning"};
  app.require_subcommand(1);
  usv::cli::add_maneuver_command(app);
  usv::cli::add_calibrate_command(app);
  usv::cli::add_bench_command(app);
  usv::cli::add_waves_command(app);
  usv::cli::add_scenario_command(app);
  usv::cli::add_train_command(app);
  usv::cli::add_demos_command(app);
  usv::cli::add_eval_command(app);
  usv::cli::add_policy_command(app);
  usv::cli::add_plot_command(app);
  usv::cli::add_sweep_command(app);
  usv::cli::add_report_command(app);
  usv::cli::add_teleop_command(app);
  usv::cli::add_view_command(app);
#ifdef USV_HAVE_ONNX
  usv::cli::add_export_command(app);  // issue 15
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "usv: error: %s\n", error.what());
    return 2;
  }
  return 0;
}

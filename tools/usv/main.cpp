// usv: the command-line program of the engine (docs/cli.md).
#include "commands.hpp"
#include "usvrl/dist/communicator.hpp"

#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <new>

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
  usv::cli::add_chart_command(app);
  usv::cli::add_navigate_command(app);
#ifdef USV_HAVE_ONNX
  usv::cli::add_export_command(app);
#endif
#ifdef USV_HAVE_ROS
  usv::cli::add_sil_command(app);
#endif
  // under mpirun or srun every rank runs the same command (docs/distributed.md)
  usv::rl::dist::Communicator& comm = usv::rl::dist::Communicator::world();
  int code = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    code = comm.root() ? app.exit(error) : (error.get_exit_code() != 0 ? 1 : 0);
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "usv: error: %s\n", error.what());
    // the other ranks may wait in a collective for this one: end them all
    if (comm.size() > 1) comm.abort(2);
    code = 2;
  } catch (const std::bad_alloc&) {
    // what the estimates (usv/memory.hpp) let through and the machine still could not give
    usv::report_out_of_memory("usv");
    if (comm.size() > 1) comm.abort(1);
    code = 1;
  }
  comm.finalize();
  return code;
}

// usv calibrate: identify the vessel's damping and actuator parameters from trial data.
#include "cli_support.hpp"
#include "commands.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {

void add_calibrate_command(CLI::App& app) {
  struct Options {
    std::string trials = "paper";
    std::string initial;
    std::string out;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* calibrate = app.add_subcommand(
      "calibrate",
      "least-squares identification of damping, jet thrust and nozzle parameters from braking "
      "and turning trials; writes a vessel parameter file");
  calibrate
      ->add_option("--trials", options->trials,
                   "reference data: 'paper' (Tables 1, 2) or a trial CSV (docs/maneuvering.md)")
      ->capture_default_str();
  calibrate->add_option("--initial", options->initial,
                        "vessel file with the fixed geometry and inertia and the starting values "
                        "(default: the built-in USV100 priors, docs/vessel-format.md)");
  calibrate->add_option("--out", options->out, "vessel parameter file to write")->required();
  calibrate->add_flag("--json", options->json, "print JSON instead of tables");
  calibrate->callback([options] {
    const TrialData data = load_trials(options->trials);
    const VesselSpec initial =
        options->initial.empty() ? VesselSpec{} : load_vessel_file(options->initial);
    CalibrationResult result = calibrate_vessel(initial, WaterSpec{}, data);
    result.vessel.provenance = "usv calibrate --trials " + options->trials +
                               (options->initial.empty() ? "" : " --initial " + options->initial) +
                               ": Levenberg-Marquardt on the relative errors of every trial "
                               "metric and the top speed (docs/maneuvering.md)";
    write_vessel_file(result.vessel, options->out);
    const Model model = calm_model(result.vessel);
    const nlohmann::json braking = braking_report(model, data);
    const nlohmann::json turning = turning_report(model, data, result.approach_speeds);
    if (options->json) {
      print_json({{"out", options->out},
                  {"cost", result.cost},
                  {"evaluations", result.evaluations},
                  {"top_speed_mps", model.top_speed},
                  {"braking", braking},
                  {"turning", turning}});
      return;
    }
    std::printf("%s\nwrote %s\n\n", result.report.c_str(), options->out.c_str());
    std::printf("top speed at full push: %.3f m/s (reference %.2f m/s)\n\n", model.top_speed,
                data.top_speed);
    if (!data.braking.empty()) print_braking_table(braking);
    std::printf("\n");
    if (!data.turning.empty()) print_turning_table(turning);
  });
}

}  // namespace usv::cli

// usv scenario check: validate a scenario file and report what its episodes look like.
#include "cli_support.hpp"
#include "commands.hpp"

#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {

void add_scenario_command(CLI::App& app) {
  CLI::App* scenario = app.add_subcommand("scenario", "scenario files (docs/scenario-format.md)");
  scenario->require_subcommand(1);
  struct Options {
    std::string scenario = "phase2";
    int samples = 500;
    double speed = 1.0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* check = scenario->add_subcommand(
      "check",
      "validate a scenario; report its obstacles, lidar and the feasibility of its resets");
  check->add_option("--scenario", options->scenario, "scenario name or file")
      ->capture_default_str();
  check->add_option("--samples", options->samples, "reset draws to analyse")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  check
      ->add_option("--speed", options->speed,
                   "cruising speed of a good policy [m/s] (Table 2 turns run at 1.0-1.2)")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  check->add_flag("--json", options->json, "print JSON");
  check->callback([options] {
    const std::string path = resolve_scenario_path(options->scenario);
    const ScenarioSpec spec = load_scenario_file(path);
    EnvConfig config;
    config.num_worlds = 1;
    const BatchEnv env(spec, config);
    const BatchEnv::ResetFeasibility f = env.reset_feasibility(options->speed, options->samples);
    int counts[3] = {0, 0, 0};
    for (const ObstacleSpec& o : spec.obstacles) ++counts[static_cast<int>(o.kind)];
    const std::vector<float> reach = env.ring_reach();
    nlohmann::json rings = nlohmann::json::array();
    for (std::size_t k = 0; k < reach.size(); ++k) {
      rings.push_back(
          {{"elevation_deg", spec.lidar.ring_elevations[k] * 180 / kPi}, {"reach_m", reach[k]}});
    }
    const nlohmann::json report = {
        {"scenario", path},
        {"name", spec.name},
        {"arena_m", {spec.arena_width, spec.arena_height}},
        {"buoys", counts[0]},
        {"drums", counts[1]},
        {"reefs", counts[2]},
        {"wave_level_hs_m", spec.water.waves.significant_height},
        {"obs_dim", env.obs_dim()},
        {"beams_per_ring", static_cast<int>(std::lround(spec.lidar.fan / spec.lidar.beam_spacing))},
        {"rings", rings},
        {"samples", options->samples},
        {"cruise_speed_mps", options->speed},
        {"feasible_fraction", f.feasible},
        {"mean_detour", f.mean_detour},
        {"fallback_fraction", f.fallback}};
    if (options->json) {
      print_json(report);
      return;
    }
    std::printf("%s (%s): %.0f x %.0f m, %d buoys, %d drums, %d reefs, Hs %.2f m\n",
                spec.name.c_str(), path.c_str(), spec.arena_width, spec.arena_height, counts[0],
                counts[1], counts[2], spec.water.waves.significant_height);
    std::printf("observation: %d values; lidar %zu rings x %d beams:", env.obs_dim(), reach.size(),
                report["beams_per_ring"].get<int>());
    for (const auto& ring : rings) {
      std::printf(" %+.0f deg reaches %.2f m;", ring["elevation_deg"].get<double>(),
                  ring["reach_m"].get<double>());
    }
    std::printf(
        "\nresets: %.1f %% of %d draws reachable within %d steps at %.2f m/s (mean path "
        "%.2f x the straight line), %.1f %% fell back to the file's layout\n",
        100 * f.feasible, options->samples, spec.episode.max_steps, options->speed, f.mean_detour,
        100 * f.fallback);
  });
}

}  // namespace usv::cli

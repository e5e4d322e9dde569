// usv scenario check: validate a scenario file and report what its episodes look like; with a
// generator, how often its resets redraw, and a sheet of sample layouts.
#include "cli_support.hpp"
#include "commands.hpp"
#include "layout_sheet.hpp"

#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {
namespace {

struct CheckOptions {
  std::string scenario = "phase2";
  int samples = 500;
  std::string file;
  double speed = 1.0;
  bool json = false;
  std::string picture;
  int panels = 9;
};

// The scenario's obstacles, lidar and reset feasibility, as `scenario check --json` prints it
// (the generator's figures apart, as only a generator has them).
nlohmann::json check_report(const std::string& path, const ScenarioSpec& spec, const BatchEnv& env,
                            const BatchEnv::ResetFeasibility& f, const CheckOptions& o) {
  int counts[3] = {0, 0, 0};
  for (const ObstacleSpec& obstacle : spec.obstacles) ++counts[static_cast<int>(obstacle.kind)];
  const std::vector<float> reach = env.ring_reach();
  nlohmann::json rings = nlohmann::json::array();
  for (std::size_t k = 0; k < reach.size(); ++k) {
    rings.push_back(
        {{"elevation_deg", spec.lidar.ring_elevations[k] * 180 / kPi}, {"reach_m", reach[k]}});
  }
  return {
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
      {"samples", o.samples},
      {"cruise_speed_mps", o.speed},
      {"feasible_fraction", f.feasible},
      {"mean_detour", f.mean_detour},
      {"detoured_fraction", f.detoured},
      {"fallback_fraction", f.fallback},
      {"generator", spec.generator.has_value()}};
}

void print_check(const std::string& path, const ScenarioSpec& spec, const BatchEnv& env,
                 const BatchEnv::ResetFeasibility& f, const nlohmann::json& report,
                 const CheckOptions& o) {
  std::printf("%s (%s): %.0f x %.0f m, %d buoys, %d drums, %d reefs, Hs %.2f m\n",
              spec.name.c_str(), path.c_str(), spec.arena_width, spec.arena_height,
              report["buoys"].get<int>(), report["drums"].get<int>(), report["reefs"].get<int>(),
              spec.water.waves.significant_height);
  std::printf("observation: %d values; lidar %zu rings x %d beams:", env.obs_dim(),
              report["rings"].size(), report["beams_per_ring"].get<int>());
  for (const auto& ring : report["rings"]) {
    std::printf(" %+.0f deg reaches %.2f m;", ring["elevation_deg"].get<double>(),
                ring["reach_m"].get<double>());
  }
  std::printf("\n");
  if (!spec.generator) {
    std::printf(
        "resets: %.1f %% of %d draws reachable within %d steps at %.2f m/s (mean path "
        "%.2f x the straight line, %.1f %% over 1.25 x), %.1f %% fell back to the file's "
        "layout\n",
        100 * f.feasible, o.samples, spec.episode.max_steps, o.speed, f.mean_detour,
        100 * f.detoured, 100 * f.fallback);
  } else {
    std::printf(
        "generator: %d obstacle slots per world, %.1f in use on average; over %d resets %.1f %% "
        "of the layouts drawn "
        "were solvable (start and goal within %d steps at 1 m/s), %.1f %% of resets redrew "
        "their first layout, %.2f layouts per reset, %.1f %% fell back to the file's layout; "
        "mean path %.2f x the straight line, %.1f %% of resets over 1.25 x\n",
        env.num_obstacles(), f.mean_obstacles, o.samples, 100 * f.feasible, spec.episode.max_steps,
        100 * f.redrawn, f.mean_attempts, 100 * f.fallback, f.mean_detour, 100 * f.detoured);
  }
  if (!o.picture.empty()) std::printf("picture: %s\n", o.picture.c_str());
}

void run_check(const CheckOptions& o) {
  const std::string path = resolve_scenario_path(o.file.empty() ? o.scenario : o.file);
  const ScenarioSpec spec = load_scenario_file(path);
  EnvConfig config;
  config.num_worlds = 1;
  const BatchEnv env(spec, config);
  const BatchEnv::ResetFeasibility f = env.reset_feasibility(o.speed, o.samples);
  const nlohmann::json report = check_report(path, spec, env, f, o);
  nlohmann::json extended = report;
  if (spec.generator) {
    extended["redrawn_fraction"] = f.redrawn;
    extended["mean_attempts"] = f.mean_attempts;
    extended["mean_obstacles"] = f.mean_obstacles;
    extended["obstacle_capacity"] = env.num_obstacles();
  }
  if (!o.picture.empty()) {
    std::vector<BatchEnv::WorldLayout> layouts;
    for (int i = 0; i < std::min(o.panels, o.samples); ++i) {
      layouts.push_back(env.draw_layout(static_cast<std::uint32_t>(i), 1));
    }
    save_layout_sheet(spec, layouts, o.picture);
  }
  if (o.json) {
    print_json(extended);
    return;
  }
  print_check(path, spec, env, f, report, o);
}

}  // namespace

void add_scenario_command(CLI::App& app) {
  CLI::App* scenario = app.add_subcommand("scenario", "scenario files (docs/scenario-format.md)");
  scenario->require_subcommand(1);
  auto options = std::make_shared<CheckOptions>();
  CLI::App* check = scenario->add_subcommand(
      "check",
      "validate a scenario; report its obstacles, lidar and the feasibility of its resets");
  check->add_option("--scenario", options->scenario, "scenario name or file")
      ->capture_default_str();
  check->add_option("file", options->file, "scenario name or file (in place of --scenario)");
  check->add_option("--samples,--draws", options->samples, "reset draws to analyse")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  check
      ->add_option("--speed", options->speed,
                   "cruising speed of a good policy [m/s] (Table 2 turns run at 1.0-1.2)")
      ->check(CLI::Range(0.05, 5.0))
      ->capture_default_str();
  check->add_flag("--json", options->json, "print JSON");
  check->add_option("--picture", options->picture,
                    "write a sheet of sample reset layouts (.svg or .png)");
  check->add_option("--panels", options->panels, "layouts on the --picture sheet")
      ->check(CLI::Range(1, 36))
      ->capture_default_str();
  check->callback([options] { run_check(*options); });
}

}  // namespace usv::cli

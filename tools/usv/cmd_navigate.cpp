// usv navigate: missions across a chart, the global planner's path followed through local
// targets by the policy, pure pursuit or the switching hybrid (Sec. 4.3, Fig. 19;
// docs/navigation.md#usv-navigate).
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "navigate_picture.hpp"
#include "navigate_report.hpp"
#include "usvrl/nav/missions.hpp"

#include "usv/error.hpp"
#include "usv/scenario.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

namespace usv::cli {
namespace {

struct Options {
  std::string map;
  std::string policy;
  std::string scenario = "phase2";
  int missions = 10;
  std::uint64_t seed = 1;
  int threads = 2;
  std::string controller = "policy";
  bool from_map = false;
  double min_distance = 300;
  rl::nav::NavigationSettings settings;
  std::string picture;
  int picture_missions = 6;
  std::string record;
  int record_mission = 0;
  bool json = false;
  bool quiet = false;
};

// A line with the missions ended and an ETA on a terminal (stderr), nothing in CI or --quiet.
class Progress {
 public:
  Progress(bool quiet, std::string what)
      : shown_(!quiet && isatty(fileno(stderr)) != 0 && std::getenv("CI") == nullptr),
        what_(std::move(what)) {}
  void operator()(int ended, int missions, std::int64_t step, std::int64_t longest) {
    if (!shown_) return;
    const double spent = std::chrono::duration<double>(clock::now() - start_).count();
    // every running mission ends by its budget at the latest
    const double eta = step > 0 ? spent / step * static_cast<double>(longest - step) : 0;
    std::fprintf(stderr,
                 "\rusv navigate: %s: %d/%d missions ended, action %lld, %.0f s, ETA <= %.0f s   ",
                 what_.c_str(), ended, missions, static_cast<long long>(step), spent, eta);
    if (ended == missions) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  bool shown_;
  std::string what_;
  clock::time_point start_ = clock::now();
};

std::vector<rl::nav::ControllerKind> controllers_of(const std::string& name) {
  if (name == "all") {
    return {rl::nav::ControllerKind::kPolicy, rl::nav::ControllerKind::kPursuit,
            rl::nav::ControllerKind::kSwitching};
  }
  const auto kind = rl::nav::parse_controller(name);
  if (!kind) {
    throw InputError("--controller: \"" + name + "\" is none of policy, pursuit, switching, all");
  }
  return {*kind};
}

// The controllers named, checked against the policy file and the mission to record.
std::vector<rl::nav::ControllerKind> checked_controllers(const Options& o, bool& needs_policy) {
  const std::vector<rl::nav::ControllerKind> controllers = controllers_of(o.controller);
  needs_policy = false;
  for (auto k : controllers) needs_policy |= k != rl::nav::ControllerKind::kPursuit;
  if (needs_policy && o.policy.empty()) {
    throw InputError("--policy: the " + o.controller + " controller needs a policy file");
  }
  if (o.record_mission >= o.missions) {
    throw InputError("--record-mission: " + std::to_string(o.record_mission) +
                     " is not one of the " + std::to_string(o.missions) + " missions");
  }
  return controllers;
}

struct PlannedMissions {
  std::vector<rl::nav::PlannedMission> missions;
  double seconds = 0;  // drawing and planning them
};

// The missions, each a pure function of (seed, index), planned on `grid`.
PlannedMissions plan_missions(const Options& o, const ChartSpec& chart,
                              const rl::nav::OccupancyGrid& grid) {
  rl::nav::GlobalPlanner planner(grid);
  rl::nav::MissionSettings mission_settings;
  mission_settings.min_distance = o.min_distance;
  PlannedMissions planned;
  for (int m = 0; m < o.missions; ++m) {
    const auto t0 = std::chrono::steady_clock::now();
    planned.missions.push_back(
        o.from_map ? rl::nav::chart_mission(chart, planner, o.seed, m, mission_settings)
                   : rl::nav::draw_mission(chart, grid, planner, o.seed, m, mission_settings));
    planned.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  return planned;
}

// One controller over every mission (`run_options`: all but the controller); its summary joins
// `out` (and its table is printed, without --json).
rl::nav::NavigationRun run_controller(const Options& o, rl::nav::ControllerKind kind,
                                      rl::nav::RunOptions run_options, const ChartSpec& chart,
                                      const ScenarioSpec& base, const rl::nav::OccupancyGrid& grid,
                                      const PlannedMissions& planned,
                                      rl::PolicyController* controller, bool alone,
                                      nlohmann::ordered_json& out) {
  run_options.settings.controller = kind;
  Progress progress(o.quiet || o.json, rl::nav::controller_name(kind));
  const auto t0 = std::chrono::steady_clock::now();
  rl::nav::NavigationRun run =
      rl::nav::run_missions(chart, base, grid, planned.missions,
                            kind == rl::nav::ControllerKind::kPursuit ? nullptr : controller,
                            run_options, std::ref(progress));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the first plans were made while drawing: count their time with the run's replans
  for (std::size_t m = 0; m < run.missions.size(); ++m) {
    run.missions[m].planning_seconds += planned.seconds / o.missions;
  }
  const rl::nav::NavigationSummary summary = rl::nav::summarize(run.missions);
  if (alone) {
    out["controller"] = rl::nav::controller_name(kind);
    out.update(navigation_json(summary, run));
  } else {
    out["controllers"][rl::nav::controller_name(kind)] = navigation_json(summary, run);
  }
  if (!o.json) {
    std::printf("\n%s controller%s\n", rl::nav::controller_name(kind),
                kind == rl::nav::ControllerKind::kPursuit ? "" : (" (" + o.policy + ")").c_str());
    print_navigation_table(summary, run, seconds);
  }
  return run;
}

// What follows the controllers' tables: their comparison, the picture and the replay.
void finish_navigate(const Options& o, const ChartSpec& chart, const std::string& scenario_path,
                     std::vector<rl::nav::NavigationRun>& runs, nlohmann::ordered_json& out) {
  if (runs.size() == 3) {
    const int avoided = uncharted_collisions_avoided(runs[1], runs[0]);
    out["pursuit_uncharted_collisions_policy_arrived"] = avoided;
    if (!o.json) {
      std::printf(
          "\nmissions where pursuit alone hit an uncharted obstacle and the policy "
          "arrived: %d of %d\n",
          avoided, o.missions);
    }
  }
  if (!o.picture.empty()) {
    save_navigation_picture(chart, runs.front(), o.picture_missions, o.picture);
    if (!o.json) std::printf("picture: %s\n", o.picture.c_str());
  }
  if (!o.record.empty()) {
    rl::nav::MissionReplay& replay = runs.front().replay;
    replay.map = std::filesystem::absolute(o.map).string();
    replay.scenario = std::filesystem::absolute(scenario_path).string();
    rl::nav::save_replay(replay, o.record);
    if (!o.json) {
      std::printf("replay of mission %d (%zu actions): %s (usv view --replay %s)\n",
                  o.record_mission, replay.steps.size(), o.record.c_str(), o.record.c_str());
    }
  }
  if (o.json) std::printf("%s\n", out.dump().c_str());
}

void run_navigate(const Options& o) {
  bool needs_policy = false;
  const std::vector<rl::nav::ControllerKind> controllers = checked_controllers(o, needs_policy);
  const ChartSpec chart = load_chart_file(o.map);
  const std::string scenario_path = resolve_scenario_path(o.scenario);
  const ScenarioSpec base = load_scenario_file(scenario_path);
  std::unique_ptr<rl::Policy> policy;
  std::unique_ptr<rl::PolicyController> controller;
  if (needs_policy) {
    policy = std::make_unique<rl::Policy>(rl::load_policy(o.policy, describe(base).obs_dim));
    controller = std::make_unique<rl::PolicyController>(*policy, o.threads, o.policy);
  }

  // the planner's grid, then the missions
  rl::nav::GridSettings grid_settings = o.settings.grid;
  grid_settings.hull_half_width = 0.5 * base.vessel.hull.beam;
  const rl::nav::OccupancyGrid grid(chart, grid_settings);
  const PlannedMissions planned = plan_missions(o, chart, grid);

  nlohmann::ordered_json out = {{"map", o.map},
                                {"missions", o.missions},
                                {"source", o.from_map ? "map" : "random"},
                                {"seed", o.seed},
                                {"scenario", base.name}};
  if (!o.json) {
    std::printf(
        "%s (%s): %d %s missions, seed %llu, scenario %s; missions drawn and planned in "
        "%.2f s\n",
        chart.name.c_str(), o.map.c_str(), o.missions, o.from_map ? "chart" : "random",
        static_cast<unsigned long long>(o.seed), base.name.c_str(), planned.seconds);
  }
  rl::nav::RunOptions run_options;
  run_options.settings = o.settings;
  run_options.settings.grid = grid_settings;
  run_options.seed = o.seed;
  run_options.threads = o.threads;
  std::vector<rl::nav::NavigationRun> runs;
  for (const rl::nav::ControllerKind kind : controllers) {
    rl::nav::RunOptions options = run_options;
    if (!o.record.empty() && runs.empty()) options.record_mission = o.record_mission;
    runs.push_back(run_controller(o, kind, options, chart, base, grid, planned, controller.get(),
                                  controllers.size() == 1, out));
  }
  finish_navigate(o, chart, scenario_path, runs, out);
}

}  // namespace

void add_navigate_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* nav = app.add_subcommand(
      "navigate",
      "missions across a chart (Sec. 4.3, Fig. 19): the global planner's path, local targets "
      "by pure pursuit, driven by the policy, pursuit alone or the switching hybrid "
      "(docs/navigation.md)");
  nav->add_option("--map", o->map, "chart file (docs/chart-format.md)")->required();
  nav->add_option("--policy", o->policy, "policy file (not needed for --controller pursuit)");
  add_scenario_option(nav, o->scenario,
                      "scenario of the vessel, lidar, reward and episode rules (its own "
                      "obstacles are dropped: the chart is the water)");
  nav->add_option("--missions", o->missions, "missions, one world each")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  add_seed_option(nav, o->seed, "seed of the missions, the uncharted draws and the env");
  add_threads_option(nav, o->threads);
  nav->add_option("--controller", o->controller, "policy | pursuit | switching | all")
      ->capture_default_str();
  nav->add_flag("--missions-from-map", o->from_map,
                "the chart's [[mission]]s in turn instead of random ones");
  nav->add_option("--min-distance", o->min_distance,
                  "random missions: start to goal at least this far [m]")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  rl::nav::NavigationSettings& s = o->settings;
  nav->add_option("--cell", s.grid.cell, "planner grid cell [m]")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  nav->add_option("--margin", s.grid.margin, "water the plan keeps beyond the hull's side [m]")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  nav->add_option("--look-ahead-min", s.pursuit.look_ahead_min, "look-ahead L0 [m]")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  nav->add_option("--look-ahead-gain", s.pursuit.look_ahead_gain, "look-ahead per speed [s]")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  nav->add_option("--look-ahead-max", s.pursuit.look_ahead_max, "look-ahead cap [m]")
      ->check(CLI::Range(0.5, 100.0))
      ->capture_default_str();
  nav->add_option("--replan-distance", s.replan_distance, "cross-track that replans [m]")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  nav->add_option("--switching-range", s.switching_range,
                  "switching: the policy drives while a return is nearer [m]")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  nav->add_option("--switching-hold", s.switching_hold,
                  "switching: the policy keeps the helm this long after [s]")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  nav->add_option("--picture", o->picture,
                  "Fig. 19-like picture (.svg or .png): the chart, paths, targets, tracks and "
                  "insets of the encounters");
  nav->add_option("--picture-missions", o->picture_missions, "missions drawn in full")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  nav->add_option("--record", o->record, "write a replay of one mission (usv view --replay)");
  nav->add_option("--record-mission", o->record_mission, "the mission --record writes")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  nav->add_flag("--json", o->json, "print one JSON object");
  nav->add_flag("--quiet", o->quiet, "no progress line");
  nav->callback([o] {
    if (o->settings.pursuit.look_ahead_max < o->settings.pursuit.look_ahead_min) {
      throw InputError("--look-ahead-max: below --look-ahead-min");
    }
    run_navigate(*o);
  });
}

}  // namespace usv::cli

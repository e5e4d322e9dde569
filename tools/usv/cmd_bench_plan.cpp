// usv bench plan: the global planner's grid build and planning time on a chart, one thread
// (python-free-bench/support/plan_timing.hpp; docs/benchmarks.md#global-planner).
#include "cli_support.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/plan_timing.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_bench_plan_command(CLI::App& bench) {
  struct Options {
    std::string map = std::string(USV_SCENARIO_DIR) + "/maps/harbour.toml";
    double cell = 0.5;
    double margin = 1.0;
    int pairs = 7;
    int builds = 3;
    double min_distance = 300;
    long long seed = 1;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "plan",
      "global planner on one thread: occupancy-grid build, then A* and smoothing between random "
      "free points far apart (median)");
  cmd->add_option("--map", o->map, "chart file")->capture_default_str();
  cmd->add_option("--cell", o->cell, "grid cell [m]")
      ->check(CLI::Range(0.05, 100.0))
      ->capture_default_str();
  cmd->add_option("--margin", o->margin, "water kept beyond the hull's side [m]")
      ->check(CLI::Range(0.0, 100.0))
      ->capture_default_str();
  cmd->add_option("--pairs", o->pairs, "start-goal pairs planned")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  cmd->add_option("--builds", o->builds, "grid builds timed")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--min-distance", o->min_distance, "least start-goal distance [m]")
      ->check(CLI::Range(0.0, 1e5))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the pairs")->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const ChartSpec chart = load_chart_file(o->map);
    rl::nav::GridSettings settings;
    settings.cell = o->cell;
    settings.margin = o->margin;
    const bench::PlanTiming t = bench::measure_planning(
        chart, settings, o->builds, o->pairs, o->min_distance, static_cast<std::uint64_t>(o->seed));
    if (o->json) {
      print_json({{"map", o->map},
                  {"cell_m", o->cell},
                  {"grid", {t.nx, t.ny}},
                  {"build_s", t.build_seconds},
                  {"pairs", t.pairs},
                  {"unreachable", t.unreachable},
                  {"plan_s", t.plan_seconds},
                  {"max_plan_s", t.max_plan_seconds},
                  {"median_expanded", t.median_expanded},
                  {"mean_length_m", t.mean_length},
                  {"mean_straight_m", t.mean_straight},
                  {"threads", 1},
                  {"machine", bench::machine_description()}});
      return;
    }
    std::printf(
        "%s\n%s, %.2f m cells (%d x %d), one thread: grid build %.3f s (median of %d); plan "
        "%.3f s median, %.3f s max over %d pairs >= %.0f m apart (%lld cells expanded, median; "
        "paths %.0f m for %.0f m straight; %d unreachable pairs skipped)\n",
        bench::machine_description().c_str(), o->map.c_str(), o->cell, t.nx, t.ny, t.build_seconds,
        o->builds, t.plan_seconds, t.max_plan_seconds, t.pairs, o->min_distance, t.median_expanded,
        t.mean_length, t.mean_straight, t.unreachable);
  });
}

}  // namespace usv::cli

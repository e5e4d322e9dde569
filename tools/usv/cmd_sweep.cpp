// usv sweep: a policy over a grid of wave levels and lidar noise variances, as one batch.
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "method.hpp"
#include "sweep.hpp"
#include "usvrl/eval/evaluate_ranks.hpp"

#include "usv/scenario.hpp"
#include "usv/water.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace usv::cli {

namespace {

struct SweepOptions {
  std::string scenario = "test";
  MethodOptions method;
  std::string levels = "I,II,III";
  std::string noise = "0,0.05,0.5,1.0";
  std::string vessels;
  std::string latency;
  std::string vessel_spread;
  int episodes = 100;
  std::uint64_t seed = 1;
  int threads = 2;
  std::string out;
  std::vector<std::string> overrides;
};

SweepGrid grid_of(const SweepOptions& o) {
  SweepGrid grid;
  grid.levels = parse_level_list(o.levels, "--levels");
  grid.noise = parse_noise_list(o.noise, "--noise");
  if (!o.vessels.empty()) grid.vessels = parse_vessel_list(o.vessels, "--vessels");
  if (!o.latency.empty()) grid.latency = parse_latency_list(o.latency, "--latency");
  if (!o.vessel_spread.empty()) {
    grid.vessel_spread = parse_spread_list(o.vessel_spread, "--vessel-spread");
  }
  return grid;
}

void print_sweep(const std::vector<rl::EvalResult>& results, const SweepGrid& grid,
                 const std::string& out) {
  std::printf("%-6s %9s %7s %8s %6s %9s %10s %6s %8s   %s\n", "level", "noise m2", "vessels",
              "delay ms", "spread", "success", "collision", "lost", "diverged", "success 95 % CI");
  for (const rl::EvalResult& r : results) {
    std::printf("%-6s %9g %7d %8ld %6g %9d %10d %6d %8d   [%.1f, %.1f] %%\n",
                wave_level_name(r.cell.wave_level).c_str(), r.cell.noise_variance, r.cell.vessels,
                std::lround(1000 * std::max(0.0, r.cell.latency)),
                std::max(0.0, r.cell.vessel_spread), r.success, r.collision, r.lost, r.diverged,
                100 * r.success_ci.low, 100 * r.success_ci.high);
  }
  std::printf("wrote %s/sweep.csv, outcomes_by_noise.svg, success_heatmap.svg%s%s%s\n", out.c_str(),
              grid.vessels.size() > 1 ? ", outcomes_by_vessels.svg" : "",
              grid.latency.size() > 1 ? ", outcomes_by_latency.svg" : "",
              grid.vessel_spread.size() > 1 ? ", outcomes_by_vessel_spread.svg" : "");
}

void run_sweep(const SweepOptions& o) {
  const SweepGrid grid = grid_of(o);
  ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(o.scenario), o.overrides);
  const Method method = load_method(o.method, scenario, o.threads);
  rl::EvalSpec spec;
  spec.episodes = o.episodes;
  spec.seed = o.seed;
  spec.threads = o.threads;
  // under mpirun each rank evaluates a block of the cells; rank 0 writes (docs/distributed.md)
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  const std::vector<rl::EvalResult> results =
      rl::evaluate_cells_over_ranks(scenario, *method.controller, sweep_cells(grid), spec, comm);
  if (!comm.root()) return;
  const std::string label =
      method.policy ? std::filesystem::path(o.method.policy).filename().string() : method.name;
  write_sweep(o.out, grid, results, label);
  std::printf("%s on %s, %d episodes per cell, seed %llu\n", method.description.c_str(),
              scenario.name.c_str(), o.episodes, static_cast<unsigned long long>(o.seed));
  print_sweep(results, grid, o.out);
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "evaluate a policy or the DWA planner on every (wave level, lidar noise) cell of a grid, all "
      "cells as worlds "
      "of one batch; writes DIR/sweep.csv, DIR/outcomes_by_noise.svg, DIR/success_heatmap.svg");
  add_scenario_option(sweep, o->scenario);
  add_method_options(sweep, o->method);
  sweep->add_option("--levels", o->levels, "wave levels, comma-separated (calm, I, II, III)")
      ->capture_default_str();
  sweep->add_option("--noise", o->noise, "lidar noise variances [m^2], comma-separated")
      ->capture_default_str();
  sweep->add_option("--vessels", o->vessels,
                    "traffic vessels per world at most, comma-separated, e.g. 0,1,2,4: a density "
                    "axis (the first vessels of the scenario's draw; default all of them)");
  sweep->add_option("--latency", o->latency,
                    "sensing delays [s] of the whole observation, comma-separated, e.g. "
                    "0,0.1,0.2,0.4: a latency axis (docs/environment.md#timing; default the "
                    "scenario's [timing])");
  sweep->add_option(
      "--vessel-spread", o->vessel_spread,
      "vessel spreads, comma-separated, e.g. 0,0.1,0.2,0.3: each cell's vessel factors "
      "(thrust, damping, mass, nozzle, jet lag) drawn per episode within 1 +- spread, in place "
      "of the scenario's [vessel_variation] (docs/environment.md#vessel-variation)");
  add_episodes_option(sweep, o->episodes, 1000000, "episodes per cell");
  add_seed_option(sweep, o->seed);
  add_threads_option(sweep, o->threads);
  add_out_option(sweep, o->out);
  add_scenario_overrides(sweep, o->overrides);
  sweep->callback([o] { run_sweep(*o); });
}

}  // namespace usv::cli

#pragma once
// usv sweep: a grid of (wave level, lidar noise variance) cells evaluated as one batch, its CSV
// and its pictures (the paper's Fig. 18, and a level x noise heat map).

#include "usvrl/eval/evaluate.hpp"
#include "usvrl/policy/controller.hpp"

#include "usv/scenario.hpp"

#include <string>
#include <vector>

namespace usv::cli {

struct SweepGrid {
  std::vector<int> levels;          // wave levels 0..3
  std::vector<double> noise;        // lidar noise variances [m^2]
  std::vector<int> vessels{-1};     // traffic vessels per world at most (-1: the scenario's)
  std::vector<double> latency{-1};  // [s] sensing delays of the observation (-1: the scenario's)
  std::vector<double> vessel_spread{-1};  // [-] of the vessel factors (-1: the scenario's)
};

/// Parses "I,II,III" (any form parse_wave_level takes) and "0,0.05,0.5,1.0"; InputError naming
/// `option` and the bad item.
std::vector<int> parse_level_list(const std::string& text, const std::string& option);
std::vector<double> parse_noise_list(const std::string& text, const std::string& option);
/// Parses "0,1,2,4": vessel counts in [0, kMaxTrafficVessels].
std::vector<int> parse_vessel_list(const std::string& text, const std::string& option);

/// Parses "0,0.1,0.2,0.4": sensing delays [s] in [0, kMaxObservationDelay].
std::vector<double> parse_latency_list(const std::string& text, const std::string& option);
/// Parses "0,0.1,0.2,0.3": vessel spreads in [0, kMaxVesselSpread].
std::vector<double> parse_spread_list(const std::string& text, const std::string& option);

/// The grid's cells, level-major: cell (i, j, k, l, m) is levels[i] with noise[j], vessels[k],
/// latency[l] and vessel_spread[m].
std::vector<rl::EvalCell> sweep_cells(const SweepGrid& grid);

/// Every cell of the grid, evaluated as one batch (rl::evaluate_cells), in sweep_cells order.
std::vector<rl::EvalResult> run_sweep(const ScenarioSpec& scenario, rl::Controller& controller,
                                      const SweepGrid& grid, const rl::EvalSpec& spec);

/// The results as CSV text, one row per cell (docs/cli.md#policies-and-evaluation).
std::string sweep_csv(const std::vector<rl::EvalResult>& results);

/// DIR/sweep.csv, DIR/outcomes_by_noise.svg (one panel of success, collision and lost bars with
/// their 95 % intervals per wave level, like Fig. 18) and DIR/success_heatmap.svg, both at the
/// first vessel count, with several vessel counts DIR/outcomes_by_vessels.svg (the same bars
/// by vessel count, at the first noise variance) and with several latencies
/// DIR/outcomes_by_latency.svg and with several spreads DIR/outcomes_by_vessel_spread.svg (each
/// at the first value of the other axes), each written atomically. `method` titles the
/// pictures.
void write_sweep(const std::string& dir, const SweepGrid& grid,
                 const std::vector<rl::EvalResult>& results, const std::string& method);

}  // namespace usv::cli

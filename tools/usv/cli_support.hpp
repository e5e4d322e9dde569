#pragma once
// Helpers shared by the subcommands.

#include "usvrl/eval/statistics.hpp"

#include "usv/model.hpp"
#include "usv/trials.hpp"
#include "usv/vessel.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace usv::cli {

/// Relative error of `ours` against `reference`.
inline double relative_error(double ours, double reference) {
  return (ours - reference) / reference;
}

/// The reference trials: the paper's tables when `path` is "paper", a CSV file otherwise.
TrialData load_trials(const std::string& path);

/// A calm-water model of the vessel file at `path`.
Model calm_model(const VesselSpec& vessel);

/// Prints JSON with a trailing newline.
void print_json(const nlohmann::json& value);

/// The outcome table of usv eval and usv navigate: a header naming what is counted
/// ("episodes", "missions"), then a row per outcome with its count, share of `total` and Wilson
/// interval.
void print_outcome_header(const char* counted);
void print_outcome_row(const char* outcome, int count, int total, const rl::Interval& ci);

}  // namespace usv::cli

namespace usv::cli {

/// Runs the braking trials of `data` on `model`; JSON per `usv maneuver braking --json`.
nlohmann::json braking_report(const Model& model, const TrialData& data);

/// Runs the turning trials of `data` with the given approach speeds; JSON per
/// `usv maneuver turning --json`.
nlohmann::json turning_report(const Model& model, const TrialData& data,
                              const std::vector<double>& approach_speeds);

/// Prints a report of braking_report or turning_report as a table.
void print_braking_table(const nlohmann::json& report);
void print_turning_table(const nlohmann::json& report);

}  // namespace usv::cli

namespace usv::cli {

/// `--set 'TABLE.KEY = VALUE'` (repeatable): TOML merged over the scenario file(s) before they are
/// validated (load_scenario_file), e.g. `--set 'lidar.rings_deg = [1]'` for a single-line lidar,
/// or `--set @FILE` for an overlay file such as `@realism/rtk`.
inline void add_scenario_overrides(CLI::App* command, std::vector<std::string>& overrides) {
  command->add_option("--set", overrides,
                      "scenario override, one TOML line such as 'lidar.rings_deg = [1]', or @FILE "
                      "for an overlay of tables such as @realism/rtk (repeatable; "
                      "docs/scenario-format.md)");
}

}  // namespace usv::cli

#pragma once
// usv report's traffic section (docs/traffic.md): the traffic curriculum's policy beside the
// open-sea policy, velocity obstacles, DWA with the traffic's predicted motion and the scripted
// expert, on every Imazu case and single encounter of scenarios/traffic/, with 95 % intervals,
// COLREG compliance, a table and pictures.

#include "command_runner.hpp"
#include "report_generalization.hpp"
#include "report_progress.hpp"
#include "usvrl/dist/communicator.hpp"

#include <string>
#include <vector>

namespace usv::cli {

struct TrafficPlan {
  std::string runs, out;        // run folder (the traffic training) and report folder
  std::string open_sea_policy;  // the generalization section's open-sea policy
  std::string phase_steps;      // --phase-steps of the traffic curriculum; empty: its own
  int worlds = 0;               // 0: the curriculum's
  int demo_episodes = 0;        // 0: the curriculum's
  int episodes = 100;           // per method and file
  bool quick = false;           // three files instead of all 27, and `test` alone of static water
  std::string threads;          // " --threads T"
  int jobs = 2;
  bool resume = false;
  // static water: the traffic policy on test and scenarios/eval/ beside the open-sea policy's
  // outcomes there (the generalization section's, at its episodes and seed 77)
  int static_episodes = 300;
  std::vector<LayoutOutcome> open_sea_static;
};

/// One method on one scenario file: a `usv eval --json`'s counts and encounters.
struct TrafficOutcome {
  std::string method, file;  // file: "case01" ... or "head-on" ...
  bool imazu = false;
  int episodes = 0, success = 0, collision = 0, lost = 0;
  int vessel_collisions = 0, encounters = 0, compliant = 0;
};

struct TrafficSection {
  std::vector<std::string> methods, files;  // in table order
  std::vector<TrafficOutcome> outcomes;
  double train_seconds = 0;
  std::string bars, encounters;  // picture file names in the report folder
  int episodes = 0;
  // static water, by layout: the traffic policy's outcomes and the open-sea policy's
  std::vector<LayoutOutcome> traffic_static, open_sea_static;
};

/// Trains the traffic curriculum (seed 1) and evaluates every method on every file (seed 1);
/// every rank takes its share of the commands, every rank returns the section.
TrafficSection run_traffic(CommandRunner& usv, const rl::dist::Communicator& comm,
                           const TrafficPlan& plan, Progress& progress);

/// The section of report.md.
std::string traffic_markdown(const TrafficSection& section);

}  // namespace usv::cli

#pragma once
// What `usv report` measured, and its rendering: report.md and evaluation.csv. The run itself
// (which commands, in which order) is cmd_report.cpp.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace usv::cli {

/// One `usv eval --json`.
struct Evaluation {
  std::string method;
  int seed = 0;  // 0: a planner
  nlohmann::json result;
  std::string scenario = "test";
};

/// All seeds of a method as one sample of episodes.
struct Pooled {
  int episodes = 0, success = 0, collision = 0, lost = 0, reef = 0, diverged = 0;
};
Pooled pool(const std::vector<Evaluation>& evaluations, const std::string& method);

struct ReportSummary {
  std::string out, machine;
  bool quick = false;
  int seeds = 0, jobs = 0, episodes = 0;
  std::uint64_t eval_seed = 0;
  double seconds = 0;                           // the whole report
  nlohmann::json braking, turning;              // usv maneuver ... --json
  std::vector<std::string> trained;             // trained methods, in report order
  std::map<std::string, double> train_seconds;  // per trained method, summed over its seeds
  std::vector<std::string> methods;             // the compared methods
  std::vector<Evaluation> evaluations;          // of the test scenario
  std::vector<Evaluation> recipe;  // the paper recipe's seeds on phase 2 and test, seed 77
  int best_seed = 1;               // of ppo-demo, whose policy the sweep and the trajectories use
  std::vector<std::string> commands;
};

/// A training the report ran before with this very command: its folder holds the command
/// (report_command.txt), the run's policy and metrics (--resume keeps it instead of training
/// again).
bool finished_before(const std::string& dir, const std::string& command);

/// report.md: the tables, the pictures' links and the commands, in Markdown.
std::string report_markdown(const ReportSummary& r);

/// evaluation.csv: one row per evaluation.
std::string evaluation_csv(const std::vector<Evaluation>& evaluations);

}  // namespace usv::cli

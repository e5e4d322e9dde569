#pragma once
// usv report's trained methods (ppo, ppo-demo, its paper recipe, sac, ppo-demo with the
// single-line lidar): the paper curriculum's trainings over seeds, and the test of every policy
// and of DWA. The report around them is cmd_report.cpp.

#include "command_runner.hpp"
#include "report_document.hpp"
#include "report_progress.hpp"
#include "usvrl/dist/communicator.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace usv::cli {

/// The budget of one report: the paper's in full, a few thousand steps with --quick.
struct Budget {
  std::string phase_steps;  // --phase-steps of usv train; empty: the paper's 100k + 200k
  int demo_episodes = 200;  // expert episodes per phase
  int episodes = 100;       // evaluation episodes per policy and per sweep cell
  std::uint64_t eval_seed = 1000;
};

/// A trained method: how `usv train` is called for it, and how its policy is evaluated.
struct TrainedMethod {
  std::string name;       // row label and run-folder prefix
  std::string train;      // usv train options beyond the curriculum, seed and folder
  std::string overrides;  // --set options shared by train and eval
};

/// The trained methods, in report order.
const std::vector<TrainedMethod>& trained_methods();

struct MethodsPlan {
  std::string runs;  // folder of the training runs
  int seeds = 3;     // per trained method
  int threads = 2;   // of every command; a training has threads / jobs
  int jobs = 2;      // commands at a time
  bool resume = false;
  Budget budget;
};

/// " --threads T": the threads of every command but the trainings.
std::string threads_option(const MethodsPlan& plan);

/// The options every test of a policy on the test scenario shares: episodes, seed and threads.
std::string eval_options(const MethodsPlan& plan);

/// The trainings of every method: their folders, seed after seed, and the commands --resume kept
/// (as report.md lists them).
struct MethodRuns {
  std::map<std::string, std::vector<std::string>> runs;  // method -> run folders
  std::vector<std::string> kept;
};

/// The test scenario's evaluations of every trained policy, then DWA's; and the paper recipe's
/// own test (issue 12) on phase 2 and the test scenario.
struct MethodTests {
  std::vector<Evaluation> evaluations, recipe;
};

/// The paper curriculum of every trained method and seed; every rank takes its share of the
/// trainings, rank 0 records each one's command in its folder (report_command.txt).
MethodRuns train_methods(CommandRunner& usv, const rl::dist::Communicator& comm,
                         const MethodsPlan& plan, Progress& progress);

/// Evaluates every policy of `trained` and DWA; every rank takes its share of the commands,
/// every rank returns every result.
MethodTests test_methods(CommandRunner& usv, const rl::dist::Communicator& comm,
                         const MethodsPlan& plan, const MethodRuns& trained, Progress& progress);

}  // namespace usv::cli

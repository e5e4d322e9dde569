// usv report's trained methods: their trainings and tests (report_methods.hpp).
#include "report_methods.hpp"

#include "usv/files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

std::string folder_name(const std::string& method) {
  std::string name = method;
  std::replace(name.begin(), name.end(), ' ', '-');
  return name;
}

}  // namespace

const std::vector<TrainedMethod>& trained_methods() {
  static const std::vector<TrainedMethod> methods = {
      {"ppo", "--algo ppo", ""},
      {"ppo-demo", "--algo ppo-demo", ""},
      // Table 3's recipe with the paper's demo mode (docs/learner.md#the-papers-recipe)
      {"ppo-demo paper recipe", "--algo ppo-demo --profile paper --demo-mode paper", ""},
      {"sac", "--algo sac", ""},
      {"ppo-demo single-line", "--algo ppo-demo", "--set 'lidar.rings_deg = [1]'"},
  };
  return methods;
}

std::string threads_option(const MethodsPlan& plan) {
  return " --threads " + std::to_string(plan.threads);
}

std::string eval_options(const MethodsPlan& plan) {
  return " --episodes " + std::to_string(plan.budget.episodes) + " --seed " +
         std::to_string(plan.budget.eval_seed) + threads_option(plan);
}

MethodRuns train_methods(CommandRunner& usv, const rl::dist::Communicator& comm,
                         const MethodsPlan& plan, Progress& progress) {
  const Budget& budget = plan.budget;
  const std::string curriculum =
      "train --curriculum paper" +
      (budget.phase_steps.empty() ? "" : " --phase-steps " + budget.phase_steps);
  MethodRuns trained;
  std::vector<std::string> trainings, training_dirs;
  // trainings run `jobs` at a time with their share of the threads (a training's bits do not
  // depend on its thread count, docs/distributed.md; --resume compares the whole command)
  const std::string train_threads =
      " --threads " + std::to_string(std::max(1, plan.threads / plan.jobs));
  for (const TrainedMethod& m : trained_methods()) {
    for (int seed = 1; seed <= plan.seeds; ++seed) {
      const std::string dir =
          (fs::path(plan.runs) / (folder_name(m.name) + "-" + std::to_string(seed))).string();
      std::string demo = m.train.find("ppo-demo") != std::string::npos
                             ? " --demo-episodes " + std::to_string(budget.demo_episodes)
                             : "";
      const std::string command =
          curriculum + " " + m.train + demo + (m.overrides.empty() ? "" : " " + m.overrides) +
          " --seed " + std::to_string(seed) + train_threads + " --out " + dir + " --quiet";
      trained.runs[m.name].push_back(dir);
      if (plan.resume && finished_before(dir, command)) {
        trained.kept.push_back("# kept (--resume): usv " + command);
        continue;
      }
      trainings.push_back(command);
      training_dirs.push_back(dir);
    }
  }
  comm.barrier();  // every rank has seen which folders --resume keeps before any is removed
  std::error_code error;
  for (std::size_t i = comm.rank(); i < training_dirs.size(); i += comm.size()) {
    fs::remove_all(training_dirs[i], error);
  }
  usv.run_over_ranks(trainings, plan.jobs, comm, [&](std::size_t done, std::size_t total) {
    progress.stage("trainings", done, total);
  });
  if (comm.root()) {
    for (std::size_t i = 0; i < trainings.size(); ++i) {
      write_file_atomic(training_dirs[i] + "/report_command.txt", trainings[i] + "\n");
    }
  }
  return trained;
}

MethodTests test_methods(CommandRunner& usv, const rl::dist::Communicator& comm,
                         const MethodsPlan& plan, const MethodRuns& trained, Progress& progress) {
  const std::string eval_common = eval_options(plan);
  MethodTests tests;
  std::vector<std::string> eval_commands;
  for (const TrainedMethod& m : trained_methods()) {
    for (int seed = 1; seed <= plan.seeds; ++seed) {
      tests.evaluations.push_back({m.name, seed, {}});
      eval_commands.push_back("eval --scenario test --policy " + trained.runs.at(m.name)[seed - 1] +
                              "/policy.usvpol" + (m.overrides.empty() ? "" : " " + m.overrides) +
                              eval_common + " --json");
    }
  }
  tests.evaluations.push_back({"dwa", 0, {}});
  eval_commands.push_back("eval --scenario test --algo dwa" + eval_common + " --json");
  // the paper recipe's own test (issue 12): 300 episodes of phase 2 and of the test scenario
  for (const char* scenario : {"phase2", "test"}) {
    for (int seed = 1; seed <= plan.seeds; ++seed) {
      tests.recipe.push_back({"ppo-demo paper recipe", seed, {}, scenario});
      eval_commands.push_back("eval --scenario " + std::string(scenario) + " --policy " +
                              trained.runs.at("ppo-demo paper recipe")[seed - 1] +
                              "/policy.usvpol --episodes " +
                              std::to_string(3 * plan.budget.episodes) + " --seed 77" +
                              threads_option(plan) + " --json");
    }
  }
  progress.begin_stage();
  const std::vector<std::string> outputs = usv.run_over_ranks(
      eval_commands, plan.jobs, comm,
      [&](std::size_t done, std::size_t total) { progress.stage("evaluations", done, total); });
  std::vector<Evaluation>& evaluations = tests.evaluations;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    Evaluation& e = i < evaluations.size() ? evaluations[i] : tests.recipe[i - evaluations.size()];
    e.result = nlohmann::json::parse(outputs[i]);
  }
  return tests;
}

}  // namespace usv::cli

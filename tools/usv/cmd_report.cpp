// usv report: regenerates the reproduction of the paper (docs/results.md) by running the
// documented commands: Tables 1 and 2, the curriculum's reward curves of ppo, ppo-demo and sac
// over seeds (Fig. 12, 14), the 100-episode test of every method (Fig. 15, Table 5), noise
// robustness (Fig. 18), the single-line against the 3-ring lidar (Fig. 12(b)), trajectories
// (Fig. 16), generalization to held-out layouts (issue 13, report_generalization.cpp), and
// traffic under the COLREGs (issue 27, report_traffic.cpp).
// `--quick` runs the same steps at a CI-sized budget.
#include "cli_options.hpp"
#include "command_runner.hpp"
#include "commands.hpp"
#include "report_document.hpp"
#include "report_generalization.hpp"
#include "report_progress.hpp"
#include "report_traffic.hpp"
#include "usvplot/chart.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/dist/communicator.hpp"
#include "usvrl/eval/statistics.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

struct ReportOptions {
  std::string out = "docs/results/report";
  std::string runs = "runs/report";
  bool quick = false;
  int seeds = 3;
  int threads = 2;
  int jobs = 2;
  bool resume = false;
};

// The budget of one report: the paper's in full, a few thousand steps with --quick.
struct Budget {
  std::string phase_steps;  // --phase-steps of usv train; empty: the paper's 100k + 200k
  int demo_episodes = 200;  // expert episodes per phase
  int episodes = 100;       // evaluation episodes per policy and per sweep cell
  std::uint64_t eval_seed = 1000;
};

// A trained method: how `usv train` is called for it, and how its policy is evaluated.
struct TrainedMethod {
  std::string name;       // row label and run-folder prefix
  std::string train;      // usv train options beyond the curriculum, seed and folder
  std::string overrides;  // --set options shared by train and eval
};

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

std::string folder_name(const std::string& method) {
  std::string name = method;
  std::replace(name.begin(), name.end(), ' ', '-');
  return name;
}

// Fig. 15: outcome rates of every method over all its seeds, with 95 % Wilson intervals.
void save_method_bars(const std::vector<std::string>& methods,
                      const std::vector<Evaluation>& evaluations, const std::string& path,
                      const std::string& title) {
  plot::BarChart chart;
  chart.title = title;
  chart.x_label = "method";
  chart.y_label = "episodes (%)";
  chart.categories = methods;
  chart.y_limits = {0.0, 100.0};
  const char* names[3] = {"success", "collision", "lost"};
  const plot::Color colors[3] = {{0.2, 0.6, 0.3}, {0.8, 0.25, 0.2}, {0.55, 0.55, 0.6}};
  for (int k = 0; k < 3; ++k) {
    plot::BarSeries series;
    series.label = names[k];
    series.color = colors[k];
    for (const std::string& m : methods) {
      const Pooled p = pool(evaluations, m);
      const int c = k == 0 ? p.success : k == 1 ? p.collision : p.lost;
      const rl::Interval ci = rl::wilson_interval(c, p.episodes);
      series.values.push_back(100.0 * c / p.episodes);
      series.lower.push_back(100 * ci.low);
      series.upper.push_back(100 * ci.high);
    }
    chart.series.push_back(series);
  }
  plot::save_chart(chart, path);
}

std::string machine_line(int threads) {
  std::ifstream cpu("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(cpu, line)) {
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  }
  const int ranks = rl::dist::Communicator::world().size();
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " cores, " +
         std::to_string(threads) + " threads" +
         (ranks > 1 ? " per rank, " + std::to_string(ranks) + " MPI ranks" : "");
}

void run_report(const ReportOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  Budget budget;
  if (o.quick) {
    budget.phase_steps = "3000,3000";
    budget.demo_episodes = 10;
    budget.episodes = 10;
  }
  std::error_code error;
  fs::create_directories(o.out, error);
  if (error) throw InputError(o.out + ": cannot create the folder: " + error.message());
  fs::create_directories(o.runs, error);
  if (error) throw InputError(o.runs + ": cannot create the folder: " + error.message());
  CommandRunner usv;
  Progress progress;
  // under mpirun the ranks share the trainings and evaluations; rank 0 writes the report
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  const std::string threads = " --threads " + std::to_string(o.threads);
  const std::string eval_common = " --episodes " + std::to_string(budget.episodes) + " --seed " +
                                  std::to_string(budget.eval_seed) + threads;

  // the curriculum of every trained method and seed
  const std::string curriculum =
      "train --curriculum paper" +
      (budget.phase_steps.empty() ? "" : " --phase-steps " + budget.phase_steps);
  std::map<std::string, std::vector<std::string>> runs;  // method -> run folders
  std::vector<std::string> trainings, training_dirs, kept;
  // trainings run `jobs` at a time with their share of the threads (a training's bits do not
  // depend on its thread count, docs/distributed.md; --resume compares the whole command)
  const std::string train_threads = " --threads " + std::to_string(std::max(1, o.threads / o.jobs));
  for (const TrainedMethod& m : trained_methods()) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      const std::string dir =
          (fs::path(o.runs) / (folder_name(m.name) + "-" + std::to_string(seed))).string();
      std::string demo = m.train.find("ppo-demo") != std::string::npos
                             ? " --demo-episodes " + std::to_string(budget.demo_episodes)
                             : "";
      const std::string command =
          curriculum + " " + m.train + demo + (m.overrides.empty() ? "" : " " + m.overrides) +
          " --seed " + std::to_string(seed) + train_threads + " --out " + dir + " --quiet";
      runs[m.name].push_back(dir);
      if (o.resume && finished_before(dir, command)) {
        kept.push_back("# kept (--resume): usv " + command);
        continue;
      }
      trainings.push_back(command);
      training_dirs.push_back(dir);
    }
  }
  comm.barrier();  // every rank has seen which folders --resume keeps before any is removed
  for (std::size_t i = comm.rank(); i < training_dirs.size(); i += comm.size()) {
    fs::remove_all(training_dirs[i], error);
  }
  usv.run_over_ranks(trainings, o.jobs, comm, [&](std::size_t done, std::size_t total) {
    progress.stage("trainings", done, total);
  });
  if (comm.root()) {
    for (std::size_t i = 0; i < trainings.size(); ++i) {
      write_file_atomic(training_dirs[i] + "/report_command.txt", trainings[i] + "\n");
    }
  }

  // the test of every policy and of the planner on the test scenario, and the paper recipe's
  // own test (issue 12): 300 episodes of phase 2 and of the test scenario
  std::vector<Evaluation> evaluations, recipe;
  std::vector<std::string> eval_commands;
  for (const TrainedMethod& m : trained_methods()) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      evaluations.push_back({m.name, seed, {}});
      eval_commands.push_back("eval --scenario test --policy " + runs[m.name][seed - 1] +
                              "/policy.usvpol" + (m.overrides.empty() ? "" : " " + m.overrides) +
                              eval_common + " --json");
    }
  }
  evaluations.push_back({"dwa", 0, {}});
  eval_commands.push_back("eval --scenario test --algo dwa" + eval_common + " --json");
  for (const char* scenario : {"phase2", "test"}) {
    for (int seed = 1; seed <= o.seeds; ++seed) {
      recipe.push_back({"ppo-demo paper recipe", seed, {}, scenario});
      eval_commands.push_back("eval --scenario " + std::string(scenario) + " --policy " +
                              runs["ppo-demo paper recipe"][seed - 1] +
                              "/policy.usvpol --episodes " + std::to_string(3 * budget.episodes) +
                              " --seed 77" + threads + " --json");
    }
  }
  progress.begin_stage();
  const std::vector<std::string> outputs = usv.run_over_ranks(
      eval_commands, o.jobs, comm,
      [&](std::size_t done, std::size_t total) { progress.stage("evaluations", done, total); });
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    Evaluation& e = i < evaluations.size() ? evaluations[i] : recipe[i - evaluations.size()];
    e.result = nlohmann::json::parse(outputs[i]);
  }
  int best_seed = 1, best_success = -1;
  for (const Evaluation& e : evaluations) {
    if (e.method == "ppo-demo" && e.result.at("success").get<int>() > best_success) {
      best_success = e.result.at("success").get<int>();
      best_seed = e.seed;
    }
  }
  const std::string best_policy = runs["ppo-demo"][best_seed - 1] + "/policy.usvpol";
  usv.run_over_ranks(
      {"eval --scenario test --policy " + best_policy + eval_common + " --picture " +
           (fs::path(o.out) / "trajectories_test.svg").string() + " --picture-episodes 4",
       "sweep --scenario test --policy " + best_policy +
           " --levels I,II,III --noise 0,0.05,0.5,1.0 --episodes " +
           std::to_string(budget.episodes) + " --seed " + std::to_string(budget.eval_seed) +
           threads + " --out " + (fs::path(o.out) / "noise").string()},
      o.jobs, comm);
  GeneralizationPlan held_out;
  held_out.runs = o.runs;
  held_out.out = o.out;
  held_out.paper_policy = runs["ppo-demo"][0] + "/policy.usvpol";
  held_out.episodes = 3 * budget.episodes;
  held_out.threads = threads;
  held_out.jobs = o.jobs;
  held_out.resume = o.resume;
  if (o.quick) {
    held_out.phase_steps = "3000,3000,3000";
    held_out.worlds = 64;
    held_out.demo_episodes = budget.demo_episodes;
  }
  const GeneralizationSection generalization = run_generalization(usv, comm, held_out, progress);
  TrafficPlan traffic_plan;
  traffic_plan.runs = o.runs;
  traffic_plan.out = o.out;
  traffic_plan.open_sea_policy = (fs::path(o.runs) / "open-sea-1" / "policy.usvpol").string();
  traffic_plan.episodes = o.quick ? budget.episodes : 100;
  traffic_plan.quick = o.quick;
  traffic_plan.threads = threads;
  traffic_plan.jobs = o.jobs;
  traffic_plan.resume = o.resume;
  traffic_plan.static_episodes = held_out.episodes;
  traffic_plan.open_sea_static = outcomes_of(generalization, generalization.methods.front());
  if (o.quick) {
    traffic_plan.phase_steps = "3000,3000,3000,3000,3000";
    traffic_plan.worlds = 64;
    traffic_plan.demo_episodes = budget.demo_episodes;
  }
  const TrafficSection traffic = run_traffic(usv, comm, traffic_plan, progress);
  if (!comm.root()) return;

  // Tables 1 and 2
  const nlohmann::json braking = nlohmann::json::parse(usv.run("maneuver braking --json"));
  const nlohmann::json turning = nlohmann::json::parse(usv.run("maneuver turning --json"));
  std::map<std::string, double> train_seconds;  // method -> summed wall time of its seeds
  for (const TrainedMethod& m : trained_methods()) {
    for (const std::string& dir : runs[m.name]) {
      const plot::CsvTable metrics = plot::read_csv_table(dir + "/metrics.csv");
      train_seconds[m.name] += metrics.rows.back()[metrics.column("wall_s")];
    }
  }
  const auto runs_of = [&](const std::string& method) {
    std::string list;
    for (const std::string& d : runs[method]) list += (list.empty() ? "" : ",") + d;
    return list;
  };
  for (const char* column : {"mean_return", "success_rate"}) {
    std::string series;
    for (const char* m : {"ppo", "ppo-demo", "ppo-demo paper recipe", "sac"}) {
      series += " --runs " + runs_of(m) + " --label '" + std::string(m) + "'";
    }
    usv.run("plot curves" + series + " --column " + column + " --title 'Curriculum, " +
            std::to_string(o.seeds) + " seeds: mean and min-max' --out " +
            (fs::path(o.out) / ("curves_" + std::string(column) + ".svg")).string());
  }
  usv.run("plot curves --runs " + runs_of("ppo-demo") + " --label '3-ring lidar' --runs " +
          runs_of("ppo-demo single-line") +
          " --label 'single-line lidar' --column mean_return --title 'ppo-demo: 3-ring against "
          "single-line lidar' --out " +
          (fs::path(o.out) / "lidar_curves.svg").string());
  const std::vector<std::string> compared = {"ppo-demo", "ppo-demo paper recipe", "ppo", "sac",
                                             "dwa"};
  save_method_bars(compared, evaluations, (fs::path(o.out) / "test_outcomes.svg").string(),
                   "Test scenario: " + std::to_string(budget.episodes) +
                       " episodes per policy, all seeds pooled (95 % intervals)");

  write_file_atomic((fs::path(o.out) / "evaluation.csv").string(), evaluation_csv(evaluations));

  ReportSummary summary;
  summary.out = o.out;
  summary.machine = machine_line(o.threads);
  summary.quick = o.quick;
  summary.seeds = o.seeds;
  summary.jobs = o.jobs;
  summary.episodes = budget.episodes;
  summary.eval_seed = budget.eval_seed;
  summary.braking = braking;
  summary.turning = turning;
  for (const TrainedMethod& m : trained_methods()) summary.trained.push_back(m.name);
  summary.train_seconds = train_seconds;
  summary.methods = compared;
  summary.evaluations = evaluations;
  summary.recipe = recipe;
  summary.best_seed = best_seed;
  summary.commands = kept;
  summary.commands.insert(summary.commands.end(), usv.log().begin(), usv.log().end());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.seconds = seconds;
  write_file_atomic((fs::path(o.out) / "report.md").string(),
                    report_markdown(summary) + generalization_markdown(generalization) +
                        traffic_markdown(traffic));
  std::printf("wrote %s/report.md and its pictures in %.0f s\n", o.out.c_str(), seconds);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* report = app.add_subcommand(
      "report",
      "regenerate the reproduction of the paper: Tables 1-2, curriculum curves of ppo, ppo-demo "
      "and sac over seeds, the test of every method, noise sweeps, single-line vs 3-ring "
      "lidar, held-out layouts, traffic under the COLREGs; writes OUT/report.md with its "
      "pictures (docs/results.md)");
  report->add_option("--out", o->out, "folder of report.md and its pictures")
      ->capture_default_str();
  report->add_option("--runs", o->runs, "folder of the training runs (policies, metrics)")
      ->capture_default_str();
  report->add_flag("--quick", o->quick,
                   "a CI-sized budget: 3,000 + 3,000 steps, 10 demos, 10 episodes");
  report->add_option("--seeds", o->seeds, "seeds per trained method")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  add_threads_option(report, o->threads, "threads of every command");
  report->add_option("--jobs", o->jobs, "training runs at a time (each with threads / jobs)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  report->add_flag("--resume", o->resume,
                   "keep the trainings in --runs that an earlier report finished with the same "
                   "command (after a change of the code, run without it)");
  report->callback([o] { run_report(*o); });
}

}  // namespace usv::cli

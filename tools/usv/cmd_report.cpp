// usv report: regenerates the reproduction of the paper (docs/results.md) by running the
// documented commands: Tables 1 and 2, the curriculum's reward curves of ppo, ppo-demo and sac
// over seeds (Fig. 12, 14), the 100-episode test of every method (Fig. 15, Table 5), noise
// robustness (Fig. 18), the single-line against the 3-ring lidar (Fig. 12(b)), trajectories
// (Fig. 16), generalization to held-out layouts (issue 13, report_generalization.cpp), traffic
// under the COLREGs (issue 27, report_traffic.cpp) and the deployed boat's delays and sensors
// (issue 29, report_realism.cpp). The trainings and tests of the paper curriculum's methods are
// report_methods.cpp.
// `--quick` runs the same steps at a CI-sized budget.
#include "cli_options.hpp"
#include "command_runner.hpp"
#include "commands.hpp"
#include "report_document.hpp"
#include "report_generalization.hpp"
#include "report_methods.hpp"
#include "report_progress.hpp"
#include "report_realism.hpp"
#include "report_traffic.hpp"
#include "usvplot/chart.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/dist/communicator.hpp"
#include "usvrl/eval/statistics.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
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

MethodsPlan methods_plan(const ReportOptions& o) {
  MethodsPlan plan;
  plan.runs = o.runs;
  plan.seeds = o.seeds;
  plan.threads = o.threads;
  plan.jobs = o.jobs;
  plan.resume = o.resume;
  if (o.quick) {
    plan.budget.phase_steps = "3000,3000";
    plan.budget.demo_episodes = 10;
    plan.budget.episodes = 10;
  }
  return plan;
}

void create_folder(const std::string& path) {
  std::error_code error;
  fs::create_directories(path, error);
  if (error) throw InputError(path + ": cannot create the folder: " + error.message());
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

// The ppo-demo seed of the most successes on the test scenario (the first of a tie).
int best_seed_of(const std::vector<Evaluation>& evaluations) {
  int best_seed = 1, best_success = -1;
  for (const Evaluation& e : evaluations) {
    if (e.method == "ppo-demo" && e.result.at("success").get<int>() > best_success) {
      best_success = e.result.at("success").get<int>();
      best_seed = e.seed;
    }
  }
  return best_seed;
}

// The best policy's trajectories (Fig. 16) and its noise sweep (Fig. 17, 18).
void run_best_policy(CommandRunner& usv, const rl::dist::Communicator& comm, const ReportOptions& o,
                     const MethodsPlan& plan, const std::string& best_policy) {
  usv.run_over_ranks(
      {"eval --scenario test --policy " + best_policy + eval_options(plan) + " --picture " +
           (fs::path(o.out) / "trajectories_test.svg").string() + " --picture-episodes 4",
       "sweep --scenario test --policy " + best_policy +
           " --levels I,II,III --noise 0,0.05,0.5,1.0 --episodes " +
           std::to_string(plan.budget.episodes) + " --seed " +
           std::to_string(plan.budget.eval_seed) + threads_option(plan) + " --out " +
           (fs::path(o.out) / "noise").string()},
      o.jobs, comm);
}

GeneralizationPlan generalization_plan(const ReportOptions& o, const MethodsPlan& plan,
                                       const MethodRuns& trained) {
  GeneralizationPlan held_out;
  held_out.runs = o.runs;
  held_out.out = o.out;
  held_out.paper_policy = trained.runs.at("ppo-demo")[0] + "/policy.usvpol";
  held_out.episodes = 3 * plan.budget.episodes;
  held_out.threads = threads_option(plan);
  held_out.jobs = o.jobs;
  held_out.resume = o.resume;
  if (o.quick) {
    held_out.phase_steps = "3000,3000,3000";
    held_out.worlds = 64;
    held_out.demo_episodes = plan.budget.demo_episodes;
  }
  return held_out;
}

TrafficPlan traffic_plan(const ReportOptions& o, const MethodsPlan& plan,
                         const GeneralizationPlan& held_out,
                         const GeneralizationSection& generalization) {
  TrafficPlan traffic_plan;
  traffic_plan.runs = o.runs;
  traffic_plan.out = o.out;
  traffic_plan.open_sea_policy = (fs::path(o.runs) / "open-sea-1" / "policy.usvpol").string();
  traffic_plan.episodes = o.quick ? plan.budget.episodes : 100;
  traffic_plan.quick = o.quick;
  traffic_plan.threads = threads_option(plan);
  traffic_plan.jobs = o.jobs;
  traffic_plan.resume = o.resume;
  traffic_plan.static_episodes = held_out.episodes;
  traffic_plan.open_sea_static = outcomes_of(generalization, generalization.methods.front());
  if (o.quick) {
    traffic_plan.phase_steps = "3000,3000,3000,3000,3000";
    traffic_plan.worlds = 64;
    traffic_plan.demo_episodes = plan.budget.demo_episodes;
  }
  return traffic_plan;
}

// Per trained method, the wall time of its seeds' trainings summed [s].
std::map<std::string, double> train_seconds(const MethodRuns& trained) {
  std::map<std::string, double> seconds;
  for (const TrainedMethod& m : trained_methods()) {
    for (const std::string& dir : trained.runs.at(m.name)) {
      const plot::CsvTable metrics = plot::read_csv_table(dir + "/metrics.csv");
      seconds[m.name] += metrics.rows.back()[metrics.column("wall_s")];
    }
  }
  return seconds;
}

// The curriculum's reward curves (Fig. 12, 14) and the 3-ring against the single-line lidar's
// (Fig. 12(b)).
void plot_curves(CommandRunner& usv, const ReportOptions& o, const MethodRuns& trained) {
  const auto runs_of = [&](const std::string& method) {
    std::string list;
    for (const std::string& d : trained.runs.at(method)) list += (list.empty() ? "" : ",") + d;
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
}

// Rank 0's part: Tables 1 and 2, the pictures, evaluation.csv and report.md.
void write_report(CommandRunner& usv, const ReportOptions& o, const MethodsPlan& plan,
                  const MethodRuns& trained, const MethodTests& tests, int best_seed,
                  const std::string& sections, std::chrono::steady_clock::time_point start) {
  ReportSummary summary;
  // Tables 1 and 2
  summary.braking = nlohmann::json::parse(usv.run("maneuver braking --json"));
  summary.turning = nlohmann::json::parse(usv.run("maneuver turning --json"));
  summary.train_seconds = train_seconds(trained);
  plot_curves(usv, o, trained);
  summary.methods = {"ppo-demo", "ppo-demo paper recipe", "ppo", "sac", "dwa"};
  save_method_bars(summary.methods, tests.evaluations,
                   (fs::path(o.out) / "test_outcomes.svg").string(),
                   "Test scenario: " + std::to_string(plan.budget.episodes) +
                       " episodes per policy, all seeds pooled (95 % intervals)");

  write_file_atomic((fs::path(o.out) / "evaluation.csv").string(),
                    evaluation_csv(tests.evaluations));

  summary.out = o.out;
  summary.machine = machine_line(o.threads);
  summary.quick = o.quick;
  summary.seeds = o.seeds;
  summary.jobs = o.jobs;
  summary.episodes = plan.budget.episodes;
  summary.eval_seed = plan.budget.eval_seed;
  for (const TrainedMethod& m : trained_methods()) summary.trained.push_back(m.name);
  summary.evaluations = tests.evaluations;
  summary.recipe = tests.recipe;
  summary.best_seed = best_seed;
  summary.commands = trained.kept;
  summary.commands.insert(summary.commands.end(), usv.log().begin(), usv.log().end());
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.seconds = seconds;
  write_file_atomic((fs::path(o.out) / "report.md").string(), report_markdown(summary) + sections);
  std::printf("wrote %s/report.md and its pictures in %.0f s\n", o.out.c_str(), seconds);
}

void run_report(const ReportOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const MethodsPlan plan = methods_plan(o);
  create_folder(o.out);
  create_folder(o.runs);
  CommandRunner usv;
  Progress progress;
  // under mpirun the ranks share the trainings and evaluations; rank 0 writes the report
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  const MethodRuns trained = train_methods(usv, comm, plan, progress);
  const MethodTests tests = test_methods(usv, comm, plan, trained, progress);
  const int best_seed = best_seed_of(tests.evaluations);
  run_best_policy(usv, comm, o, plan,
                  trained.runs.at("ppo-demo")[best_seed - 1] + "/policy.usvpol");
  const GeneralizationPlan held_out = generalization_plan(o, plan, trained);
  const GeneralizationSection generalization = run_generalization(usv, comm, held_out, progress);
  const TrafficSection traffic =
      run_traffic(usv, comm, traffic_plan(o, plan, held_out, generalization), progress);
  const RealismPlan realism_plan{o.out,
                                 (fs::path(o.runs) / "open-sea-1" / "policy.usvpol").string(),
                                 held_out.paper_policy,
                                 held_out.episodes,
                                 threads_option(plan),
                                 o.jobs};
  const RealismSection realism = run_realism(usv, comm, realism_plan, progress);
  if (!comm.root()) return;
  write_report(usv, o, plan, trained, tests, best_seed,
               generalization_markdown(generalization) + traffic_markdown(traffic) +
                   realism_markdown(realism),
               start);
}

}  // namespace

void add_report_command(CLI::App& app) {
  auto o = std::make_shared<ReportOptions>();
  CLI::App* report = app.add_subcommand(
      "report",
      "regenerate the reproduction of the paper: Tables 1-2, curriculum curves of ppo, ppo-demo "
      "and sac over seeds, the test of every method, noise sweeps, single-line vs 3-ring "
      "lidar, held-out layouts, traffic under the COLREGs, the deployed boat's delays and "
      "sensors; writes OUT/report.md with its "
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

// usv eval: a policy file's or the DWA planner's success, collision and lost counts on a
// scenario.
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "encounters_json.hpp"
#include "eval_picture.hpp"
#include "method.hpp"
#include "usvrl/eval/evaluate_ranks.hpp"

#include "usv/scenario.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {
namespace {

// NaN (no successful episode, or one) is not JSON: null
nlohmann::ordered_json number_json(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json interval_json(const rl::Interval& i) {
  return nlohmann::ordered_json::array({number_json(i.low), number_json(i.high)});
}

struct Options {
  std::string scenario = "phase1";
  MethodOptions method;
  int episodes = 100;
  std::uint64_t seed = 1;
  int threads = 2;
  double noise = -1;  // < 0: the scenario's own
  std::string picture;
  int picture_episodes = 4;
  std::vector<std::string> overrides;
  bool json = false;
};

// With traffic, collision_by_kind counts vessels too and an `encounters` object follows the
// outcomes; on a chart, collision_by_chart_kind counts by chart kind (a coastline or a pier has no
// ObstacleKind); without either, the output is as it was before.
void print_json(const std::string& method, const rl::EvalResult& r, bool traffic, bool chart) {
  // ordered: the documented key order (docs/cli.md)
  nlohmann::ordered_json out = {{"method", method},
                                {"episodes", r.episodes},
                                {"success", r.success},
                                {"collision", r.collision},
                                {"lost", r.lost},
                                {"diverged", r.diverged},
                                {"collision_by_kind",
                                 {{"buoy", r.collisions_by_kind[0]},
                                  {"drum", r.collisions_by_kind[1]},
                                  {"reef", r.collisions_by_kind[2]}}},
                                {"mean_return", r.mean_return},
                                {"mean_steps", r.mean_steps},
                                {"success_ci", interval_json(r.success_ci)},
                                {"collision_ci", interval_json(r.collision_ci)},
                                {"lost_ci", interval_json(r.lost_ci)},
                                {"diverged_ci", interval_json(r.diverged_ci)},
                                {"mean_time_s", number_json(r.time_to_goal_s.mean)},
                                {"mean_time_s_ci", interval_json(r.time_to_goal_s.ci)},
                                {"mean_path_m", number_json(r.path_length_m.mean)},
                                {"mean_path_m_ci", interval_json(r.path_length_m.ci)},
                                {"policy_parameters", r.policy_parameters},
                                {"scenario", r.scenario}};
  if (traffic) {
    out["collision_by_kind"]["vessel"] =
        r.collisions_by_kind[static_cast<int>(ObstacleKind::kVessel)];
    out["encounters"] = encounters_json(r.encounters);
  }
  if (chart) {
    nlohmann::ordered_json kinds;
    for (int k = 0; k < kChartKinds; ++k) {
      kinds[chart_kind_name(static_cast<ChartKind>(k))] = r.collisions_by_chart_kind[k];
    }
    out["collision_by_chart_kind"] = kinds;
  }
  std::printf("%s\n", out.dump().c_str());
}

void print_table(const rl::EvalResult& r, double seconds, bool traffic, bool chart) {
  print_outcome_header("episodes");
  print_outcome_row("success", r.success, r.episodes, r.success_ci);
  print_outcome_row("collision", r.collision, r.episodes, r.collision_ci);
  print_outcome_row("lost", r.lost, r.episodes, r.lost_ci);
  print_outcome_row("diverged", r.diverged, r.episodes, r.diverged_ci);
  std::printf("collisions by obstacle: %d buoy, %d drum, %d reef\n", r.collisions_by_kind[0],
              r.collisions_by_kind[1], r.collisions_by_kind[2]);
  if (traffic) {
    std::printf("collisions with vessels: %d\n",
                r.collisions_by_kind[static_cast<int>(ObstacleKind::kVessel)]);
  }
  if (chart) {
    std::printf("collisions by chart kind:");
    int listed = 0;
    for (int k = 0; k < kChartKinds; ++k) {
      if (r.collisions_by_chart_kind[k] == 0) continue;
      std::printf("%s %d %s", listed++ > 0 ? "," : "", r.collisions_by_chart_kind[k],
                  chart_kind_name(static_cast<ChartKind>(k)));
    }
    std::printf("%s\n", listed == 0 ? " none" : "");
  }
  std::printf("%-10s %9d\n", "total", r.episodes);
  std::printf("mean return %.3f, mean steps %.1f\n", r.mean_return, r.mean_steps);
  std::printf("mean time to the goal %.2f s, 95 %% CI [%.2f, %.2f] s (%d successful episodes)\n",
              r.time_to_goal_s.mean, r.time_to_goal_s.ci.low, r.time_to_goal_s.ci.high,
              r.time_to_goal_s.n);
  std::printf("mean path to the goal %.2f m, 95 %% CI [%.2f, %.2f] m\n", r.path_length_m.mean,
              r.path_length_m.ci.low, r.path_length_m.ci.high);
  if (traffic) print_encounters(r.encounters);
  std::printf("evaluated in %.1f s\n", seconds);
}

void run_eval(const Options& o) {
  ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(o.scenario), o.overrides);
  if (o.noise >= 0) scenario.lidar.noise_variance = o.noise;
  rl::EvalSpec spec;
  spec.episodes = o.episodes;
  spec.seed = o.seed;
  spec.threads = o.threads;
  spec.traced_episodes = o.picture.empty() ? 0 : o.picture_episodes;
  std::vector<rl::EpisodeTrace> traces;
  const Method method = load_method(o.method, scenario, o.threads);
  const auto start = std::chrono::steady_clock::now();
  // under mpirun each rank evaluates a block of the episodes; rank 0 writes (docs/distributed.md)
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  const rl::EvalResult r = rl::evaluate_cells_over_ranks(scenario, *method.controller,
                                                         {rl::EvalCell{}}, spec, comm, &traces)
                               .front();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!comm.root()) return;
  if (!o.picture.empty()) save_trajectory_picture(scenario, traces, o.picture);
  if (o.json) {
    print_json(method.name, r, scenario.traffic.has_value(), scenario.chart != nullptr);
    return;
  }
  std::printf("%s on %s, seed %llu\n", method.description.c_str(), r.scenario.c_str(),
              static_cast<unsigned long long>(o.seed));
  print_table(r, seconds, scenario.traffic.has_value(), scenario.chart != nullptr);
}

}  // namespace

void add_eval_command(CLI::App& app) {
  auto options = std::make_shared<Options>();
  CLI::App* eval = app.add_subcommand(
      "eval",
      "evaluate a policy file (docs/policy-format.md; the deterministic action, the Gaussian's "
      "mean) or the dynamic window planner (docs/dwa.md): one episode in each of N worlds, "
      "counted by outcome");
  add_scenario_option(eval, options->scenario);
  add_method_options(eval, options->method);
  add_episodes_option(eval, options->episodes, 10000000, "episodes (one per world)");
  add_seed_option(eval, options->seed);
  add_threads_option(eval, options->threads);
  eval->add_option("--noise", options->noise,
                   "lidar noise variance [m^2] per beam, replacing the scenario's (Fig. 17, 18)")
      ->check(CLI::Range(0.0, 100.0));
  eval->add_option("--picture", options->picture,
                   "trajectory picture of the first episodes (.svg or .png), like Fig. 16");
  eval->add_option("--picture-episodes", options->picture_episodes, "episodes in the picture")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  eval->add_flag("--json", options->json, "print one JSON object");
  add_scenario_overrides(eval, options->overrides);
  eval->callback([options] { run_eval(*options); });
}

}  // namespace usv::cli

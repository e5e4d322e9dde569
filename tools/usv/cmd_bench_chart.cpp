// usv bench chart: a kilometre chart's cost in the engine (docs/benchmarks.md#chart-scenes). The
// env on a random map of many obstacles against phase 2 in the same run, and the static scene's
// index candidates side by side (python-free-bench/support/scene_index_timing.hpp).
#include "cli_support.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/scene_index_timing.hpp"

#include "usv/chart_generator.hpp"
#include "usv/chart_scenario.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void bench_env_pair(const ScenarioSpec& base, const std::string& base_path,
                    const ScenarioSpec& other, const std::string& other_path, int worlds,
                    int threads, long long steps, int repeats, bool json);

namespace {

struct ChartBenchOptions {
  std::string base = "phase2";
  double size = 1000;
  int obstacles = 10000;
  long long seed = 1;
  int worlds = 4096;
  int threads = 2;
  long long steps = 200;
  int repeats = 5;
  int poses = 20000;
  bool indexes = false;
  bool json = false;
};

// The index candidates' times per pose, as JSON or a table.
void print_index_timings(const std::vector<bench::IndexTiming>& timings, const char* name,
                         const ChartBenchOptions& o) {
  if (o.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const bench::IndexTiming& t : timings) {
      rows.push_back({{"index", t.index},
                      {"query_us", t.query_us},
                      {"mean_candidates", t.mean_candidates},
                      {"same_answers", t.checksum == timings[0].checksum}});
    }
    print_json({{"chart", name},
                {"poses", o.poses},
                {"threads", 1},
                {"indexes", rows},
                {"machine", bench::machine_description()}});
    return;
  }
  std::printf("%s\n%s, %d poses, one thread (median of %d passes)\n",
              bench::machine_description().c_str(), name, o.poses, o.repeats);
  std::printf("%-24s %12s %12s %10s\n", "index", "us / pose", "candidates", "same");
  for (const bench::IndexTiming& t : timings) {
    std::printf("%-24s %12.2f %12.1f %10s\n", t.index.c_str(), t.query_us, t.mean_candidates,
                t.checksum == timings[0].checksum ? "yes" : "NO");
  }
}

void run_bench_chart(const ChartBenchOptions& o) {
  RandomChartSettings settings;
  settings.size = o.size;
  settings.density = o.obstacles / (o.size * o.size / 1e6);
  settings.seed = static_cast<std::uint64_t>(o.seed);
  const ChartSpec chart = generate_random_chart(settings);
  const ChartCounts counts = count_obstacles(chart.obstacles);
  const std::string base_path = resolve_scenario_path(o.base);
  const ScenarioSpec base = load_scenario_file(base_path);
  char name[96];
  std::snprintf(name, sizeof name, "random %.0f m chart, %d obstacles (seed %lld)", o.size,
                counts.total_charted() + counts.total_uncharted(), o.seed);
  if (!o.indexes) {
    bench_env_pair(base, base_path, chart_scenario(base, chart), name, o.worlds, o.threads, o.steps,
                   o.repeats, o.json);
    return;
  }
  const auto timings = bench::measure_scene_indexes(chart, base, o.poses, o.repeats,
                                                    static_cast<std::uint64_t>(o.seed));
  print_index_timings(timings, name, o);
}

}  // namespace

void add_bench_chart_command(CLI::App& bench) {
  auto o = std::make_shared<ChartBenchOptions>();
  CLI::App* cmd = bench.add_subcommand(
      "chart",
      "env-steps per second on a random chart of many obstacles against the base scenario in "
      "the same run (their ratio); --indexes times the scene's index candidates instead");
  cmd->add_option("--base", o->base, "scenario the chart goes under, and the reference")
      ->capture_default_str();
  cmd->add_option("--size", o->size, "side of the square chart [m]")
      ->check(CLI::Range(1000.0, 1e5))
      ->capture_default_str();
  cmd->add_option("--obstacles", o->obstacles, "obstacles on the chart")
      ->check(CLI::Range(0, 10000000))
      ->capture_default_str();
  cmd->add_option("--seed", o->seed, "seed of the chart")->capture_default_str();
  cmd->add_option("--worlds", o->worlds, "number of worlds")
      ->check(CLI::Range(1, 1 << 22))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "OpenMP threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--steps", o->steps, "steps per scenario and repeat")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--repeats", o->repeats, "alternating repeats (medians)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_flag("--indexes", o->indexes,
                "time brute force, uniform grids and FCL's dynamic AABB tree per pose instead, "
                "one thread");
  cmd->add_option("--poses", o->poses, "poses per index with --indexes")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] { run_bench_chart(*o); });
}

}  // namespace usv::cli

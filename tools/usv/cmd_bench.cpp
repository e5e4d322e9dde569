// usv bench dynamics: world-steps per second of one configuration (python-free-bench sweeps).
#include "cli_support.hpp"
#include "commands.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/env_throughput.hpp"
#include "support/learner_throughput.hpp"

#include "usv/memory.hpp"
#include "usv/scenario.hpp"
#include "usv/water.hpp"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace usv::cli {

void add_bench_env_command(CLI::App& bench);
void add_bench_learner_command(CLI::App& bench);
void add_bench_policy_command(CLI::App& bench);  // cmd_bench_policy.cpp (issue 15)
void add_bench_train_command(CLI::App& bench);   // cmd_bench_train.cpp
void add_bench_plan_command(CLI::App& bench);    // cmd_bench_plan.cpp (issue 14)
void add_bench_chart_command(CLI::App& bench);   // cmd_bench_chart.cpp (issue 14)
// Two scenarios' env-steps per second measured in turn (here, below).
void bench_env_pair(const ScenarioSpec& base, const std::string& base_path,
                    const ScenarioSpec& other, const std::string& other_path, int worlds,
                    int threads, long long steps, int repeats, bool json);

void add_bench_command(CLI::App& app) {
  CLI::App* bench = app.add_subcommand("bench", "throughput benchmarks (docs/benchmarks.md)");
  bench->require_subcommand(1);
  struct Options {
    std::string vessel = USV_DEFAULT_VESSEL;
    std::string level = "II";
    int worlds = 4096;
    int threads = 2;
    double seconds = 1.0;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* dynamics = bench->add_subcommand(
      "dynamics",
      "world-steps per second of the batched vessel dynamics (one world-step = one "
      "action period with its substeps)");
  dynamics->add_option("--vessel", options->vessel, "vessel parameter file")->capture_default_str();
  dynamics->add_option("--worlds", options->worlds, "number of worlds")
      ->check(CLI::Range(1, 1 << 22))
      ->capture_default_str();
  dynamics->add_option("--threads", options->threads, "OpenMP threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  dynamics->add_option("--level", options->level, "wave level: calm, I, II or III")
      ->capture_default_str();
  dynamics->add_option("--seconds", options->seconds, "minimum seconds per repeat")
      ->check(CLI::Range(0.01, 600.0))
      ->capture_default_str();
  dynamics->add_flag("--json", options->json, "print JSON");
  add_bench_env_command(*bench);
  add_bench_learner_command(*bench);
  add_bench_policy_command(*bench);
  add_bench_train_command(*bench);
  add_bench_plan_command(*bench);
  add_bench_chart_command(*bench);
  dynamics->callback([options] {
    const int level = parse_wave_level(options->level);
    WaterSpec water;
    water.waves = wave_level(level);
    const Model model = compile_model(load_vessel_file(options->vessel), water);
    // the batch State and its 8 precomputed action rows (support/dynamics_throughput.cpp)
    require_memory(MemoryRequest{
        "--worlds " + std::to_string(options->worlds), static_cast<std::uint64_t>(options->worlds),
        state_world_bytes() + 8 * 2 * sizeof(Real), 0, "worlds of the vessel dynamics"});
    const bench::DynamicsThroughput r =
        bench::measure_dynamics(model, level, options->worlds, options->threads, options->seconds);
    if (options->json) {
      print_json({{"worlds", r.worlds},
                  {"threads", r.threads},
                  {"level", wave_level_name(level)},
                  {"world_steps_per_s", r.world_steps_per_s},
                  {"best_world_steps_per_s", r.best_world_steps_per_s},
                  {"repeats", r.repeats},
                  {"machine", bench::machine_description()}});
      return;
    }
    std::printf(
        "%s\n%d worlds, %d threads, level %s: %.4g world-steps/s (median of %d; best "
        "%.4g)\n",
        bench::machine_description().c_str(), r.worlds, r.threads, wave_level_name(level).c_str(),
        r.world_steps_per_s, r.repeats, r.best_world_steps_per_s);
  });
}

}  // namespace usv::cli

namespace usv::cli {

// Two scenarios measured in turn, repeat by repeat, so that the load of other processes falls on
// both alike; the ratio is the median of the per-repeat ratios (docs/benchmarks.md).
void bench_env_pair(const ScenarioSpec& base, const std::string& base_path,
                    const ScenarioSpec& other, const std::string& other_path, int worlds,
                    int threads, long long steps, int repeats, bool json) {
  EnvConfig config;
  config.num_worlds = worlds;
  config.num_threads = threads;
  config.seed = 2025;
  require_env_memory(base, config, "--worlds");
  require_env_memory(other, config, "--worlds");
  std::vector<double> base_rates, other_rates, ratios, base_resets, other_resets;
  for (int r = 0; r < repeats; ++r) {
    const bench::EnvThroughput a = bench::measure_env_steps(base, config, steps);
    const bench::EnvThroughput b = bench::measure_env_steps(other, config, steps);
    base_rates.push_back(a.steps_per_s);
    other_rates.push_back(b.steps_per_s);
    ratios.push_back(b.steps_per_s / a.steps_per_s);
    // episodes ended per 1000 env-steps: the share of steps that reset a world
    base_resets.push_back(1000 * a.episodes_per_s / a.steps_per_s);
    other_resets.push_back(1000 * b.episodes_per_s / b.steps_per_s);
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  const double ratio = median(ratios);
  if (json) {
    print_json({{"scenario", base_path},
                {"compare", other_path},
                {"worlds", worlds},
                {"threads", threads},
                {"steps", steps},
                {"repeats", repeats},
                {"steps_per_s", median(base_rates)},
                {"compare_steps_per_s", median(other_rates)},
                {"ratio", ratio},
                {"resets_per_1000_steps", median(base_resets)},
                {"compare_resets_per_1000_steps", median(other_resets)},
                {"machine", bench::machine_description()}});
    return;
  }
  std::printf(
      "%s\n%d worlds, %d threads, %lld steps, %d alternating repeats (medians)\n"
      "%s: %.4g env-steps/s, %.1f resets per 1000 steps\n"
      "%s: %.4g env-steps/s, %.1f resets per 1000 steps\nratio: %.3f\n",
      bench::machine_description().c_str(), worlds, threads, steps, repeats, base_path.c_str(),
      median(base_rates), median(base_resets), other_path.c_str(), median(other_rates),
      median(other_resets), ratio);
}

namespace {

struct BenchEnvOptions {
  std::string scenario = "phase2";
  int worlds = 4096;
  int threads = 2;
  long long steps = 200;
  double beam_spacing_deg = 0;
  bool json = false;
  std::string compare;
  std::vector<std::string> compare_overrides;
  int repeats = 5;
};

// The vectorized lidar against the Box2D reference in one run.
void bench_env_backends(const BenchEnvOptions& o) {
  const std::string path = resolve_scenario_path(o.scenario);
  ScenarioSpec scenario = load_scenario_file(path);
  if (o.beam_spacing_deg > 0) scenario.lidar.beam_spacing = o.beam_spacing_deg * kDegree;
  EnvConfig config;
  config.num_worlds = o.worlds;
  config.num_threads = o.threads;
  config.seed = 2025;
  require_env_memory(scenario, config, "--worlds");
  const bench::EnvThroughput fast = bench::measure_env_steps(scenario, config, o.steps);
  config.lidar = LidarBackend::kBox2D;
  const bench::EnvThroughput reference = bench::measure_env_steps(scenario, config, o.steps);
  const double speedup = fast.steps_per_s / reference.steps_per_s;
  if (o.json) {
    print_json({{"scenario", path},
                {"worlds", o.worlds},
                {"threads", o.threads},
                {"steps", o.steps},
                {"beam_spacing_deg", scenario.lidar.beam_spacing / kDegree},
                {"steps_per_s", fast.steps_per_s},
                {"reference_steps_per_s", reference.steps_per_s},
                {"speedup", speedup},
                {"machine", bench::machine_description()}});
    return;
  }
  std::printf(
      "%s\n%s: %d worlds, %d threads, %lld steps, beams every %.2f deg\n"
      "vectorized lidar: %.4g env-steps/s\nBox2D reference:  %.4g env-steps/s\n"
      "speedup: %.1fx\n",
      bench::machine_description().c_str(), path.c_str(), o.worlds, o.threads, o.steps,
      scenario.lidar.beam_spacing / kDegree, fast.steps_per_s, reference.steps_per_s, speedup);
}

}  // namespace

void add_bench_env_command(CLI::App& bench) {
  auto options = std::make_shared<BenchEnvOptions>();
  CLI::App* env = bench.add_subcommand(
      "env",
      "env-steps per second (observation, reward, resets) of the vectorized lidar and of "
      "the Box2D reference in the same run");
  env->add_option("--scenario", options->scenario, "scenario name or file")->capture_default_str();
  env->add_option("--worlds", options->worlds, "number of worlds")
      ->check(CLI::Range(1, 1 << 22))
      ->capture_default_str();
  env->add_option("--threads", options->threads, "OpenMP threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  env->add_option("--steps", options->steps, "steps per backend")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  env->add_option("--beam-spacing-deg", options->beam_spacing_deg,
                  "override the lidar beam spacing (e.g. 0.2, the VLP-16's native)")
      ->check(CLI::Range(0.05, 30.0));
  env->add_flag("--json", options->json, "print JSON");
  env->add_option("--compare", options->compare,
                  "a second scenario (e.g. a generator's), measured in turn with --scenario in "
                  "the same run instead of the Box2D reference; prints the ratio");
  env->add_option("--compare-set", options->compare_overrides,
                  "an override of the --compare scenario only, one TOML line such as "
                  "'timing.lidar_delay_s = 0.128' (repeatable): the cost of a feature against the "
                  "same file without it")
      ->needs("--compare");
  env->add_option("--repeats", options->repeats, "alternating repeats of each with --compare")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  env->callback([options] {
    if (options->compare.empty()) return bench_env_backends(*options);
    const std::string path = resolve_scenario_path(options->scenario);
    const std::string other = resolve_scenario_path(options->compare);
    bench_env_pair(load_scenario_file(path), path,
                   load_scenario_file(other, options->compare_overrides), other, options->worlds,
                   options->threads, options->steps, options->repeats, options->json);
  });
}

}  // namespace usv::cli

namespace usv::cli {

void add_bench_learner_command(CLI::App& bench) {
  struct Options {
    std::string profile = "paper";
    int threads = 2;
    int samples = 3000;
    int repeats = 1;
    bool json = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* learner = bench.add_subcommand(
      "learner",
      "time of one PPO update on phase-2 data (paper: 80 full-batch epochs over 3,000 "
      "samples) and its GFLOP/s beside the float32 and bf16 GEMM ceilings measured in the same "
      "run");
  learner->add_option("--profile", options->profile, "paper or modern")
      ->check(CLI::IsMember({"paper", "modern"}))
      ->capture_default_str();
  learner->add_option("--threads", options->threads, "Eigen threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  learner->add_option("--samples", options->samples, "samples in the update")
      ->check(CLI::Range(32, 1000000))
      ->capture_default_str();
  learner->add_option("--repeats", options->repeats, "updates timed (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  learner->add_flag("--json", options->json, "print JSON");
  learner->callback([options] {
    const bench::LearnerThroughput r = bench::measure_learner(options->profile, options->threads,
                                                              options->samples, options->repeats);
    if (options->json) {
      print_json({{"profile", r.profile},
                  {"threads", r.threads},
                  {"samples", r.samples},
                  {"epochs", r.epochs},
                  {"update_s", r.update_s},
                  {"gflops", r.gflops},
                  {"gemm_ceiling_gflops", r.gemm_ceiling_gflops},
                  {"ceiling_fraction", r.gflops / r.gemm_ceiling_gflops},
                  {"bf16_ceiling_gflops", r.bf16_ceiling_gflops},
                  {"samples_per_s", r.samples_per_s},
                  {"machine", bench::machine_description()}});
      return;
    }
    std::printf(
        "%s\n%s profile, %d threads: one update of %d epochs over %d samples in %.3f s, "
        "%.1f GFLOP/s (GEMM ceiling %.1f GFLOP/s, %.0f %%; bf16 ceiling %.1f GFLOP/s), %.3g "
        "samples/s\n",
        bench::machine_description().c_str(), r.profile.c_str(), r.threads, r.epochs, r.samples,
        r.update_s, r.gflops, r.gemm_ceiling_gflops, 100 * r.gflops / r.gemm_ceiling_gflops,
        r.bf16_ceiling_gflops, r.samples_per_s);
  });
}

}  // namespace usv::cli

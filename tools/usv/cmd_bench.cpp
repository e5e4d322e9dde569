// usv bench dynamics: world-steps per second of one configuration (python-free-bench sweeps).
#include "cli_support.hpp"
#include "commands.hpp"
#include "support/dynamics_throughput.hpp"

#include "usv/water.hpp"

#include <cstdio>
#include <string>

namespace usv::cli {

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
  dynamics->callback([options] {
    const int level = parse_wave_level(options->level);
    WaterSpec water;
    water.waves = wave_level(level);
    const Model model = compile_model(load_vessel_file(options->vessel), water);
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

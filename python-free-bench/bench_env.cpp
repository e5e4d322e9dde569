// Environment throughput: env-steps per second with full observation, reward and resets, for the
// vectorized ray caster and the Box2D reference in the same run, over the three scenarios and
// two beam spacings (the default 1 degree and the VLP-16's native 0.2 degree).
#include "support/dynamics_throughput.hpp"
#include "support/env_throughput.hpp"

#include "usv/memory.hpp"
#include "usv/usv.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <new>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"Environment throughput sweep (docs/benchmarks.md)"};
  std::string csv_path = "env.csv";
  int worlds = 4096, threads = 2;
  double seconds = 0.5;
  app.add_option("--csv", csv_path, "CSV output path")->capture_default_str();
  app.add_option("--worlds", worlds, "worlds")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  app.add_option("--threads", threads, "threads")->check(CLI::Range(1, 256))->capture_default_str();
  app.add_option("--seconds", seconds, "minimum seconds per repeat")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string machine = usv::bench::machine_description();
    std::printf("machine: %s\n%d worlds, %d threads\n", machine.c_str(), worlds, threads);
    std::printf("%-8s %9s %16s %16s %9s %12s\n", "scenario", "beam deg", "vectorized /s",
                "Box2D ref /s", "speedup", "episodes/s");
    std::ofstream csv(csv_path);
    csv << "# " << machine << "\n";
    csv << "scenario,beam_spacing_deg,worlds,threads,steps_per_s,reference_steps_per_s,speedup,"
           "episodes_per_s\n";
    for (const char* name : {"phase1", "phase2", "test"}) {
      for (const double spacing : {1.0, 0.2}) {
        usv::ScenarioSpec scenario = usv::load_scenario_file(usv::resolve_scenario_path(name));
        scenario.lidar.beam_spacing = spacing * usv::kPi / 180;
        usv::EnvConfig config;
        config.num_worlds = worlds;
        config.num_threads = threads;
        config.seed = 2025;
        const auto fast = usv::bench::measure_env(scenario, config, seconds);
        config.lidar = usv::LidarBackend::kBox2D;
        const auto reference = usv::bench::measure_env(scenario, config, seconds);
        const double speedup = fast.steps_per_s / reference.steps_per_s;
        std::printf("%-8s %9.1f %16.4g %16.4g %8.1fx %12.4g\n", name, spacing, fast.steps_per_s,
                    reference.steps_per_s, speedup, fast.episodes_per_s);
        std::fflush(stdout);
        csv << name << "," << spacing << "," << worlds << "," << threads << "," << fast.steps_per_s
            << "," << reference.steps_per_s << "," << speedup << "," << fast.episodes_per_s << "\n";
      }
    }
    if (!csv) throw usv::InputError(csv_path + ": write failed");
    std::printf("wrote %s\n", csv_path.c_str());
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "bench_env: error: %s\n", error.what());
    return 2;
  } catch (const std::bad_alloc&) {
    usv::report_out_of_memory("bench_env");
    return 1;
  }
  return 0;
}

// Dynamics throughput sweep: world-steps per second (one world-step = one 0.1 s action with its
// substeps) over N = 1 ... 65,536 worlds, 1 and 2 threads, calm water and Level II waves.
#include "support/dynamics_throughput.hpp"

#include "usv/memory.hpp"
#include "usv/usv.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <new>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  CLI::App app{"Dynamics throughput sweep (docs/benchmarks.md)"};
  std::string vessel_path = USV_DEFAULT_VESSEL;
  std::string csv_path = "dynamics.csv";
  double seconds = 0.3;
  int max_worlds = 65536;
  app.add_option("--vessel", vessel_path, "vessel parameter file")->capture_default_str();
  app.add_option("--csv", csv_path, "CSV output path")->capture_default_str();
  app.add_option("--seconds", seconds, "minimum seconds per repeat")
      ->check(CLI::Range(0.01, 60.0))
      ->capture_default_str();
  app.add_option("--max-worlds", max_worlds, "largest world count")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const usv::VesselSpec vessel = usv::load_vessel_file(vessel_path);
    std::vector<usv::bench::DynamicsThroughput> rows;
    std::printf("machine: %s\n", usv::bench::machine_description().c_str());
    std::printf("%8s %7s %6s %18s %18s\n", "worlds", "threads", "level", "world-steps/s",
                "best world-steps/s");
    for (const int level : {0, 2}) {
      usv::WaterSpec water;
      water.waves = usv::wave_level(level);
      const usv::Model model = usv::compile_model(vessel, water);
      for (int worlds = 1; worlds <= max_worlds; worlds *= 4) {
        for (const int threads : {1, 2}) {
          const auto r = usv::bench::measure_dynamics(model, level, worlds, threads, seconds);
          rows.push_back(r);
          std::printf("%8d %7d %6s %18.4g %18.4g\n", worlds, threads,
                      usv::wave_level_name(level).c_str(), r.world_steps_per_s,
                      r.best_world_steps_per_s);
          std::fflush(stdout);
        }
      }
    }
    std::ofstream csv(csv_path);
    csv << "# " << usv::bench::machine_description() << "\n";
    csv << "worlds,threads,level,world_steps_per_s,best_world_steps_per_s,repeats\n";
    for (const auto& r : rows) {
      csv << r.worlds << "," << r.threads << "," << usv::wave_level_name(r.level) << ","
          << r.world_steps_per_s << "," << r.best_world_steps_per_s << "," << r.repeats << "\n";
    }
    if (!csv) throw usv::InputError(csv_path + ": write failed");
    std::printf("wrote %s\n", csv_path.c_str());
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "bench_dynamics: error: %s\n", error.what());
    return 2;
  } catch (const std::bad_alloc&) {
    usv::report_out_of_memory("bench_dynamics");
    return 1;
  }
  return 0;
}

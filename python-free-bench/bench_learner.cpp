// Learner throughput: the paper-profile update beside the GEMM ceiling measured in the same run,
// the modern profile's learner samples per second, and end-to-end training steps per second,
// at 1 and 2 threads (docs/benchmarks.md).
#include "support/dynamics_throughput.hpp"
#include "support/learner_throughput.hpp"
#include "support/training_throughput.hpp"

#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <new>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"Learner throughput (docs/benchmarks.md)"};
  std::string csv_path = "learner.csv";
  int repeats = 3;
  long long train_steps = 60000;
  app.add_option("--csv", csv_path, "CSV output path")->capture_default_str();
  app.add_option("--repeats", repeats, "updates timed per profile (median)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--train-steps", train_steps, "environment steps of each end-to-end run")
      ->check(CLI::Range(3000LL, 100000000LL))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string machine = usv::bench::machine_description();
    std::printf("machine: %s\n", machine.c_str());
    std::ofstream csv(csv_path);
    csv << "# " << machine << "\n";
    csv << "measure,profile_or_algo,threads,samples_or_steps,seconds,gflops,gemm_ceiling_gflops,"
           "ceiling_fraction,per_second\n";
    for (const char* profile : {"paper", "modern"}) {
      for (const int threads : {1, 2}) {
        const auto r = usv::bench::measure_learner(profile, threads, 3000, repeats);
        std::printf(
            "%-6s update, %d thread(s): %.3f s, %.1f GFLOP/s of a %.1f GFLOP/s GEMM ceiling "
            "(%.0f %%), %.3g samples/s\n",
            profile, threads, r.update_s, r.gflops, r.gemm_ceiling_gflops,
            100 * r.gflops / r.gemm_ceiling_gflops, r.samples_per_s);
        std::fflush(stdout);
        csv << "update," << profile << "," << threads << "," << r.samples << "," << r.update_s
            << "," << r.gflops << "," << r.gemm_ceiling_gflops << ","
            << r.gflops / r.gemm_ceiling_gflops << "," << r.samples_per_s << "\n";
      }
    }
    for (const char* algo : {"ppo", "ppo-demo"}) {
      for (const int threads : {1, 2}) {
        const auto r = usv::bench::measure_training("phase2", algo, threads, train_steps);
        std::printf(
            "training %-8s phase2, %d thread(s), %d worlds: %lld steps in %.1f s, %.0f "
            "steps/s\n",
            algo, threads, r.worlds, r.steps, r.seconds, r.steps_per_s);
        std::fflush(stdout);
        csv << "training," << algo << "," << threads << "," << r.steps << "," << r.seconds << ",,,,"
            << r.steps_per_s << "\n";
      }
    }
    if (!csv) throw usv::InputError(csv_path + ": write failed");
    std::printf("wrote %s\n", csv_path.c_str());
  } catch (const usv::InputError& error) {
    std::fprintf(stderr, "bench_learner: error: %s\n", error.what());
    return 2;
  } catch (const std::bad_alloc&) {
    usv::report_out_of_memory("bench_learner");
    return 1;
  }
  return 0;
}

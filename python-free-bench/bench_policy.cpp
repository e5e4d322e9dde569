// Deployment latency of libusvpolicy on one thread: one observation to one action (p50, p99),
// batch throughput, a VLP-16 revolution to an observation (docs/benchmarks.md#deployment).
#include "support/dynamics_throughput.hpp"
#include "support/policy_latency.hpp"

#include "usv/error.hpp"
#include "usv/memory.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <new>
#include <string>

int main(int argc, char** argv) {
  CLI::App app{"libusvpolicy latency (docs/benchmarks.md)"};
  std::string policy, csv_path = "policy.csv";
  int calls = 20000;
  app.add_option("--policy", policy, "policy file (.usvpol)")->required();
  app.add_option("--csv", csv_path, "CSV output path")->capture_default_str();
  app.add_option("--calls", calls, "single actions timed")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string machine = usv::bench::machine_description();
    std::printf("machine: %s\n", machine.c_str());
    std::ofstream csv(csv_path);
    csv << "# " << machine << "\n";
    csv << "parameters,batch,act_p50_us,act_p99_us,batch_actions_per_s,cloud_points,"
           "pointcloud_obs_us,pointcloud_obs_p99_us\n";
    for (const int batch : {1, 64, 4096}) {
      const auto r = usv::bench::measure_policy(policy, calls, batch, 1.0);
      std::printf(
          "%lld parameters: act p50 %.2f us, p99 %.2f us; batch %d: %.4g actions/s; %d-point "
          "cloud to observation: p50 %.1f us, p99 %.1f us\n",
          r.parameters, r.act_p50_us, r.act_p99_us, r.batch, r.batch_actions_per_s, r.cloud_points,
          r.pointcloud_obs_us, r.pointcloud_obs_p99_us);
      std::fflush(stdout);
      csv << r.parameters << "," << r.batch << "," << r.act_p50_us << "," << r.act_p99_us << ","
          << r.batch_actions_per_s << "," << r.cloud_points << "," << r.pointcloud_obs_us << ","
          << r.pointcloud_obs_p99_us << "\n";
    }
  } catch (const usv::InputError& e) {
    std::fprintf(stderr, "bench_policy: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    usv::report_out_of_memory("bench_policy");
    return 1;
  }
  return 0;
}

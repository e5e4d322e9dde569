// usv bench policy: libusvpolicy's latency on one thread (python-free-bench/support/
// policy_latency; docs/benchmarks.md#deployment).
#include "cli_support.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/policy_latency.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_bench_policy_command(CLI::App& bench) {
  struct Options {
    std::string policy;
    int calls = 20000;
    int batch = 4096;
    double seconds = 1.0;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "policy",
      "libusvpolicy on one thread: one observation to one action (p50, p99), batch throughput, "
      "a full VLP-16 revolution (28,800 points) to an observation");
  cmd->add_option("--policy", o->policy, "policy file (.usvpol)")->required();
  cmd->add_option("--calls", o->calls, "single actions timed")
      ->check(CLI::Range(100, 10000000))
      ->capture_default_str();
  cmd->add_option("--batch", o->batch, "observations per act_batch call")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--seconds", o->seconds, "minimum seconds per batch repeat")
      ->check(CLI::Range(0.01, 600.0))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const bench::PolicyLatency r = bench::measure_policy(o->policy, o->calls, o->batch, o->seconds);
    if (o->json) {
      print_json({{"act_p50_us", r.act_p50_us},
                  {"act_p99_us", r.act_p99_us},
                  {"batch_actions_per_s", r.batch_actions_per_s},
                  {"pointcloud_obs_us", r.pointcloud_obs_us},
                  {"pointcloud_obs_p99_us", r.pointcloud_obs_p99_us},
                  {"cloud_points", r.cloud_points},
                  {"act_calls", r.act_calls},
                  {"batch", r.batch},
                  {"parameters", r.parameters},
                  {"threads", 1},
                  {"machine", bench::machine_description()}});
      return;
    }
    std::printf(
        "%s\n%lld parameters, one thread: act p50 %.2f us, p99 %.2f us (%d calls); "
        "batch of %d: %.4g actions/s\n",
        bench::machine_description().c_str(), r.parameters, r.act_p50_us, r.act_p99_us, r.act_calls,
        r.batch, r.batch_actions_per_s);
    if (r.cloud_points > 0) {
      std::printf("%d-point VLP-16 revolution to an observation: p50 %.1f us, p99 %.1f us\n",
                  r.cloud_points, r.pointcloud_obs_us, r.pointcloud_obs_p99_us);
    }
  });
}

}  // namespace usv::cli

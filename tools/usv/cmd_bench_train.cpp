// usv bench train: training at scale end to end, with the shares of env, inference and update
// (python-free-bench/support/training_shares.hpp; docs/benchmarks.md#training-at-scale).
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "support/dynamics_throughput.hpp"
#include "support/training_shares.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace usv::cli {

void add_bench_train_command(CLI::App& bench) {
  struct Options {
    std::string scenario = "open-sea";
    std::string profile = "open-sea";
    int worlds = 4096;
    int threads = 2;
    int updates = 3;
    bool json = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = bench.add_subcommand(
      "train",
      "a short PPO run of a profile: env-steps/s end to end and the shares of env, inference "
      "and update, with the update's GFLOP/s beside the GEMM ceilings of the same threads and "
      "the roofline env-steps/s they allow");
  add_scenario_option(cmd, o->scenario, "scenario name or file");
  cmd->add_option("--profile", o->profile, "PPO profile name or file (scenarios/ppo/)")
      ->capture_default_str();
  cmd->add_option("--worlds", o->worlds, "lockstep worlds")
      ->check(CLI::Range(1, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  cmd->add_option("--updates", o->updates, "updates timed, after one untimed")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print JSON");
  cmd->callback([o] {
    const bench::TrainingShares r =
        bench::measure_training_shares(o->scenario, o->profile, o->worlds, o->threads, o->updates);
    if (o->json) {
      print_json({{"scenario", r.scenario},
                  {"profile", r.profile},
                  {"worlds", r.worlds},
                  {"threads", r.threads},
                  {"rollout_steps", r.rollout_steps},
                  {"epochs", r.epochs},
                  {"minibatches", r.minibatches},
                  {"updates", r.updates},
                  {"demos", r.demos},
                  {"steps_per_s", r.steps_per_s},
                  {"env_share", r.env_share},
                  {"inference_share", r.inference_share},
                  {"label_share", r.label_share},
                  {"update_share", r.update_share},
                  {"update_gflops", r.update_gflops},
                  {"gemm_ceiling_gflops", r.gemm_ceiling_gflops},
                  {"bf16_ceiling_gflops", r.bf16_ceiling_gflops},
                  {"flops_per_step", r.flops_per_step},
                  {"roofline_steps_per_s", r.roofline_steps_per_s()},
                  {"bf16_roofline_steps_per_s", r.bf16_roofline_steps_per_s()},
                  {"machine", bench::machine_description()}});
      return;
    }
    std::printf(
        "%s\n%s, profile %s: %d worlds x %d steps per update, %d epochs x %d minibatches, %d "
        "threads%s\n%.4g env-steps/s end to end over %d updates\nshares: env %.0f %%, inference "
        "%.0f %%, expert labels %.0f %%, update %.0f %% (%.1f GFLOP/s of a %.1f GFLOP/s GEMM "
        "ceiling)\nroofline: %.3g MFLOP per env step, %.4g env-steps/s at the float32 ceiling, "
        "%.4g at the bf16 one (%.1f GFLOP/s)\n",
        bench::machine_description().c_str(), r.scenario.c_str(), r.profile.c_str(), r.worlds,
        r.rollout_steps, r.epochs, r.minibatches, r.threads, r.demos ? ", with demonstrations" : "",
        r.steps_per_s, r.updates, 100 * r.env_share, 100 * r.inference_share, 100 * r.label_share,
        100 * r.update_share, r.update_gflops, r.gemm_ceiling_gflops, r.flops_per_step / 1e6,
        r.roofline_steps_per_s(), r.bf16_roofline_steps_per_s(), r.bf16_ceiling_gflops);
  });
}

}  // namespace usv::cli

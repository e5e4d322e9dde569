// usv train: on-policy training on a scenario (first version: PPO, metrics.csv).
#include "cli_support.hpp"
#include "commands.hpp"
#include "usvrl/demos.hpp"
#include "usvrl/trainer.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace usv::cli {

void add_train_command(CLI::App& app) {
  struct Options {
    std::string scenario = "phase1";
    std::string algo = "ppo";
    std::string profile = "modern";
    long long steps = 100000;
    std::uint64_t seed = 1;
    int worlds = 30;
    int threads = 2;
    std::string out;
    std::string demos;
    double demo_fraction = 0.25;
    bool quiet = false;
  };
  auto options = std::make_shared<Options>();
  CLI::App* train = app.add_subcommand(
      "train",
      "train a policy on a scenario; writes DIR/metrics.csv, one row per update "
      "(demonstrations, checkpoints and the curriculum are not in this version)");
  train->add_option("--scenario", options->scenario, "scenario name or file")
      ->capture_default_str();
  train->add_option("--algo", options->algo, "algorithm")
      ->check(CLI::IsMember({"ppo", "ppo-demo"}))
      ->capture_default_str();
  train->add_option("--profile", options->profile, "PPO profile: paper (Table 3) or modern")
      ->check(CLI::IsMember({"paper", "modern"}))
      ->capture_default_str();
  train->add_option("--steps", options->steps, "environment steps")
      ->check(CLI::Range(1LL, 1000000000LL))
      ->capture_default_str();
  train->add_option("--seed", options->seed, "seed")->capture_default_str();
  train->add_option("--worlds", options->worlds, "lockstep worlds (samples per update = 3000)")
      ->check(CLI::Range(1, 3000))
      ->capture_default_str();
  train->add_option("--threads", options->threads, "threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  train->add_option("--demos", options->demos, "demonstration file (ppo-demo; docs/demos.md)");
  train
      ->add_option("--demo-fraction", options->demo_fraction,
                   "share of every batch taken from the demonstrations (ppo-demo)")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  train->add_option("--out", options->out, "output folder")->required();
  train->add_flag("--quiet", options->quiet, "no progress line (also when CI is set)");
  train->callback([options] {
    const ScenarioSpec scenario = load_scenario_file(resolve_scenario_path(options->scenario));
    rl::TrainSpec spec;
    spec.ppo = options->profile == "paper" ? rl::paper_profile() : rl::modern_profile();
    if (options->profile == "paper") {
      // PPO-PyTorch keeps the policy's standard deviation fixed; Table 3's expl_noise is its
      // variance
      spec.learn_std = false;
      spec.initial_std = std::sqrt(0.1);
    }
    spec.worlds = options->worlds;
    spec.rollout_steps = std::max(1, 3000 / options->worlds);
    spec.total_steps = options->steps;
    spec.seed = options->seed;
    spec.threads = options->threads;
    std::error_code error;
    std::filesystem::create_directories(options->out, error);
    if (error) throw InputError(options->out + ": cannot create the output folder");
    const std::string path = (std::filesystem::path(options->out) / "metrics.csv").string();
    std::ofstream csv(path);
    if (!csv) throw InputError(path + ": cannot open for writing");
    csv << rl::metrics_header() << "\n";
    const bool quiet = options->quiet || std::getenv("CI") != nullptr;
    rl::DemoSet demos;
    if (options->algo == "ppo-demo") {
      if (options->demos.empty()) throw InputError("train: --algo ppo-demo needs --demos FILE");
      const BatchEnv probe(scenario, EnvConfig{});
      demos = rl::load_demos(options->demos, probe.obs_dim());
      spec.demos = &demos;
      spec.demo_fraction = options->demo_fraction;
    }
    rl::Trainer trainer(scenario, spec);
    trainer.run([&](const rl::UpdateMetrics& m) {
      csv << rl::metrics_row(m) << "\n" << std::flush;
      if (!quiet) {
        const double eta = (options->steps - m.env_steps) / m.steps_per_second;
        std::printf("\r%9lld steps  %7.0f steps/s  return %8.2f  success %4.0f %%  ETA %5.0f s",
                    m.env_steps, m.steps_per_second, m.mean_return, 100 * m.success_rate, eta);
        std::fflush(stdout);
      }
    });
    if (!quiet) std::printf("\n");
    std::printf("wrote %s\n", path.c_str());
  });
}

}  // namespace usv::cli

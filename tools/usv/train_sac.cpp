// usv train --algo sac: the phases of train_run.cpp trained by rl::SacTrainer, with the same
// metrics.csv, policy.usvpol and reward_curve.svg (docs/learner.md#sac).
#include "train_run.hpp"
#include "usvplot/curves.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/sac/sac_trainer.hpp"

#include "usv/error.hpp"
#include "usv/files.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace usv::cli {

void run_sac_training(const TrainRunOptions& o) {
  namespace fs = std::filesystem;
  const std::vector<ScenarioSpec> scenarios = load_phases(o);
  std::error_code error;
  fs::create_directories(o.out, error);
  if (error) throw InputError(o.out + ": cannot create the output folder");
  const std::string metrics_path = (fs::path(o.out) / "metrics.csv").string();
  write_file_atomic(metrics_path, rl::metrics_header() + "\n");
  std::ofstream csv(metrics_path, std::ios::app);
  if (!csv) throw InputError(metrics_path + ": cannot open for writing");

  rl::SacTrainSpec spec = o.sac_spec;
  spec.seed = o.spec.seed;
  spec.worlds = o.spec.worlds;
  spec.threads = o.spec.threads;
  rl::SacTrainer trainer(scenarios[0], spec);
  long long total = 0;
  for (const TrainPhase& p : o.phases) total += p.steps;
  const bool quiet = o.quiet || std::getenv("CI") != nullptr;
  long long phase_end = 0;
  for (std::size_t p = 0; p < scenarios.size(); ++p) {
    trainer.begin_phase(static_cast<int>(p), scenarios[p], phase_end += o.phases[p].steps);
    trainer.run([&](const rl::SacMetrics& m) {
      csv << rl::metrics_row(m) << "\n" << std::flush;
      if (!quiet) {
        const double eta = eta_seconds(m.env_steps, total, m.steps_per_second);
        std::printf(
            "\rphase %zu %9lld steps  %6.0f steps/s  return %8.2f  success %4.0f %%  alpha %.4f  "
            "ETA %5.0f s",
            p + 1, m.env_steps, m.steps_per_second, m.mean_return, 100 * m.success_rate,
            trainer.last_stats().alpha, eta);
        std::fflush(stdout);
      }
    });
  }
  if (!quiet) std::printf("\n");
  csv.close();
  const std::string policy_path = (fs::path(o.out) / "policy.usvpol").string();
  const std::string curve_path = (fs::path(o.out) / "reward_curve.svg").string();
  rl::Policy policy = rl::sac_policy_from_model(trainer.model(), spec.sac, scenarios.back().name,
                                                describe(scenarios.back()).observation_layout);
  policy.contract = rl::observation_contract(scenarios.back());  // for libusvpolicy
  rl::save_policy(policy, policy_path);
  plot::save_reward_curve(metrics_path, curve_path);
  std::printf("wrote %s, %s and %s (%lld steps, %lld gradient steps, alpha %.4g)\n",
              metrics_path.c_str(), policy_path.c_str(), curve_path.c_str(), trainer.steps(),
              trainer.gradient_steps(), trainer.model().alpha());
}

}  // namespace usv::cli

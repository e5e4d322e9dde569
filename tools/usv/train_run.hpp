#pragma once
// A training run of `usv train`: its phases (one scenario, or the paper's curriculum), the demo
// sets they use, metrics.csv, checkpoints and resume, and the final artefacts in the output
// folder (docs/cli.md).

#include "usvrl/demos/demos.hpp"
#include "usvrl/ppo/trainer.hpp"
#include "usvrl/sac/sac_trainer.hpp"

#include "usv/scenario.hpp"

#include <map>
#include <string>
#include <vector>

namespace usv::cli {

/// `usv train --algo`: what learns (docs/learner.md).
enum class TrainAlgo { kPpo, kPpoDemo, kSac };

/// The command-line names of TrainAlgo ("ppo", "ppo-demo", "sac"), as checkpoints record them.
const std::map<std::string, TrainAlgo>& train_algo_names();
std::string to_string(TrainAlgo algo);

struct TrainPhase {
  std::string scenario;                // name or file
  long long steps = 0;                 // environment steps of this phase
  std::string demo_file;               // demonstrations; empty: the scripted expert's, generated
  std::vector<std::string> overrides;  // TOML lines merged over this phase's file after --set
};

struct TrainRunOptions {
  std::vector<TrainPhase> phases;
  std::vector<std::string> scenario_overrides;  // --set: TOML lines merged over every phase's file
  rl::TrainSpec spec;                           // spec.demos is set per phase (ppo, ppo-demo)
  rl::SacTrainSpec sac_spec;                    // algo sac: its seed, worlds and threads are spec's
  TrainAlgo algo = TrainAlgo::kPpo;
  std::string profile;
  std::string out;
  int demo_episodes = 200;  // expert episodes generated per phase when no file is given
  int checkpoint_every = 5;
  long long snapshot_every = 0;  // env steps between DIR/snapshots/policy_<steps>.usvpol (0: none)
  bool resume = false;
  bool quiet = false;
  bool trace = false;  // also DIR/trace.csv (PPO; docs/learner.md#traces)
};

/// The paper's curriculum (Sec. 4.2, Table 3): phase 1 for 100,000 steps, then phase 2 for
/// 200,000.
std::vector<TrainPhase> paper_curriculum();

/// The open-sea curriculum (docs/learner.md#training-at-scale-the-open-sea-profile): the paper's
/// two phases, then generated water (scenarios/open-sea.toml), at the scale of the open-sea
/// profile.
std::vector<TrainPhase> open_sea_curriculum();

/// The traffic curriculum (docs/traffic.md#training): the open-sea curriculum with the target
/// channel on, then generated traffic (scenarios/traffic/train.toml), with the open-sea profile.
std::vector<TrainPhase> traffic_curriculum();

/// The open-sea-memory curriculum (docs/learner.md#memory-and-view): phases 1 and 2 as the
/// open-sea curriculum's, then 10 M steps of scenarios/open-sea-memory.toml's generated water,
/// with that file's wide lidar in every phase.
std::vector<TrainPhase> open_sea_memory_curriculum();

/// The scenario of every phase, with the run's --set overrides, then the phase's own.
std::vector<ScenarioSpec> load_phases(const TrainRunOptions& options);

/// The progress line's ETA [s] of `total` steps with `done` taken at `per_second`: 0 once done
/// (the last update of a run steps past its total).
inline double eta_seconds(long long done, long long total, double per_second) {
  return done < total && per_second > 0 ? static_cast<double>(total - done) / per_second : 0.0;
}

/// Runs (or resumes) the whole run; throws InputError on bad input.
void run_training(const TrainRunOptions& options);

/// The same run with SAC (train_sac.cpp): metrics.csv, policy.usvpol and reward_curve.svg; no
/// checkpoint (the caller refuses --resume).
void run_sac_training(const TrainRunOptions& options);

}  // namespace usv::cli

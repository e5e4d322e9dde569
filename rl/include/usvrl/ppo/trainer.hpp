#pragma once
/// @file trainer.hpp
/// On-policy training: batched rollouts from a BatchEnv, PPO updates, per-update metrics.

#include "usvrl/demos/demos.hpp"
#include "usvrl/nn/batched_forward.hpp"
#include "usvrl/ppo/ppo.hpp"
#include "usvrl/train/collector.hpp"
#include "usvrl/train/metrics.hpp"

#include "usv/env.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace usv::rl {

class ExpertPilot;

/// How demonstrations enter the update, and why the two modes differ
/// (docs/learner.md#demonstrations-two-modes).
enum class DemoMode {
  kPaper,  // demo transitions are ordinary samples of the clipped surrogate, scored under the
           // old policy (Sec. 3.2); the critic fits their returns too
  kBc,     // a separate behaviour-cloning term with a weight lambda_0 * lambda_1^k that decays
           // per update (DAPG); everything else sees on-policy samples only
};

struct TrainSpec {
  PpoSpec ppo = paper_profile();
  int worlds = 15;          // lockstep worlds; worlds x rollout_steps samples per update
  int rollout_steps = 200;  // 15 x 200 = 3,000: the paper's update_timestep (Table 3)
  long long total_steps = 100000;
  std::uint64_t seed = 1;
  double initial_std = 0.5;  // of the Gaussian policy
  bool learn_std = true;     // the paper keeps it fixed (PPO-PyTorch action_std)
  int threads = 2;
  /// Demonstrations mixed into every batch (the paper's mode, Sec. 3.2): a fraction rho of each
  /// update's samples are demo transitions, entering the clipped surrogate as ordinary samples
  /// scored under the old policy. rho = 0 is plain PPO, bitwise.
  const DemoSet* demos = nullptr;
  double demo_fraction = 0.0;
  DemoMode demo_mode = DemoMode::kPaper;
  double bc_weight = 3.0;  // lambda_0 (bc mode)
  double bc_decay = 0.97;  // lambda_1, per update since the demonstrations were attached
  /// Expert labels (bc mode; docs/learner.md#expert-labels): at every step, the scripted expert,
  /// which knows the map, labels the state of `label_worlds` of the worlds (every W /
  /// label_worlds-th) with the action it would take there, and the newest `label_capacity` of
  /// these (observation, action) pairs join the demonstrations in the bc term: the policy learns
  /// the expert's answer in the states its own driving reaches (DAgger, Ross et al. 2011).
  /// label_worlds is a count: W = 1,024 and label_worlds = 512 label every second world. Labels
  /// need bc mode and label_capacity >= 1 (InputError otherwise); rho = 0 or lambda_0 = 0 turns
  /// them off with the bc term.
  int label_worlds = 0;
  int label_capacity = 0;
  /// Steps of the whole run, over which the learning rate anneals (0: total_steps); a
  /// curriculum sets it to the sum of its phases.
  long long schedule_steps = 0;
  /// The ranks that share the worlds (docs/distributed.md): rank r steps worlds
  /// [r W / R, (r + 1) W / R) and holds PPO shards [r S / R, (r + 1) S / R). Null: one process.
  bool trace = false;  // fill UpdateMetrics::ppo.trace and ::observations (docs/learner.md#traces)
  const dist::Communicator* comm = nullptr;
};

/// The raw observations of one rollout (before any normaliser), for the trace: how the water
/// looks to the policy in this phase (docs/learner.md#traces).
struct ObservationTrace {
  double goal_distance_mean = 0, goal_distance_max = 0;  // observation entry 0
  double surge_mean = 0;                                 // entry 2
  double nearest_range_mean = 0;  // the smallest lidar entry of each sample, averaged
};

/// Where an update's wall time went (`usv bench train`): stepping the worlds, the networks'
/// inference during the rollout (actions, values), the expert's labels, and the update
/// (returns, demonstrations and the PPO epochs); the rest of the wall time is bookkeeping
/// (normaliser, copies, metrics).
struct UpdateTimes {
  double env_seconds = 0, inference_seconds = 0, label_seconds = 0, update_seconds = 0;
};

/// One row of metrics.csv: the episodes since the last update and this update's statistics.
struct UpdateMetrics : EpisodeMetrics {
  PpoStats ppo;
  UpdateTimes times;
  double demo_weight = 0;  // lambda_k of the bc term (0 when none)
  ObservationTrace observations;
};

class Trainer {
 public:
  /// Starts phase 0 on `scenario` with spec.demos. Refuses (InputError) worlds that do not split
  /// into spec.ppo.shards shards, or shards that the ranks cannot share (dist/tree_sum.hpp).
  Trainer(const ScenarioSpec& scenario, const TrainSpec& spec);
  ~Trainer();
  Trainer(Trainer&&);
  Trainer& operator=(Trainer&&);
  /// Moves training to curriculum phase `phase` on `scenario` (same observation size): networks,
  /// optimisers and the normaliser carry over, the worlds start fresh episodes, `demos` (may be
  /// null) replace the previous set, and run() then trains until `total_steps` in all. Entering
  /// the phase a checkpoint was taken in keeps that phase's demo cursor and bc schedule.
  void begin_phase(int phase, const ScenarioSpec& scenario, const DemoSet* demos,
                   long long total_steps);
  /// Runs until total_steps, calling `on_update` after every update.
  void run(const std::function<void(const UpdateMetrics&)>& on_update);

  /// The whole learner state (networks, optimisers, normaliser, counters) in a checksummed
  /// binary file written atomically; `config` names the run's settings, and loading refuses a
  /// checkpoint of other settings. Resumed worlds start fresh episodes: a resumed run is
  /// reproducible from its checkpoint, not bitwise the uninterrupted run (docs/learner.md).
  void save_checkpoint(const std::string& path, const std::string& config) const;
  void load_checkpoint(const std::string& path, const std::string& config);

  const ActorCritic& model() const { return model_; }
  ActorCritic& model() { return model_; }
  long long steps() const { return steps_; }
  int updates() const { return updates_; }
  int phase() const { return phase_; }

 private:
  /// One shard's worlds in this update: their rollout (time-major over the shard's worlds), its
  /// returns and advantages, the batch the update sees (the rollout, joined with the shard's share
  /// of the demo samples in paper mode) and the episodes that ended in them.
  struct Shard {
    Rollout rollout, batch;
    RowVector returns, advantages;
    EpisodeMetrics episodes;
  };
  void restart_worlds(const ScenarioSpec& scenario);
  void attach_demos(const DemoSet* demos);
  void collect(UpdateMetrics& metrics);
  /// Step t of the rollout: every shard's actions, the policy's mean at the normalised `obs`
  /// plus its exploration `noise`, into `actions` [action_dim x local worlds] and the shard's
  /// rollout with the observations (`mean`: scratch).
  void act(int t, const Matrix& obs, const Matrix& noise, Matrix& mean, Matrix& actions,
           UpdateMetrics& metrics);
  /// Step t's rewards and ends into every shard's rollout, and the values of the truncated
  /// worlds' final observations where bootstrap_truncation asks (`final_obs`, `values`:
  /// scratch).
  void record_step(int t, Matrix& final_obs, Matrix& values);
  /// The values of every shard's rollout and of the states after it (`obs`, `values`: scratch),
  /// and the shards' `episodes`.
  void value_rollouts(Matrix& obs, Matrix& values, const std::vector<EpisodeMetrics>& episodes,
                      UpdateMetrics& metrics);
  /// Merges this step's raw observations [obs_dim x local worlds] into the normaliser: each
  /// shard's moments, gathered from every rank and merged shard after shard.
  void update_normalizer(const Matrix& raw);
  /// The episodes of every shard, added shard after shard into `metrics`.
  void gather_episodes(UpdateMetrics& metrics);
  /// Joins the next demo transitions (whole episodes, cycling through the set) to the shards'
  /// batches, shard s taking the s-th of S equal slices.
  void mix_demos();
  /// The bc term of this update: the demo set and the expert's labels, normalised with the
  /// current statistics.
  DemoTerm bc_term();
  /// A new expert for the labelled worlds of `scenario` (none unless spec_.label_worlds).
  void start_labeller(const ScenarioSpec& scenario);
  /// The expert's actions in the labelled worlds' states now (`raw`: this rank's observations
  /// before the normaliser), gathered over the ranks into the newest labels.
  void label_states(const Matrix& raw);
  /// Sets the optimisers' rates for the coming update (anneal_learning_rate).
  void anneal_learning_rates();
  int ranks() const { return spec_.comm != nullptr ? spec_.comm->size() : 1; }
  TrainSpec spec_;
  int shard_worlds_;  // W / S
  int first_shard_;   // this rank's first shard
  Collector collector_;
  ActorCritic model_;
  BatchedForward inference_;  // the rollout's actions and values on spec_.threads
  int obs_dim_;
  std::vector<Shard> shards_;  // this rank's
  const DemoSet* demos_ = nullptr;
  Matrix demo_observations_raw_, demo_actions_;  // (dim x transitions)
  long long steps_ = 0;
  int updates_ = 0;
  int phase_ = 0;
  int phase_updates_ = 0;  // updates since this phase's demonstrations were attached
  std::size_t next_demo_ = 0;
  std::unique_ptr<ExpertPilot> labeller_;
  int label_stride_ = 1;                           // every label_stride_-th world is labelled
  Matrix label_observations_raw_, label_actions_;  // (dim x label_capacity) ring
  long long labels_written_ = 0;                   // since the run began
  Matrix label_rows_, label_gathered_;   // (dim + 2 x labelled worlds) this step's, this rank's/all
  Matrix bc_observations_, bc_actions_;  // the bc term's: demos, then labels
  double wall_offset_ = 0;  // [s] spent before this run() (earlier phases, before a resume)
  bool resumed_ = false;
};

/// A metrics.csv row of a PPO update (metrics_header() heads the file).
std::string metrics_row(const UpdateMetrics& m);

/// trace.csv (`usv train --trace`): its header, and the row of an update (PpoTrace and
/// ObservationTrace; docs/learner.md#traces). The first column is env_steps, as in metrics.csv.
std::string trace_header();
std::string trace_row(const UpdateMetrics& m);

}  // namespace usv::rl

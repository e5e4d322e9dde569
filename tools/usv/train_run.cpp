// usv train's run: phases, demonstrations, metrics.csv, checkpoints, resume.
#include "train_run.hpp"

#include "usvplot/curves.hpp"
#include "usvrl/dist/communicator.hpp"
#include "usvrl/policy/policy_file.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"
#include "usv/files.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

namespace usv::cli {
namespace {

namespace fs = std::filesystem;

}  // namespace

std::vector<ScenarioSpec> load_phases(const TrainRunOptions& o) {
  std::vector<ScenarioSpec> scenarios;
  for (const TrainPhase& p : o.phases) {
    std::vector<std::string> overrides = o.scenario_overrides;
    overrides.insert(overrides.end(), p.overrides.begin(), p.overrides.end());
    scenarios.push_back(load_scenario_file(resolve_scenario_path(p.scenario), overrides));
    // refused before the training, not by the policy file's writer after it
    if (scenarios.back().observation.memory.sectors > 0) {
      throw InputError(scenarios.back().source +
                       ": observation.memory: a policy file's contract does not carry the "
                       "obstacle memory channel yet (docs/learner.md#memory-and-view)");
    }
  }
  return scenarios;
}

namespace {

// Every setting that shapes the learning, so a resume under other settings is refused; the step
// budget is left out, so a finished run can be extended.
std::string run_config(const TrainRunOptions& o, const std::vector<ScenarioSpec>& scenarios) {
  std::ostringstream c;
  c << "algo=" << to_string(o.algo) << ";profile=" << o.profile << ";seed=" << o.spec.seed
    << ";worlds=" << o.spec.worlds << ";rollout=" << o.spec.rollout_steps;
  // the rank count is left out: a run resumes on any number of ranks (docs/distributed.md)
  if (o.spec.ppo.shards != 1) c << ";shards=" << o.spec.ppo.shards;
  if (o.algo == TrainAlgo::kPpoDemo) {
    c << ";demo_mode=" << (o.spec.demo_mode == rl::DemoMode::kBc ? "bc" : "paper")
      << ";rho=" << o.spec.demo_fraction << ";bc_weight=" << o.spec.bc_weight
      << ";bc_decay=" << o.spec.bc_decay;
    if (o.spec.label_worlds > 0) {
      c << ";labels=" << o.spec.label_worlds << "x" << o.spec.label_capacity;
    }
  }
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    c << ";phase" << i << "=" << scenarios[i].name;
    if (i + 1 < scenarios.size()) c << ":" << o.phases[i].steps;
  }
  for (const std::string& line : o.scenario_overrides) c << ";set=" << line;
  return c.str();
}

// The demonstrations of each phase: the given file, or the scripted expert's episodes, generated
// by a fresh run into the output folder, where a resume finds the same set.
// With several ranks rank 0 writes the file and every rank reads it (the output folder is shared).
std::vector<std::unique_ptr<rl::DemoSet>> phase_demos(const TrainRunOptions& o,
                                                      const std::vector<ScenarioSpec>& scenarios) {
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  std::vector<std::unique_ptr<rl::DemoSet>> sets(scenarios.size());
  if (o.algo != TrainAlgo::kPpoDemo) return sets;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const BatchEnv probe(scenarios[i], EnvConfig{});
    std::string file = o.phases[i].demo_file;
    if (file.empty()) {
      file = (fs::path(o.out) / ("demos_" + scenarios[i].name + ".usvdemo")).string();
      if (comm.root() && (!o.resume || !fs::exists(file))) {
        rl::save_demos(
            rl::generate_expert_demos(scenarios[i], o.demo_episodes, o.spec.seed + 7919 * i), file);
      }
      comm.barrier();
    }
    sets[i] = std::make_unique<rl::DemoSet>(rl::load_demos(file, probe.obs_dim()));
  }
  return sets;
}

// Keeps the rows of metrics.csv (or trace.csv, headed by `header`) up to the checkpoint's step
// count (later rows belong to updates the checkpoint does not hold), rewritten atomically. A kill
// can leave a last row without its newline, or a row cut short: such rows, and any row whose
// env_steps does not increase, are dropped, so the kept file has whole rows only, each once
// (docs/reliability.md).
void truncate_metrics(const std::string& path, const std::string& header, long long steps) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the metrics of the run to resume");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  if (text.compare(0, header.size() + 1, header + "\n") != 0) {
    throw InputError(path + ":1: header differs from this version's metrics columns");
  }
  const auto columns = std::count(header.begin(), header.end(), ',');
  std::string kept = header + "\n";
  long long last_steps = -1;
  std::size_t begin = header.size() + 1;
  // a line without its newline is a row whose write was cut: never kept
  for (std::size_t end = text.find('\n', begin); end != std::string::npos;
       begin = end + 1, end = text.find('\n', begin)) {
    const std::string line = text.substr(begin, end - begin);
    if (line.empty() || std::count(line.begin(), line.end(), ',') != columns) continue;
    long long row_steps = 0;
    try {
      std::size_t used = 0;
      row_steps = std::stoll(line.substr(0, line.find(',')), &used);
      if (used != line.find(',')) continue;
    } catch (const std::exception&) {
      continue;
    }
    if (row_steps <= steps && row_steps > last_steps) {
      kept += line + "\n";
      last_steps = row_steps;
    }
  }
  write_file_atomic(path, kept);
}

// What rank 0 writes into the output folder as the run goes: metrics.csv (and trace.csv) row by
// row, the checkpoints, the policy snapshots, and the progress line.
struct RunOutput {
  RunOutput(const TrainRunOptions& options, std::string run_config, bool is_root);
  // A fresh run's headers, or a resumed run's rows cut back to its checkpoint's `steps`.
  void open_tables(bool resume, long long steps);
  // The policy as it stands, for success-against-steps curves
  // (docs/learner.md#training-at-scale-the-open-sea-profile): the first snapshot after `steps`.
  void start_snapshots(long long steps);
  // An update `m` of phase `p`, on `scenario`.
  void update(rl::Trainer& trainer, const rl::UpdateMetrics& m, int p,
              const ScenarioSpec& scenario);
  // The last checkpoint, the policy (with its contract, for libusvpolicy) and the reward curve.
  void finish(rl::Trainer& trainer, const ScenarioSpec& last);

  const TrainRunOptions& o;
  const std::string metrics_path, checkpoint_path, trace_path;
  const fs::path snapshots;
  const std::string config;
  const bool root, quiet;
  std::ofstream csv, trace;
  long long next_snapshot = o.snapshot_every;
  long long total = 0;               // steps of all phases
  std::vector<long long> phase_end;  // each phase's last step
};

RunOutput::RunOutput(const TrainRunOptions& options, std::string run_config, bool is_root)
    : o(options),
      metrics_path((fs::path(o.out) / "metrics.csv").string()),
      checkpoint_path((fs::path(o.out) / "checkpoint.usvckpt").string()),
      trace_path((fs::path(o.out) / "trace.csv").string()),
      snapshots(fs::path(o.out) / "snapshots"),
      config(std::move(run_config)),
      root(is_root),
      quiet(o.quiet || std::getenv("CI") != nullptr || !root) {
  for (const TrainPhase& p : o.phases) phase_end.push_back(total += p.steps);
}

void RunOutput::open_tables(bool resume, long long steps) {
  if (resume) {
    truncate_metrics(metrics_path, rl::metrics_header(), steps);
  } else {
    write_file_atomic(metrics_path, rl::metrics_header() + "\n");
  }
  csv.open(metrics_path, std::ios::app);
  if (!csv) throw InputError(metrics_path + ": cannot open for writing");
  if (!o.trace) return;
  // a resumed run continues its trace when it has one
  if (resume && fs::exists(trace_path)) {
    truncate_metrics(trace_path, rl::trace_header(), steps);
  } else {
    write_file_atomic(trace_path, rl::trace_header() + "\n");
  }
  trace.open(trace_path, std::ios::app);
  if (!trace) throw InputError(trace_path + ": cannot open for writing");
}

void RunOutput::start_snapshots(long long steps) {
  std::error_code error;
  fs::create_directories(snapshots, error);
  if (error) throw InputError(snapshots.string() + ": cannot create the snapshot folder");
  while (next_snapshot <= steps) next_snapshot += o.snapshot_every;
}

void RunOutput::update(rl::Trainer& trainer, const rl::UpdateMetrics& m, int p,
                       const ScenarioSpec& scenario) {
  // metrics.csv is appended row by row (a kill loses at most the row being written; a resume
  // cuts it back to the checkpoint); the checkpoint itself is atomic
  if (!root) return;
  csv << rl::metrics_row(m) << "\n" << std::flush;
  if (o.trace) trace << rl::trace_row(m) << "\n" << std::flush;
  if (trainer.updates() % o.checkpoint_every == 0) {
    trainer.save_checkpoint(checkpoint_path, config);
  }
  if (o.snapshot_every > 0 && m.env_steps >= next_snapshot) {
    rl::Policy snapshot = rl::policy_from_model(trainer.model(), scenario.name,
                                                describe(scenario).observation_layout);
    snapshot.contract = rl::observation_contract(scenario);
    rl::save_policy(snapshot,
                    (snapshots / ("policy_" + std::to_string(m.env_steps) + ".usvpol")).string());
    while (next_snapshot <= m.env_steps) next_snapshot += o.snapshot_every;
  }
  if (!quiet) {
    const double eta = eta_seconds(m.env_steps, total, m.steps_per_second);
    std::printf(
        "\rphase %d %9lld steps  %7.0f steps/s  return %8.2f  success %4.0f %%  ETA %5.0f s", p + 1,
        m.env_steps, m.steps_per_second, m.mean_return, 100 * m.success_rate, eta);
    std::fflush(stdout);
  }
}

void RunOutput::finish(rl::Trainer& trainer, const ScenarioSpec& last) {
  csv.close();
  trainer.save_checkpoint(checkpoint_path, config);
  const std::string policy_path = (fs::path(o.out) / "policy.usvpol").string();
  const std::string curve_path = (fs::path(o.out) / "reward_curve.svg").string();
  rl::Policy policy =
      rl::policy_from_model(trainer.model(), last.name, describe(last).observation_layout);
  policy.contract = rl::observation_contract(last);  // for libusvpolicy
  rl::save_policy(policy, policy_path);
  plot::save_reward_curve(metrics_path, curve_path);
  std::printf("wrote %s, %s, %s and %s (%lld steps, %d updates)\n", metrics_path.c_str(),
              checkpoint_path.c_str(), policy_path.c_str(), curve_path.c_str(), trainer.steps(),
              trainer.updates());
}

}  // namespace

const std::map<std::string, TrainAlgo>& train_algo_names() {
  static const std::map<std::string, TrainAlgo> names{
      {"ppo", TrainAlgo::kPpo}, {"ppo-demo", TrainAlgo::kPpoDemo}, {"sac", TrainAlgo::kSac}};
  return names;
}

std::string to_string(TrainAlgo algo) {
  for (const auto& [name, value] : train_algo_names()) {
    if (value == algo) return name;
  }
  return "unknown";
}

std::vector<TrainPhase> paper_curriculum() {
  return {TrainPhase{"phase1", 100000, "", {}}, TrainPhase{"phase2", 200000, "", {}}};
}

std::vector<TrainPhase> open_sea_curriculum() {
  return {TrainPhase{"phase1", 600000, "", {}}, TrainPhase{"phase2", 1400000, "", {}},
          TrainPhase{"open-sea", 6000000, "", {}}};
}

std::vector<TrainPhase> traffic_curriculum() {
  // the traffic scenarios' target channel (4 vessels within 50 m) from the first phase on, so
  // that every phase has the observation the traffic phase adds the vessels to
  const std::vector<std::string> channel = {"observation.targets.count = 4"};
  std::vector<TrainPhase> phases = open_sea_curriculum();
  for (TrainPhase& p : phases) p.overrides = channel;
  phases.push_back(TrainPhase{"traffic/train", 7000000, "", {}});
  // static water last, so that the curriculum does not end on traffic alone (docs/traffic.md)
  phases.push_back(TrainPhase{"open-sea", 500000, "", channel});
  return phases;
}

std::vector<TrainPhase> open_sea_memory_curriculum() {
  std::vector<TrainPhase> phases = open_sea_curriculum();
  // 10 M steps of fenced water: 4 M more than the open-sea phase gained 8 barrier successes of
  // 300, 10 M more one (docs/learner.md#memory-and-view)
  phases.back().scenario = "open-sea-memory";
  phases.back().steps = 10000000;
  const std::vector<std::string> lidar =
      rl::lidar_overrides(load_scenario_file(resolve_scenario_path(phases.back().scenario)).lidar);
  for (std::size_t i = 0; i + 1 < phases.size(); ++i) phases[i].overrides = lidar;
  return phases;
}

void run_training(const TrainRunOptions& o) {
  const rl::dist::Communicator& comm = rl::dist::Communicator::world();
  if (o.algo == TrainAlgo::kSac && comm.size() > 1) {
    throw InputError("train: --algo sac runs on one rank (" + std::to_string(comm.size()) +
                     " started; docs/distributed.md)");
  }
  if (o.algo == TrainAlgo::kSac) return run_sac_training(o);
  const std::vector<ScenarioSpec> scenarios = load_phases(o);
  // every rank steps its share of the worlds; rank 0 alone writes the output folder
  const bool root = comm.root();
  std::error_code error;
  if (root) fs::create_directories(o.out, error);
  if (error) throw InputError(o.out + ": cannot create the output folder");
  comm.barrier();
  RunOutput out(o, run_config(o, scenarios), root);
  const auto demos = phase_demos(o, scenarios);

  rl::TrainSpec spec = o.spec;
  spec.schedule_steps = 0;
  for (const TrainPhase& p : o.phases) spec.schedule_steps += p.steps;
  spec.demos = demos[0].get();
  spec.comm = &comm;
  spec.trace = o.trace;
  rl::Trainer trainer(scenarios[0], spec);
  // a run killed before its first checkpoint (its metrics.csv is there, no checkpoint yet) has
  // nothing to resume: it starts over; a folder where no run began is refused (cannot open)
  const bool resume =
      o.resume && (fs::exists(out.checkpoint_path) || !fs::exists(out.metrics_path));
  if (o.resume && !resume && root) {
    std::printf("no checkpoint in %s yet: starting from the beginning\n", o.out.c_str());
  }
  if (resume) trainer.load_checkpoint(out.checkpoint_path, out.config);
  if (root) out.open_tables(resume, trainer.steps());
  if (root && o.snapshot_every > 0) out.start_snapshots(trainer.steps());
  for (int p = trainer.phase(); p < static_cast<int>(scenarios.size()); ++p) {
    trainer.begin_phase(p, scenarios[p], demos[p].get(), out.phase_end[p]);
    trainer.run([&](const rl::UpdateMetrics& m) { out.update(trainer, m, p, scenarios[p]); });
  }
  if (!out.quiet) std::printf("\n");
  if (root) out.finish(trainer, scenarios.back());
}

}  // namespace usv::cli

// usv train: PPO or demonstration-enhanced PPO on a scenario or the paper's curriculum.
#include "cli_options.hpp"
#include "cli_support.hpp"
#include "commands.hpp"
#include "train_run.hpp"
#include "usvrl/ppo/profile_file.hpp"
#include "usvrl/sac/sac.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace usv::cli {

namespace {

// SAC has no checkpoints and no demonstrations (docs/learner.md#sac): their flags are refused,
// never ignored.
void refuse_ppo_only_flags(const CLI::App& train) {
  for (const char* flag : {"--resume", "--checkpoint-every", "--demos", "--demo-mode",
                           "--demo-fraction", "--bc-weight", "--bc-decay", "--demo-episodes"}) {
    if (train.count(flag) > 0) {
      throw InputError(std::string("train: ") + flag +
                       " is not supported with --algo sac (no SAC checkpoints or "
                       "demonstrations; docs/learner.md#sac)");
    }
  }
}

struct TrainOptions {
  std::string scenario = "phase1";
  std::string curriculum;
  std::vector<std::string> overrides;
  TrainAlgo algo = TrainAlgo::kPpo;  // or kPpoDemo with --curriculum, unless --algo says
  std::string profile = "modern";
  std::string demo_mode = "bc";
  long long steps = 100000;
  std::vector<long long> phase_steps;  // --curriculum: steps of each phase
  std::uint64_t seed = 1;
  int worlds = 0;         // 0: the profile's (PPO), 30 (SAC)
  int rollout_steps = 0;  // 0: the profile's
  int threads = 2;
  int shards = 0;  // 0: the profile's
  std::string out;
  std::vector<std::string> demos;
  double demo_fraction = 0.25;
  double bc_weight = 3.0;
  double bc_decay = 0.97;
  int demo_episodes = 200;
  int checkpoint_every = 5;
  long long snapshot_every = 0;
  bool resume = false;
  bool quiet = false;
  bool trace = false;
};

// What is trained: the scenario or curriculum, the algorithm, its profile and the steps.
void add_learning_options(CLI::App* train, const std::shared_ptr<TrainOptions>& o) {
  add_scenario_option(train, o->scenario, "scenario name or file (without --curriculum)");
  train
      ->add_option("--curriculum", o->curriculum,
                   "paper: phase 1 for 100,000 steps, then phase 2 for 200,000 (Sec. 4.2); "
                   "open-sea: phases 1 and 2, then generated water, with the open-sea profile; "
                   "traffic: open-sea with the target channel, then generated traffic "
                   "(docs/traffic.md#training); defaults to --algo ppo-demo")
      ->check(CLI::IsMember({"paper", "open-sea", "traffic"}));
  // parsed straight into TrainAlgo: only the names are accepted, never their numbers
  std::vector<std::string> algo_names;
  for (const auto& [name, algo] : train_algo_names()) algo_names.push_back(name);
  train
      ->add_option_function<std::string>(
          "--algo", [o](const std::string& name) { o->algo = train_algo_names().at(name); },
          "ppo, ppo-demo or sac (default ppo; ppo-demo with --curriculum)")
      ->check(CLI::IsMember(algo_names));
  train
      ->add_option("--profile", o->profile,
                   "PPO profile: paper (Table 3), modern, or a profile file (scenarios/ppo/); "
                   "with --algo sac a SAC profile: default, or a file (scenarios/sac/)")
      ->capture_default_str();
  train
      ->add_option("--demo-mode", o->demo_mode,
                   "paper: demos are surrogate samples scored under the old policy (Sec. 3.2); "
                   "bc: a separate behaviour-cloning term with a decaying weight (DAPG)")
      ->check(CLI::IsMember({"paper", "bc"}))
      ->capture_default_str();
  train->add_option("--steps", o->steps, "environment steps (without --curriculum)")
      ->check(CLI::Range(1LL, 1000000000LL))
      ->capture_default_str();
  train
      ->add_option("--phase-steps", o->phase_steps,
                   "with --curriculum: environment steps of each phase, comma-separated "
                   "(default 100000,200000)")
      ->delimiter(',')
      ->check(CLI::Range(1LL, 1000000000LL));
}

// The seed and the batch: worlds, rollout, threads and shards.
void add_batch_options(CLI::App* train, TrainOptions& o) {
  add_seed_option(train, o.seed, "seed");
  train
      ->add_option("--worlds", o.worlds,
                   "lockstep worlds (default: the PPO profile's [rollout] worlds; SAC: 30)")
      ->check(CLI::Range(1, 1 << 20));
  train
      ->add_option("--rollout-steps", o.rollout_steps,
                   "PPO: steps of every world between updates (default: the profile's; samples "
                   "per update = worlds x rollout steps)")
      ->check(CLI::Range(1, 100000));
  add_threads_option(train, o.threads, "threads of each rank");
  train
      ->add_option("--shards", o.shards,
                   "PPO: split the worlds into this many shards whose gradients add in a fixed "
                   "order, so mpirun -np R (R dividing it) trains the same policy "
                   "(default: the profile's, 1; docs/distributed.md)")
      ->check(CLI::Range(1, 4096));
}

// ppo-demo's demonstrations and their weight in the update.
void add_demo_options(CLI::App* train, TrainOptions& o) {
  train->add_option("--demos", o.demos,
                    "demonstration file, one per phase (ppo-demo; default: the scripted "
                    "expert's episodes, generated into DIR)");
  train
      ->add_option("--demo-fraction", o.demo_fraction,
                   "share of every batch taken from the demonstrations (rho)")
      ->check(CLI::Range(0.0, 0.9))
      ->capture_default_str();
  train->add_option("--bc-weight", o.bc_weight, "bc mode: lambda_0")
      ->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  train->add_option("--bc-decay", o.bc_decay, "bc mode: lambda_1, per update")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  train->add_option("--demo-episodes", o.demo_episodes, "expert episodes generated per phase")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
}

// The output folder: checkpoints, snapshots, resume, progress and traces.
void add_output_options(CLI::App* train, TrainOptions& o) {
  train->add_option("--checkpoint-every", o.checkpoint_every, "updates between checkpoints")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  train
      ->add_option("--snapshot-every", o.snapshot_every,
                   "also write the policy every N env steps to DIR/snapshots/policy_<steps>.usvpol "
                   "(success-against-steps curves)")
      ->check(CLI::Range(1LL, 1000000000LL));
  add_out_option(train, o.out);
  train->add_flag("--resume", o.resume, "continue from DIR/checkpoint.usvckpt");
  train->add_flag("--quiet", o.quiet, "no progress line (also when CI is set)");
  train->add_flag("--trace", o.trace,
                  "also write DIR/trace.csv: per-update diagnostics of the PPO update, on-policy "
                  "samples and demonstrations apart (docs/learner.md#traces)");
}

// The phases: the scenario, or the curriculum with --phase-steps and --demos.
std::vector<TrainPhase> phases_of(const TrainOptions& o, TrainAlgo algo, const CLI::App& train) {
  std::vector<TrainPhase> phases =
      o.curriculum == "paper"      ? paper_curriculum()
      : o.curriculum == "open-sea" ? open_sea_curriculum()
      : o.curriculum == "traffic"
          ? traffic_curriculum()
          : std::vector<TrainPhase>{TrainPhase{o.scenario, o.steps, "", {}}};
  if (!o.phase_steps.empty()) {
    if (o.curriculum.empty()) throw InputError("train: --phase-steps needs --curriculum");
    if (o.phase_steps.size() != phases.size()) {
      throw InputError("train: --phase-steps: " + std::to_string(o.phase_steps.size()) +
                       " values for " + std::to_string(phases.size()) + " phases");
    }
    for (std::size_t i = 0; i < phases.size(); ++i) phases[i].steps = o.phase_steps[i];
  }
  if (algo == TrainAlgo::kSac) refuse_ppo_only_flags(train);
  if (!o.demos.empty()) {
    if (algo != TrainAlgo::kPpoDemo) throw InputError("train: --demos needs --algo ppo-demo");
    if (o.demos.size() != phases.size()) {
      throw InputError("train: --demos: " + std::to_string(o.demos.size()) + " files for " +
                       std::to_string(phases.size()) + " phases");
    }
    for (std::size_t i = 0; i < o.demos.size(); ++i) phases[i].demo_file = o.demos[i];
  }
  return phases;
}

// The learner's settings: the profile's, then the flags over them.
void set_learner(const TrainOptions& o, const CLI::App& train, TrainRunOptions& run) {
  rl::TrainSpec& spec = run.spec;
  bool profile_demos = false;  // the profile's [demos] set the schedule
  if (run.algo != TrainAlgo::kSac) {
    const rl::LearnerProfile profile = rl::load_profile_file(rl::resolve_profile_path(o.profile));
    profile_demos = profile.demos.has_value();
    spec = rl::train_spec_of(profile);
    if (o.worlds > 0) spec.worlds = o.worlds;
    if (o.rollout_steps > 0) spec.rollout_steps = o.rollout_steps;
    if (o.shards > 0) spec.ppo.shards = o.shards;
  } else {
    for (const char* flag : {"--shards", "--rollout-steps"}) {
      if (train.count(flag) > 0) {
        throw InputError(std::string("train: ") + flag + " is a PPO setting (not with --algo sac)");
      }
    }
    spec.worlds = o.worlds > 0 ? o.worlds : 30;
  }
  spec.seed = o.seed;
  spec.threads = o.threads;
  if (run.algo == TrainAlgo::kPpoDemo) {
    // a flag overrides the profile's [demos] (already in spec), which overrides the flags'
    // defaults
    const auto use_flag = [&](const char* flag) { return train.count(flag) > 0 || !profile_demos; };
    if (use_flag("--demo-fraction")) spec.demo_fraction = o.demo_fraction;
    if (use_flag("--demo-mode")) {
      spec.demo_mode = o.demo_mode == "bc" ? rl::DemoMode::kBc : rl::DemoMode::kPaper;
    }
    if (use_flag("--bc-weight")) spec.bc_weight = o.bc_weight;
    if (use_flag("--bc-decay")) spec.bc_decay = o.bc_decay;
    if (spec.label_worlds > 0 && spec.demo_mode != rl::DemoMode::kBc) {
      throw InputError("train: profile " + o.profile +
                       ": [demos] label_worlds (expert labels) needs --demo-mode bc");
    }
  } else {
    spec.label_worlds = 0;  // the expert labels only for ppo-demo
  }
  if (run.algo == TrainAlgo::kSac) {
    const std::string name = train.count("--profile") > 0 ? o.profile : "default";
    run.sac_spec.sac = rl::load_sac_profile_file(rl::resolve_sac_profile_path(name));
  }
}

void run_train_command(TrainOptions& o, const CLI::App& train) {
  TrainRunOptions run;
  run.algo = train.count("--algo") > 0 ? o.algo
             : o.curriculum.empty()    ? TrainAlgo::kPpo
                                       : TrainAlgo::kPpoDemo;
  run.scenario_overrides = o.overrides;
  // the open-sea and traffic curricula train at scale unless a profile is named
  if (o.curriculum == "open-sea" && train.count("--profile") == 0) o.profile = "open-sea";
  if (o.curriculum == "traffic" && train.count("--profile") == 0) o.profile = "traffic";
  run.phases = phases_of(o, run.algo, train);
  set_learner(o, train, run);
  run.profile = o.profile;
  run.out = o.out;
  run.demo_episodes = o.demo_episodes;
  run.checkpoint_every = o.checkpoint_every;
  run.snapshot_every = o.snapshot_every;
  run.resume = o.resume;
  run.quiet = o.quiet;
  run.trace = o.trace;
  run_training(run);
}

}  // namespace

void add_train_command(CLI::App& app) {
  auto o = std::make_shared<TrainOptions>();
  CLI::App* train = app.add_subcommand(
      "train",
      "train a policy on a scenario or the paper's curriculum; writes DIR/metrics.csv (a row "
      "per update) and DIR/checkpoint.usvckpt (resumable with --resume)");
  add_learning_options(train, o);
  add_batch_options(train, *o);
  add_demo_options(train, *o);
  add_output_options(train, *o);
  add_scenario_overrides(train, o->overrides);
  train->callback([o, train] { run_train_command(*o, *train); });
}

}  // namespace usv::cli

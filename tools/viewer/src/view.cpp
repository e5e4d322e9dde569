// usv view: a policy live, or a demonstration set replayed (usvviewer/view.hpp).
#include "usvviewer/view.hpp"

#include "usvrl/demos/demos.hpp"
#include "usvrl/policy/policy_file.hpp"
#include "usvrl/policy/traffic_pilots.hpp"
#include "usvviewer/frame.hpp"

#include "usv/env.hpp"
#include "usv/error.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

namespace usv::viewer {
namespace {

constexpr const char* kViewHelp =
    "space: pause   .: one step   + / -: faster / slower\n"
    "r: restart the episode   n: next episode   q / esc: quit";

// Where the actions come from: the policy's deterministic action, or a demo episode's record.
class ActionSource {
 public:
  virtual ~ActionSource() = default;
  /// A fresh env at the start of the current episode.
  virtual std::unique_ptr<BatchEnv> begin(const ScenarioSpec& scenario) = 0;
  /// The env action for step `step` of the episode; false when a recorded episode is over.
  virtual bool action(const BatchEnv& env, int step, float* env_action) = 0;
  /// Moves on to the next episode; false when there is none.
  virtual bool next() = 0;
  virtual std::string describe() const = 0;
  /// For replays: step `step`'s recorded observation, or nullptr.
  virtual const float* recorded(int) const { return nullptr; }
};

class PolicySource : public ActionSource {
 public:
  /// Brings the policy's own lidar into `scenario` (rl::load_policy_for).
  PolicySource(const std::string& path, ScenarioSpec& scenario, std::uint64_t seed)
      : policy_(rl::load_policy_for(path, scenario)), path_(path), seed_(seed) {}
  std::unique_ptr<BatchEnv> begin(const ScenarioSpec& scenario) override {
    // episode k of world 0 under the seed: a restart replays it, next() draws the next one
    EnvConfig config;
    config.seed = seed_;
    auto env = std::make_unique<BatchEnv>(scenario, config);
    rl::attach_traffic_pilots(*env, 1);
    for (int k = 1; k < episode_; ++k) env->reset();
    return env;
  }
  bool action(const BatchEnv& env, int, float* env_action) override {
    policy_.act(env.observations(), 1, env_action);
    return true;
  }
  bool next() override {
    ++episode_;
    return true;
  }
  std::string describe() const override {
    return std::filesystem::path(path_).filename().string() + " (trained on " + policy_.scenario +
           "), seed " + std::to_string(seed_) + ", episode " + std::to_string(episode_);
  }

 private:
  rl::Policy policy_;
  std::string path_;
  std::uint64_t seed_;
  int episode_ = 1;
};

class DemoSource : public ActionSource {
 public:
  DemoSource(const std::string& path, const ScenarioSpec& scenario, int obs_dim)
      : set_(rl::load_demos(path, obs_dim)), path_(path) {
    if (set_.scenario != scenario.name) {
      throw InputError(path + ": scenario: the demonstrations are of " + set_.scenario + ", not " +
                       scenario.name + " (pass --scenario " + set_.scenario + ")");
    }
  }
  std::unique_ptr<BatchEnv> begin(const ScenarioSpec& scenario) override {
    // the recorded world and episode under the recorded seed (EnvConfig::first_world)
    const rl::DemoEpisode& e = set_.episodes[index_];
    EnvConfig config;
    config.seed = e.seed;
    config.first_world = e.world;
    auto env = std::make_unique<BatchEnv>(scenario, config);
    rl::attach_traffic_pilots(*env, 1);
    for (std::uint32_t k = 1; k < e.episode; ++k) env->reset();
    return env;
  }
  bool action(const BatchEnv&, int step, float* env_action) override {
    const rl::DemoEpisode& e = set_.episodes[index_];
    if (step >= e.steps()) return false;
    policy_to_env_action(&e.actions[2 * step], env_action);
    return true;
  }
  bool next() override {
    if (index_ + 1 >= set_.episodes.size()) return false;
    ++index_;
    return true;
  }
  std::string describe() const override {
    const rl::DemoEpisode& e = set_.episodes[index_];
    return std::filesystem::path(path_).filename().string() + ": " + std::to_string(index_ + 1) +
           " of " + std::to_string(set_.episodes.size()) + " (seed " + std::to_string(e.seed) +
           ", world " + std::to_string(e.world) + ", episode " + std::to_string(e.episode) + ")";
  }
  const float* recorded(int step) const override {
    const rl::DemoEpisode& e = set_.episodes[index_];
    return step < e.steps() ? e.observations.data() + static_cast<std::size_t>(step) * set_.obs_dim
                            : nullptr;
  }

 private:
  rl::DemoSet set_;
  std::string path_;
  std::size_t index_ = 0;
};

}  // namespace

ViewSummary run_view(const ViewOptions& options) {
  if (options.policy.empty() == options.demos.empty()) {
    throw InputError("view: give one of --policy and --demos");
  }
  ScenarioSpec scenario = options.scenario;
  std::unique_ptr<ActionSource> source;
  if (!options.policy.empty()) {
    source = std::make_unique<PolicySource>(options.policy, scenario, options.seed);
  } else {
    source = std::make_unique<DemoSource>(options.demos, scenario, describe(scenario).obs_dim);
  }
  const EnvSpec env_spec = describe(scenario);
  Session session(options.session, env_spec.action_period);
  ViewSummary summary;
  std::unique_ptr<BatchEnv> env = source->begin(scenario);
  Frame frame;
  float action[2] = {0, 0};
  float episode_return = 0;
  int step = 0;
  bool diverged = false;
  std::string last_line = "no episode finished yet";
  const auto show = [&] {
    capture_frame(*env, frame);
    frame.push = action[0];
    frame.turn = action[1];
    frame.episode_return = episode_return;
    frame.status = {source->describe(), last_line};
    if (diverged) frame.status.push_back("REPLAY LEFT THE RECORDING (another engine build?)");
    frame.help = kViewHelp;
    session.present(frame);
  };
  const auto restart = [&] {
    env = source->begin(scenario);
    frame.track_x.clear();
    frame.track_y.clear();
    episode_return = 0;
    step = 0;
    diverged = false;
    action[0] = action[1] = 0;
  };
  show();
  bool more = true;
  while (more && session.wait_for_action()) {
    if (session.take_restart()) restart();
    if (session.take_next()) {
      if (!source->next()) break;
      restart();
    }
    if (!source->action(*env, step, action)) break;  // a recording without its end
    if (const float* seen = source->recorded(step)) {
      const float* now = env->observations();
      for (int i = 0; i < env_spec.obs_dim; ++i) diverged |= std::abs(seen[i] - now[i]) > 1e-5f;
    }
    frame.track_x.push_back(static_cast<float>(env->state().hull_x[0]));
    frame.track_y.push_back(static_cast<float>(env->state().hull_y[0]));
    env->step(action);
    episode_return += env->rewards()[0];
    ++step;
    session.end_action();
    if (env->terminated()[0] || env->truncated()[0]) {
      const EpisodeRecord& r = env->episode_records()[0];
      ++summary.episodes;
      summary.success += r.outcome == Outcome::kSuccess;
      summary.collision += r.outcome == Outcome::kCollision;
      summary.lost += r.outcome == Outcome::kLost;
      summary.replay_mismatches += diverged;
      last_line = "last episode: " + std::string(outcome_name(r.outcome)) + " after " +
                  std::to_string(r.length) + " steps, return " +
                  std::to_string(r.episode_return).substr(0, 7);
      more = !(options.episodes > 0 && summary.episodes >= options.episodes) && source->next();
      if (more) restart();
    }
    show();
  }
  session.finish();
  return summary;
}

}  // namespace usv::viewer

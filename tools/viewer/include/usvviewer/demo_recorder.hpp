#pragma once
/// @file demo_recorder.hpp
/// Records the teleop's episodes into a demonstration set (docs/demos.md): every step's
/// observation, action, reward and done, the episode kept only when the env ends it (goal,
/// collision or the step limit: the `done` the learner's loader requires on the last step), and
/// the whole set rewritten atomically after each kept episode, so quitting or a crash never
/// loses what was saved. An episode cut short (quit, or discarded with R) is dropped.

#include "usvrl/demos/demos.hpp"

#include "usv/env.hpp"

#include <cstdint>
#include <string>

namespace usv::viewer {

class DemoRecorder {
 public:
  /// A recorder that writes `path` (JSON for ".json", binary otherwise). If the file exists, it
  /// is loaded first and new episodes are appended to it; InputError if it is not a valid demo
  /// set, or one of another scenario or observation size. Nothing is written before the first
  /// kept episode. `successes_only` drops collisions and lost episodes too.
  DemoRecorder(const std::string& path, const std::string& scenario, int obs_dim,
               bool successes_only = false);

  /// Episodes in the file when it was opened.
  int loaded_episodes() const { return loaded_; }
  /// The largest seed among them (0 for a new file): a new session picks another seed, so it
  /// does not drive the episodes of the last one again.
  std::uint64_t largest_seed() const { return largest_seed_; }

  /// Records the step about to be taken in world 0 of `env`: the observation the person saw and
  /// the env action (push in [0, 1], turn in [-1, 1]), stored in the policy's space.
  void begin_step(const BatchEnv& env, float push, float turn);
  /// Completes the step after env.step(): its reward and, if the episode ended, keeps it (and
  /// saves the file) or drops it by outcome. Returns true when an episode was saved.
  bool end_step(const BatchEnv& env, std::uint64_t seed);
  /// Drops the episode in progress. Reset the env next: the rest of an episode is not recorded
  /// as one (it is dropped when it ends).
  void discard();

  /// Steps recorded in the episode in progress.
  int current_steps() const { return current_.steps(); }
  /// Episodes kept (and saved) in this session, and episodes that ended but were dropped.
  int saved_episodes() const { return saved_; }
  int dropped_episodes() const { return dropped_; }
  const rl::DemoSet& demos() const { return set_; }

 private:
  std::string path_;
  bool successes_only_;
  rl::DemoSet set_;
  rl::DemoEpisode current_;
  std::uint32_t current_episode_ = 0;
  bool joined_late_ = false;
  int loaded_ = 0, saved_ = 0, dropped_ = 0;
  std::uint64_t largest_seed_ = 0;
};

}  // namespace usv::viewer

// The teleop's demonstration recorder (usvviewer/demo_recorder.hpp).
#include "usvviewer/demo_recorder.hpp"

#include "usv/error.hpp"

#include <algorithm>
#include <filesystem>

namespace usv::viewer {

DemoRecorder::DemoRecorder(const std::string& path, const std::string& scenario, int obs_dim,
                           bool successes_only)
    : path_(path), successes_only_(successes_only) {
  set_.scenario = scenario;
  set_.obs_dim = obs_dim;
  if (!std::filesystem::exists(path)) return;
  // append: the loader validates the whole file (and its observation size) first
  set_ = rl::load_demos(path, obs_dim);
  if (set_.scenario != scenario) {
    throw InputError(path + ": scenario: the file holds demonstrations of " + set_.scenario +
                     ", this session drives " + scenario + " (use another --out)");
  }
  loaded_ = static_cast<int>(set_.episodes.size());
  for (const rl::DemoEpisode& e : set_.episodes) largest_seed_ = std::max(largest_seed_, e.seed);
}

void DemoRecorder::begin_step(const BatchEnv& env, float push, float turn) {
  if (current_.steps() == 0) {
    current_episode_ = env.state().world_episode[0];
    // an episode joined after its start (discard() without a reset) is never complete
    joined_late_ = env.episode_steps()[0] != 0;
  }
  const float* obs = env.observations();
  current_.observations.insert(current_.observations.end(), obs, obs + set_.obs_dim);
  const float env_action[kActionDim] = {push, turn};
  float policy_action[kActionDim];
  env_to_policy_action(env_action, policy_action);
  current_.actions.insert(current_.actions.end(), policy_action, policy_action + kActionDim);
}

bool DemoRecorder::end_step(const BatchEnv& env, std::uint64_t seed) {
  const bool ended = env.terminated()[0] || env.truncated()[0];
  current_.rewards.push_back(env.rewards()[0]);
  current_.dones.push_back(ended ? 1 : 0);
  if (!ended) return false;
  const Outcome outcome = env.episode_records()[0].outcome;
  current_.outcome = outcome == Outcome::kSuccess     ? rl::DemoOutcome::kSuccess
                     : outcome == Outcome::kCollision ? rl::DemoOutcome::kCollision
                                                      : rl::DemoOutcome::kLost;
  current_.seed = seed;
  current_.world = 0;
  current_.episode = current_episode_;
  const bool wanted = !successes_only_ || current_.outcome == rl::DemoOutcome::kSuccess;
  const bool keep = wanted && !joined_late_;
  if (keep) {
    set_.episodes.push_back(std::move(current_));
    // the whole set each time: a crash after this line loses nothing that was kept
    rl::save_demos(set_, path_);
    ++saved_;
  } else if (!joined_late_) {
    ++dropped_;
  }
  current_ = rl::DemoEpisode{};
  return keep;
}

void DemoRecorder::discard() { current_ = rl::DemoEpisode{}; }

}  // namespace usv::viewer

#pragma once
/// @file expert.hpp
/// The scripted expert (docs/demos.md) as a pilot of a BatchEnv's worlds: it knows each world's
/// layout and goal, and picks the turn command that its predictive rollouts score best on a
/// cost-to-go field of the map (push is always full). It drives the expert demonstrations, and
/// labels the states a policy visits for the learner (docs/learner.md#expert-labels).

#include "usvrl/policy/controller.hpp"

#include "usv/env.hpp"
#include "usv/scenario.hpp"

#include <memory>

namespace usv::rl {

/// What the expert plans around: the whole layout as it is (the map), or only the lidar returns
/// of the episode so far, unknown water taken as free
/// (docs/demos.md#where-demonstrations-come-from): the plans a student that remembers what it saw
/// could make. Traffic vessels are known either way, as the target channel reports them.
enum class ExpertView { kMap, kSeen };

class ExpertPilot {
 public:
  /// Plans for every world of `env`, a BatchEnv of `scenario` (copied).
  ExpertPilot(const BatchEnv& env, const ScenarioSpec& scenario,
              ExpertView view = ExpertView::kMap);
  ~ExpertPilot();
  ExpertPilot(const ExpertPilot&) = delete;
  ExpertPilot& operator=(const ExpertPilot&) = delete;

  /// The turn command in [-1, 1] for world w of `env` (the pilot's env, or one it was moved
  /// with) in its state now. A world must be asked at every
  /// step of its episodes (the pilot estimates the drums' drift from successive positions); a
  /// new episode of the world starts a new plan. Distinct worlds may be asked concurrently.
  double turn(const BatchEnv& env, int w);

 private:
  struct Plans;
  std::unique_ptr<Plans> plans_;
};

/// The expert as a Controller (`usv eval --algo expert`, `--algo expert-seen`): full push and
/// the pilot's turn, for counting what the demonstrations and labels are worth on a scenario.
/// Knowing the map or what it saw of it, it is a reference, not a baseline.
class ExpertController final : public Controller {
 public:
  explicit ExpertController(const ScenarioSpec& scenario, ExpertView view = ExpertView::kMap)
      : scenario_(scenario), view_(view) {}
  void act(const BatchEnv& env, const int* worlds, int count, float* actions) override;
  /// World 0 beginning an episode starts a pilot for `env` (an evaluation's new chunk).
  void begin_episode(const BatchEnv& env, int w) override;

 private:
  ScenarioSpec scenario_;
  ExpertView view_;
  std::unique_ptr<ExpertPilot> pilot_;
};

}  // namespace usv::rl

#pragma once
/// @file view.hpp
/// `usv view`: watch a policy drive live, or replay a demonstration set, with pause, single
/// step and speed (docs/teleop.md#the-viewer).

#include "usvviewer/session.hpp"

#include "usv/scenario.hpp"

#include <cstdint>
#include <string>

namespace usv::viewer {

struct ViewOptions {
  ScenarioSpec scenario;
  std::string policy;      // a policy file (docs/policy-format.md), or
  std::string demos;       // a demonstration set (docs/demos.md)
  std::uint64_t seed = 1;  // the policy's episodes: EnvConfig seed
  int episodes = 0;        // > 0: quit after this many episodes
  SessionOptions session;
};

struct ViewSummary {
  int episodes = 0;  // finished (policy) or replayed (demos)
  int success = 0, collision = 0, lost = 0;
  int replay_mismatches = 0;  // demo episodes whose replay left their recorded observations
};

/// Runs until quit or `episodes`; InputError for a bad file, a mismatched scenario or no
/// display. A demo episode is replayed by re-running its (seed, world, episode) with the
/// recorded actions, which the engine's determinism makes exact; each step's observation is
/// checked against the recorded one.
ViewSummary run_view(const ViewOptions& options);

}  // namespace usv::viewer
